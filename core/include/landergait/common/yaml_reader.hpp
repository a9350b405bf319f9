#pragma once
// A strict reader over yaml-cpp nodes: every error names the file, line,
// key path and what is wrong; keys that are never read are reported as
// unknown, so a typo is an error and not a silent default.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "landergait/common/input_error.hpp"
#include "landergait/common/math_types.hpp"

namespace landergait {

class YamlReader {
 public:
  /// Parse a file (throws InputError naming the file on a syntax error).
  static YamlReader from_file(const std::string& path);
  /// Parse text; `source` names it in messages.
  static YamlReader from_string(const std::string& text, const std::string& source);

  YamlReader(YAML::Node node, std::string file, std::string path);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  bool has(const std::string& key) const;
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_map() const { return node_.IsMap(); }
  std::size_t size() const { return node_.size(); }

  YamlReader child(const std::string& key);            ///< required map entry
  YamlReader at(std::size_t index) const;              ///< sequence element
  double number(const std::string& key);               ///< required finite number
  double number_or(const std::string& key, double fallback);
  std::string text(const std::string& key);
  std::string text_or(const std::string& key, const std::string& fallback);
  bool flag_or(const std::string& key, bool fallback);
  int integer(const std::string& key);
  int integer_or(const std::string& key, int fallback);
  Vec3 vec3(const std::string& key);
  Mat3 mat3(const std::string& key);                   ///< 3 rows of 3
  std::vector<double> numbers(const std::string& key); ///< a list of finite numbers

  double as_number() const;
  std::string as_text() const;
  Vec3 as_vec3() const;
  Mat3 as_mat3() const;

  /// A required number in [lo, hi] (or (lo, hi] when lo_open), `unit` for
  /// the message: every key has a physically meaningful range.
  double number_in(const std::string& key, double lo, double hi, const std::string& unit, bool lo_open = false);
  /// The same range check on a value already read from `key`.
  void check_range(const std::string& key, double value, double lo, double hi, const std::string& unit, bool lo_open = false) const;
  /// A required vector whose components all lie in [-bound, bound].
  Vec3 vec3_within(const std::string& key, double bound, const std::string& unit);

  /// Throws for every key of this map that was never read.
  void reject_unknown_keys() const;

  /// An error located at this node (or at its key `key`).
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void fail_at(const std::string& key, const std::string& what) const;

 private:
  std::string key_path(const std::string& key) const;
  std::string location(const YAML::Node& n) const;
  YAML::Node require(const std::string& key);

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> used_;
};

}  // namespace landergait
