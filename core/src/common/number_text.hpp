#pragma once
// One parser for numbers in text inputs (YAML scalars, CSV cells), so every
// reader gives the same verdict and the same words for a bad number.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace landergait::detail {

/// Parses all of `s` as a finite double into `value`. Returns "" on success,
/// otherwise what is wrong ("expected a number, got 'x'", "too large for a
/// double: '1e400'", "too small for a double (underflows to 0): '1e-400'").
inline std::string parse_finite_number(const std::string& s, double& value) {
  if (s.empty()) return "expected a number, got nothing";
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  if (end == begin || *end != '\0') return "expected a number, got '" + s + "'";
  // strtod also reads "nan", "inf" and hexadecimal floats; the finite check
  // catches the first two.
  if (std::isnan(value) || std::isinf(value)) {
    if (errno == ERANGE) return "too large for a double: '" + s + "'";
    return "must be a finite number, got '" + s + "'";
  }
  if (errno == ERANGE && value == 0.0) return "too small for a double (underflows to 0): '" + s + "'";
  if (errno == ERANGE && std::abs(value) < 2.2250738585072014e-308) return "too small for a double (denormal): '" + s + "'";
  return "";
}

}  // namespace landergait::detail
