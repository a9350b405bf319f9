#include "landergait/common/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "landergait/common/format.hpp"
#include "common/number_text.hpp"

namespace landergait {

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}


// Checks yaml-cpp lets through: a map key that is not a plain scalar, a key
// given twice (yaml-cpp keeps both and reads the first), and nesting or
// alias expansion beyond any real input (an alias cycle would not end).
void check_tree(const YAML::Node& node, const std::string& source, int depth, std::size_t& visited) {
  constexpr int kMaxDepth = 64;
  constexpr std::size_t kMaxNodes = 1000000;
  const auto where = [&](const YAML::Node& n) {
    const YAML::Mark m = n.Mark();
    return m.line < 0 ? source : source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  };
  if (depth > kMaxDepth) throw InputError(where(node) + ": nested deeper than " + std::to_string(kMaxDepth) + " levels");
  if (++visited > kMaxNodes)
    throw InputError(source + ": more than " + std::to_string(kMaxNodes) + " values (after expanding aliases)");
  if (node.IsMap()) {
    std::set<std::string> keys;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) throw InputError(where(kv.first) + ": a key must be a plain name, not a list or map");
      if (!keys.insert(kv.first.Scalar()).second)
        throw InputError(where(kv.first) + ": key '" + kv.first.Scalar() + "' given twice in the same map");
      check_tree(kv.second, source, depth + 1, visited);
    }
  } else if (node.IsSequence()) {
    for (const auto& v : node) check_tree(v, source, depth + 1, visited);
  }
}

/// The line (1-based) where a second YAML document starts, or 0. A "---" or
/// "..." marker is one only at the start of a line (YAML 1.2 §9.1), so this
/// needs no parse; it replaces YAML::LoadAll, which loops forever on some
/// malformed inputs (",a" in yaml-cpp 0.7: found by the lander fuzzer).
int second_document_line(const std::string& text) {
  bool content = false, ended = false;
  int line_no = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto marker = [&](const char* m) {
      return line.compare(0, 3, m) == 0 && (line.size() == 3 || line[3] == ' ' || line[3] == '\t');
    };
    if (marker("---")) {
      if (content || ended) return line_no;
      const std::size_t rest = line.find_first_not_of(" \t", 3);
      content = rest != std::string::npos && line[rest] != '#';
      continue;
    }
    if (marker("...")) {
      ended = ended || content;
      continue;
    }
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#' || (line_no == 1 && line[0] == '%')) continue;
    if (ended) return line_no;
    content = true;
  }
  return 0;
}

YAML::Node parse_document(const std::string& text, const std::string& source) {
  if (const int line = second_document_line(text))
    throw InputError(source + ":" + std::to_string(line) + ": a second YAML document ('---' or '...'): a file holds one");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    if (e.mark.line < 0) throw InputError(source + ": malformed YAML: " + e.msg);
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": malformed YAML: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) throw InputError(source + ": empty file: expected a map of keys");
  if (!root.IsMap()) throw InputError(source + ": the top level must be a map of keys");
  std::size_t visited = 0;
  check_tree(root, source, 0, visited);
  return root;
}
}  // namespace

YamlReader YamlReader::from_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, expected a YAML file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return YamlReader(parse_document(text.str(), path), path, "");
}

YamlReader YamlReader::from_string(const std::string& text, const std::string& source) {
  return YamlReader(parse_document(text, source), source, "");
}

YamlReader::YamlReader(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)),
      used_(std::make_shared<std::set<std::string>>()) {}

std::string YamlReader::key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

std::string YamlReader::location(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return file_;
  return file_ + ":" + std::to_string(m.line + 1);
}

void YamlReader::fail(const std::string& what) const {
  throw InputError(location(node_) + ": " + (path_.empty() ? std::string("top level") : "'" + path_ + "'") + ": " +
                   what);
}

void YamlReader::fail_at(const std::string& key, const std::string& what) const {
  YAML::Node n = node_.IsMap() ? node_[key] : YAML::Node();
  // An empty value has no place of its own (yaml-cpp marks the next token): name the key's line.
  if (n.IsDefined() && n.IsNull())
    for (const auto& kv : node_)
      if (kv.first.Scalar() == key) n = kv.first;
  throw InputError(location(n.IsDefined() ? n : node_) + ": '" + key_path(key) + "': " + what);
}

bool YamlReader::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

YAML::Node YamlReader::require(const std::string& key) {
  if (!node_.IsMap()) fail("expected a map of keys");
  const YAML::Node n = node_[key];
  if (n.IsDefined() && n.IsNull()) fail_at(key, "no value given");
  if (!n.IsDefined()) {
    // A near miss is most likely a typo of this key: say so.
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!used_->count(k) && edit_distance(k, key) <= 2) fail_at(key, "missing key (found '" + k + "': a typo?)");
    }
    fail_at(key, "missing key");
  }
  used_->insert(key);
  return n;
}

