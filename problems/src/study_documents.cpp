// Key paths into a study's YAML documents (study_documents.hpp).
#include "study_documents.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "study_reading.hpp"

namespace landergait::problems::detail {

namespace fs = std::filesystem;

const char* const kKeyPathRoots = "lander, problem, energy";

namespace {

constexpr const char* kEmbedded = "embedded";

struct Step {
  std::string key;  ///< a map key, or empty for an index
  long index = -1;  ///< >= 0: a list index "[i]"
};

/// "a.b[2].c" -> a, b, [2], c.
std::vector<Step> parse_path(const std::string& path) {
  std::vector<Step> steps;
  std::size_t i = 0;
  const auto bad = [&](const std::string& why) -> InputError { return InputError("key path '" + path + "': " + why); };
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) throw bad("expected [index]");
      const std::string digits = path.substr(i + 1, close - i - 1);
      for (char c : digits)
        if (!std::isdigit(static_cast<unsigned char>(c))) throw bad("the index '" + digits + "' is not a whole number");
      if (steps.empty()) throw bad("starts with an index");
      if (digits.size() > 9) throw bad("the index " + digits + " is too large");
      steps.push_back({"", std::stol(digits)});
      i = close + 1;
      if (i < path.size() && path[i] == '.') {
        ++i;
        if (i == path.size()) throw bad("ends with '.'");
      }
      continue;
    }
    std::size_t end = i;
    while (end < path.size() && path[end] != '.' && path[end] != '[') ++end;
    if (end == i) throw bad("an empty key");
    steps.push_back({path.substr(i, end - i), -1});
    i = end;
    if (i < path.size() && path[i] == '.') {
      ++i;
      if (i == path.size()) throw bad("ends with '.'");
    }
  }
  if (steps.empty()) throw bad("empty");
  return steps;
}

std::string kind_of(const YAML::Node& n) {
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  return "nothing";
}

}  // namespace

PointDocuments::PointDocuments(const std::string& text, const std::string& source, const std::string& base_dir)
    : study_(YamlReader::from_string(text, source).node()), source_(source), base_dir_(base_dir) {}

YamlReader PointDocuments::study() { return YamlReader(study_, source_, ""); }

std::string PointDocuments::key(const std::string& name) const {
  if (name == kEmbedded) return name;
  fs::path p(name);
  if (p.is_relative()) p = fs::path(base_dir_) / p;
  return p.lexically_normal().string();
}

PointDocuments::File& PointDocuments::file(const std::string& name) {
  const std::string k = key(name);
  auto it = files_.find(k);
  if (it == files_.end()) {
    File f;
    if (k == kEmbedded) {
      f.shown = "<embedded reference_lander.yaml>";
      f.root = YamlReader::from_string(default_lander_text(), f.shown).node();
    } else {
      f.shown = k;
      f.root = YamlReader::from_file(k).node();
    }
    it = files_.emplace(k, std::move(f)).first;
  }
  return it->second;
}

void PointDocuments::apply(const std::string& path, double value) {
  const std::vector<Step> steps = parse_path(path);
  const std::string root = steps.front().key;
  if (root != "lander" && root != "problem" && root != "energy")
    throw InputError("key path '" + path + "': sweeps change keys under " + std::string(kKeyPathRoots) + " only, not '" + root + "'");
  YAML::Node node;
  node.reset(study_);
  std::string walked;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Step& s = steps[i];
    const bool last = i + 1 == steps.size();
    // A scalar on the way names a file: continue inside it.
    if (node.IsScalar() && !walked.empty()) {
      const std::string name = node.Scalar();
      std::error_code ec;
      const bool exists = name == kEmbedded ? walked == "lander" : fs::is_regular_file(key(name), ec);
      if (!exists)
        throw InputError("key path '" + path + "': '" + walked + "' is '" + name + "', neither a map nor a file (looked for " + key(name) + ")");
      File& f = file(name);
      f.changed = true;
      node.reset(f.root);
    }
    if (s.index >= 0) {
      if (!node.IsSequence())
        throw InputError("key path '" + path + "': '" + walked + "' is " + kind_of(node) + ", not a list");
      if (static_cast<std::size_t>(s.index) >= node.size())
        throw InputError("key path '" + path + "': '" + walked + "' has " + std::to_string(node.size()) + " elements, no [" + std::to_string(s.index) + "]");
      walked += "[" + std::to_string(s.index) + "]";
      if (last) {
        const YAML::Node target = node[static_cast<std::size_t>(s.index)];
        if (!target.IsScalar() || !std::isfinite(YAML::Node(target).as<double>(NAN)))
          throw InputError("key path '" + path + "': not a number: '" + walked + "' holds " + kind_of(target));
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", value);
        node[static_cast<std::size_t>(s.index)] = std::string(buf);
        return;
      }
      YAML::Node next = node[static_cast<std::size_t>(s.index)];
      node.reset(next);
      continue;
    }
    if (node.IsNull() || !node.IsDefined()) throw InputError("key path '" + path + "': '" + walked + "' is empty");
    if (!node.IsMap()) throw InputError("key path '" + path + "': '" + walked + "' is " + kind_of(node) + ", not a map");
    walked += (walked.empty() ? "" : ".") + s.key;
    const YAML::Node& as_const = node;
    const bool present = as_const[s.key].IsDefined();
    if (walked == "problem" && present && as_const[s.key].IsScalar()) {
      // 'problem: TYPE' is the map {type: TYPE} with the type's defaults.
      YAML::Node section(YAML::NodeType::Map);
      section["type"] = as_const[s.key].Scalar();
      node[s.key] = section;
    }
    if (last) {
      if (present) {
        const YAML::Node target = as_const[s.key];
        if (!target.IsScalar() || !std::isfinite(YAML::Node(target).as<double>(NAN)))
          throw InputError("key path '" + path + "': not a number: '" + walked + "' holds " + kind_of(target));
      }
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", value);
      node[s.key] = std::string(buf);
      return;
    }
    if (!present) {
      // A section the file leaves to its defaults: add it (the strict read judges its keys).
      if (walked == "lander") {
        node[s.key] = std::string(kEmbedded);
      } else if (walked == "problem") {
        YAML::Node section(YAML::NodeType::Map);
        section["type"] = kDefaultProblemType;
        node[s.key] = section;
      } else {
        node[s.key] = YAML::Node(YAML::NodeType::Map);
      }
    }
    YAML::Node next = node[s.key];
    node.reset(next);
  }
}

YamlReader PointDocuments::open(const std::string& name) {
  File& f = file(name);
  f.read = true;
  return YamlReader(f.root, f.shown, "");
}

std::vector<std::string> PointDocuments::unread() const {
  std::vector<std::string> out;
  for (const auto& [k, f] : files_)
    if (f.changed && !f.read) out.push_back(f.shown);
  return out;
}

std::vector<std::string> PointDocuments::read_files() const {
  std::vector<std::string> out;
  for (const auto& [k, f] : files_)
    if (f.read && k != kEmbedded) out.push_back(k);
  return out;
}

}  // namespace landergait::problems::detail
