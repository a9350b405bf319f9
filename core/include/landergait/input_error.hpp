#pragma once
#include <stdexcept>
#include <string>

namespace landergait {

/// Bad input: the message names the file, the key path (or sample time)
/// and what is wrong. Every loader and evaluator throws this, never crashes.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace landergait
