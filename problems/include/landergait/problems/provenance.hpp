#pragma once
// Provenance of a results folder (docs/studies.md, "Provenance"): what
// produced it and from what. provenance.json names the program version and
// commit, the library versions, the sample kernel, the date (UTC), the host,
// the command line and every solver's options as run; the input files are
// copied into inputs/ and their SHA-256 hashes recorded, so the folder
// alone says how to reproduce it and a resume can tell whether its inputs changed.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace landergait::problems {

/// One input file as copied into the results folder.
struct ProvenanceInput {
  std::string role;        ///< "study", "lander", "gait", "data", "suite", ...
  std::string source;      ///< the path it was read from
  std::string copy;        ///< relative to the folder, e.g. "inputs/quick.yaml"
  std::string sha256;      ///< of the bytes read (64 hex digits)
  std::uintmax_t bytes = 0;
};

struct Provenance {
  std::string program = "lander-gait";
  std::string version, commit, build_type, compiler;
  std::vector<std::pair<std::string, std::string>> libraries;  ///< Ipopt, NLopt, Ceres, Eigen, yaml-cpp
  std::string kernel;        ///< the sample kernel that ran: "avx2" or "baseline"
  std::string date_utc;      ///< ISO 8601, e.g. "2026-12-16T11:40:00Z"
  std::string host;
  std::string command_line;  ///< as typed (arguments quoted where needed)
  nlohmann::json options;    ///< the solvers' (or the command's) full options as run
  std::vector<ProvenanceInput> inputs;
};

/// An input to record: its role and the path to read it from; `content`,
/// when set, is what was actually read (a study's text), else the file is read now.
struct InputToRecord {
  std::string role;
  std::string path;
  const std::string* content = nullptr;
};

/// SHA-256 of bytes, as 64 lower-case hex digits (OpenSSL's libcrypto).
std::string sha256_hex(const std::string& bytes);
/// Of a file's bytes; throws InputError when it cannot be read.
std::string sha256_of_file(const std::filesystem::path& file);

/// The build, the date, the host and the command line now; no inputs yet.
Provenance current_provenance(const std::string& command_line, nlohmann::json options);

/// Copies each input into folder/inputs/ (names made unique) and records
/// its hash in `p`. Throws InputError for an input it cannot read, OutputError
/// for a copy it cannot write.
void copy_inputs(const std::filesystem::path& folder, const std::vector<InputToRecord>& inputs, Provenance& p);

nlohmann::json to_json(const Provenance& p);
/// folder/provenance.json (atomically).
void write_provenance(const std::filesystem::path& folder, const Provenance& p);
/// "## Provenance" section for a summary.md.
std::string provenance_markdown(const Provenance& p);

/// The inputs recorded in folder/provenance.json; empty when there is none.
/// Throws InputError when it exists but cannot be read.
std::vector<ProvenanceInput> recorded_inputs(const std::filesystem::path& folder);

/// Empty when every input's hash equals the recorded one of the same role
/// and position, else what differs ("lander data/x.yaml: sha256 ab12... was cd34...").
std::string compare_inputs(const std::vector<ProvenanceInput>& recorded, const std::vector<InputToRecord>& now);

/// For a command's output folder in one call: copies the inputs, writes
/// provenance.json and appends provenance_markdown to `summary` (a Markdown
/// file in the folder, e.g. "summary.md"; skipped when empty or absent).
/// Returns the files written, relative to the folder.
std::vector<std::string> record_provenance(const std::filesystem::path& folder, const std::string& command_line, nlohmann::json options,
                                           const std::vector<InputToRecord>& inputs, const std::string& summary = "");

/// Quoted for a shell where needed: the command line of argv.
std::string format_command_line(int argc, const char* const* argv);

}  // namespace landergait::problems
