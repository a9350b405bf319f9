#pragma once
// Where each named variable set lives inside the flat decision vector x.

#include <string>
#include <unordered_map>
#include <vector>

namespace landergait::optim {

struct VariableSlice {
  int offset = 0;
  int size = 0;
};

class VariableLayout {
 public:
  // Appends a set; throws std::invalid_argument on a duplicate name.
  VariableSlice add(const std::string& name, int size);
  // Throws std::out_of_range naming the set when it does not exist.
  VariableSlice slice(const std::string& name) const;
  bool contains(const std::string& name) const { return index_.count(name) != 0; }
  int total_size() const { return total_; }
  // Set names in the order they occupy x.
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::unordered_map<std::string, VariableSlice> index_;
  std::vector<std::string> names_;
  int total_ = 0;
};

}  // namespace landergait::optim
