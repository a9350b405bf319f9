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

/// A memory size for messages: "512 B", "3.2 MB", "2.1 GB" (powers of 1000).
inline std::string format_bytes(double bytes) {
  const char* const units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) {
    bytes /= 1000.0;
    ++u;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
  return buf;
}

}  // namespace landergait
