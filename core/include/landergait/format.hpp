#pragma once
// Numbers in messages and reports: shortest readable form, 10 significant digits.
#include <cstdio>
#include <string>

namespace landergait {

inline std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace landergait
