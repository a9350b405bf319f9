#include "landergait/problems/provenance.hpp"

#include <openssl/evp.h>
#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "landergait/build_info.hpp"
#include "landergait/common/file_output.hpp"
#include "landergait/common/input_error.hpp"

namespace landergait::problems {

namespace fs = std::filesystem;

namespace {

std::string read_bytes(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": cannot open file");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw InputError(file.string() + ": cannot read file");
  return text.str();
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0 || buf[0] == '\0') return "unknown";
  return buf;
}

std::string quoted(const std::string& arg) {
  if (!arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_=+./,:@%") == std::string::npos)
    return arg;
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &size, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("OpenSSL's SHA-256 failed");
  static const char hex[] = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < size; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

std::string sha256_of_file(const fs::path& file) { return sha256_hex(read_bytes(file)); }

Provenance current_provenance(const std::string& command_line, nlohmann::json options) {
  const BuildInfo b = build_info();
  Provenance p;
  p.version = b.version;
  p.commit = b.git_commit;
  p.build_type = b.build_type;
  p.compiler = b.compiler;
  p.libraries = {{"Ipopt", b.ipopt}, {"NLopt", b.nlopt}, {"Ceres", b.ceres}, {"Eigen", b.eigen}, {"yaml-cpp", b.yaml_cpp}};
  p.kernel = b.kernel;
  p.date_utc = utc_now();
  p.host = host_name();
  p.command_line = command_line;
  p.options = std::move(options);
  return p;
}

void copy_inputs(const fs::path& folder, const std::vector<InputToRecord>& inputs, Provenance& p) {
  std::error_code ec;
  fs::create_directories(folder / "inputs", ec);
  if (ec) throw OutputError((folder / "inputs").string() + ": cannot create folder: " + ec.message());
  std::set<std::string> used;
  for (const ProvenanceInput& i : p.inputs) used.insert(i.copy);
  for (const InputToRecord& in : inputs) {
    const std::string bytes = in.content ? *in.content : read_bytes(in.path);
    // Two inputs of the same name (a/lander.yaml, b/lander.yaml) get lander-2.yaml.
    const fs::path name = fs::path(in.path).filename();
    std::string copy = "inputs/" + name.string();
    for (int k = 2; !used.insert(copy).second; ++k) copy = "inputs/" + name.stem().string() + "-" + std::to_string(k) + name.extension().string();
    write_file_atomically((folder / copy).string(), bytes);
    p.inputs.push_back({in.role, in.path, copy, sha256_hex(bytes), bytes.size()});
  }
}

nlohmann::json to_json(const Provenance& p) {
  nlohmann::json libraries = nlohmann::json::object();
  for (const auto& [name, version] : p.libraries) libraries[name] = version;
  nlohmann::json inputs = nlohmann::json::array();
  for (const ProvenanceInput& i : p.inputs)
    inputs.push_back({{"role", i.role}, {"source", i.source}, {"copy", i.copy}, {"sha256", i.sha256}, {"bytes", i.bytes}});
  return {{"program", p.program},
          {"version", p.version},
          {"commit", p.commit},
          {"build_type", p.build_type},
          {"compiler", p.compiler},
          {"libraries", libraries},
          {"sample_kernel", p.kernel},
          {"date_utc", p.date_utc},
          {"host", p.host},
          {"command_line", p.command_line},
          {"options", p.options},
          {"inputs", inputs}};
}

void write_provenance(const fs::path& folder, const Provenance& p) {
  write_file_atomically((folder / "provenance.json").string(), to_json(p).dump(1) + "\n");
}

std::string provenance_markdown(const Provenance& p) {
  std::ostringstream out;
  out << "## Provenance\n\n";
  out << "- program: " << p.program << " " << p.version << " (commit " << p.commit << ", " << p.build_type << ", " << p.compiler << ")\n";
  out << "- libraries:";
  for (std::size_t i = 0; i < p.libraries.size(); ++i) out << (i ? "," : "") << " " << p.libraries[i].first << " " << p.libraries[i].second;
  out << "\n- sample kernel: " << p.kernel << "\n";
  out << "- run on " << p.host << " at " << p.date_utc << "\n";
  out << "- command: `" << p.command_line << "`\n";
  out << "- inputs (copied into `inputs/`):\n";
  for (const ProvenanceInput& i : p.inputs)
    out << "  - " << i.role << ": `" << i.source << "` -> `" << i.copy << "`, SHA-256 `" << i.sha256 << "`\n";
  out << "- options as run (every solver's, tolerances included): `provenance.json`, key `options`\n";
  return out.str();
}

std::vector<ProvenanceInput> recorded_inputs(const fs::path& folder) {
  std::vector<ProvenanceInput> out;
  const fs::path file = folder / "provenance.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) return out;
  try {
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const nlohmann::json& i : j.at("inputs"))
      out.push_back({i.at("role").get<std::string>(), i.at("source").get<std::string>(), i.at("copy").get<std::string>(),
                     i.at("sha256").get<std::string>(), i.at("bytes").get<std::uintmax_t>()});
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": unreadable provenance: " + e.what());
  }
  return out;
}

std::string compare_inputs(const std::vector<ProvenanceInput>& recorded, const std::vector<InputToRecord>& now) {
  std::string differences;
  const auto add = [&differences](const std::string& d) { differences += (differences.empty() ? "" : "; ") + d; };
  for (std::size_t i = 0; i < std::max(recorded.size(), now.size()); ++i) {
    if (i >= recorded.size()) {
      add(now[i].role + " " + now[i].path + ": not an input of the earlier run");
      continue;
    }
    if (i >= now.size()) {
      add(recorded[i].role + " " + recorded[i].source + ": an input of the earlier run, not of this one");
      continue;
    }
    const std::string hash = sha256_hex(now[i].content ? *now[i].content : read_bytes(now[i].path));
    if (recorded[i].role != now[i].role || hash != recorded[i].sha256)
      add(now[i].role + " " + now[i].path + ": SHA-256 " + hash.substr(0, 12) + "... differs from the earlier run's " + recorded[i].role +
          " " + recorded[i].source + " " + recorded[i].sha256.substr(0, 12) + "...");
  }
  return differences;
}

std::vector<std::string> record_provenance(const fs::path& folder, const std::string& command_line, nlohmann::json options,
                                           const std::vector<InputToRecord>& inputs, const std::string& summary) {
  Provenance p = current_provenance(command_line, std::move(options));
  copy_inputs(folder, inputs, p);
  write_provenance(folder, p);
  std::vector<std::string> written{"provenance.json"};
  for (const ProvenanceInput& i : p.inputs) written.push_back(i.copy);
  std::error_code ec;
  if (!summary.empty() && fs::is_regular_file(folder / summary, ec)) {
    const std::string text = read_bytes(folder / summary);
    write_file_atomically((folder / summary).string(), text + (text.empty() || text.back() == '\n' ? "\n" : "\n\n") + provenance_markdown(p));
  }
  return written;
}

std::string format_command_line(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i ? " " : "") + quoted(argv[i]);
  return line;
}

}  // namespace landergait::problems