YamlReader YamlReader::child(const std::string& key) {
  const YAML::Node n = require(key);
  return YamlReader(n, file_, key_path(key));
}

YamlReader YamlReader::at(std::size_t index) const {
  if (!node_.IsSequence() || index >= node_.size()) fail("expected a list with an element " + std::to_string(index));
  return YamlReader(node_[index], file_, path_ + "[" + std::to_string(index) + "]");
}

double YamlReader::as_number() const {
  if (!node_.IsScalar()) fail("expected a number");
  const std::string& s = node_.Scalar();
  // YAML's own spellings of the non-finite values, besides strtod's.
  static const char* const kNonFinite[] = {".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF", "-.inf", "-.Inf", "-.INF", "+.inf", "+.Inf", "+.INF"};
  for (const char* n : kNonFinite)
    if (s == n) fail("must be a finite number, got '" + s + "'");
  double v = 0.0;
  const std::string problem = detail::parse_finite_number(s, v);
  if (!problem.empty()) fail(problem);
  return v;
}

std::string YamlReader::as_text() const {
  if (!node_.IsScalar()) fail("expected a text value");
  return node_.Scalar();
}

Vec3 YamlReader::as_vec3() const {
  if (!node_.IsSequence() || node_.size() != 3) fail("expected a list of 3 numbers");
  return Vec3(at(0).as_number(), at(1).as_number(), at(2).as_number());
}

Mat3 YamlReader::as_mat3() const {
  if (!node_.IsSequence() || node_.size() != 3) fail("expected 3 rows of 3 numbers");
  Mat3 m;
  for (std::size_t r = 0; r < 3; ++r) m.row(static_cast<int>(r)) = at(r).as_vec3().transpose();
  return m;
}

double YamlReader::number(const std::string& key) { return child(key).as_number(); }
double YamlReader::number_or(const std::string& key, double fallback) {
  return has(key) ? number(key) : fallback;
}
std::string YamlReader::text(const std::string& key) { return child(key).as_text(); }
std::string YamlReader::text_or(const std::string& key, const std::string& fallback) {
  return has(key) ? text(key) : fallback;
}
bool YamlReader::flag_or(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const std::string s = text(key);
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  fail_at(key, "expected true or false, got '" + s + "'");
}
int YamlReader::integer(const std::string& key) {
  const YamlReader c = child(key);
  const double v = c.as_number();
  if (v != std::floor(v) || std::abs(v) > 2e9) c.fail("expected a whole number");
  return static_cast<int>(v);
}
int YamlReader::integer_or(const std::string& key, int fallback) { return has(key) ? integer(key) : fallback; }
Vec3 YamlReader::vec3(const std::string& key) { return child(key).as_vec3(); }
Mat3 YamlReader::mat3(const std::string& key) { return child(key).as_mat3(); }
std::vector<double> YamlReader::numbers(const std::string& key) {
  const YamlReader c = child(key);
  if (!c.is_sequence()) c.fail("expected a list of numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < c.size(); ++i) v.push_back(c.at(i).as_number());
  return v;
}

void YamlReader::check_range(const std::string& key, double v, double lo, double hi, const std::string& unit, bool lo_open) const {
  const bool below = lo_open ? !(v > lo) : !(v >= lo);
  if (below || !(v <= hi)) {
    std::ostringstream what;
    what << format_number(v) << (unit.empty() ? "" : " " + unit) << " is out of range: must lie in " << (lo_open ? "(" : "[")
         << format_number(lo) << ", " << (std::isinf(hi) ? std::string("inf)") : format_number(hi) + "]");
    fail_at(key, what.str());
  }
}

double YamlReader::number_in(const std::string& key, double lo, double hi, const std::string& unit, bool lo_open) {
  const double v = number(key);
  check_range(key, v, lo, hi, unit, lo_open);
  return v;
}

Vec3 YamlReader::vec3_within(const std::string& key, double bound, const std::string& unit) {
  const Vec3 v = vec3(key);
  if (v.cwiseAbs().maxCoeff() > bound)
    fail_at(key, "component " + format_number(v.cwiseAbs().maxCoeff()) + " " + unit + " is out of range: components must lie in [" +
                     format_number(-bound) + ", " + format_number(bound) + "]");
  return v;
}

void YamlReader::reject_unknown_keys() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (!used_->count(k)) {
      throw InputError(location(kv.first) + ": '" + key_path(k) + "': unknown key");
    }
  }
}

}  // namespace landergait
