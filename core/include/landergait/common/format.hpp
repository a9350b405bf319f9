#pragma once
// Numbers in messages and reports: the one place that says how they print.
#include <cmath>
#include <cstdio>
#include <string>

namespace landergait {

/// The shortest readable form with `significant` digits (10 in messages,
/// 6 in tables); "nan", "inf" and "-inf" as such.
inline std::string format_number(double v, int significant = 10) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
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
