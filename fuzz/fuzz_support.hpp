#pragma once
// Shared by the libFuzzer targets: the contract under test is that a reader
// either returns or throws landergait::InputError. Any other exception,
// a crash or a sanitizer report is a finding (libFuzzer aborts on an
// uncaught exception, so it is reported like a crash).
#include <cstddef>
#include <cstdint>
#include <string>

#include "landergait/common/input_error.hpp"

namespace landergait::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `read` on the input; InputError is the expected way to refuse it.
template <class Read>
int run_reader(const std::uint8_t* data, std::size_t size, Read read) {
  try {
    read(as_text(data, size));
  } catch (const InputError& e) {
    if (std::string(e.what()).empty()) __builtin_trap();  // an error must say something
  }
  return 0;
}

}  // namespace landergait::fuzz
