// The checked reads shared by the study reader and the problem types.
#include "study_reading.hpp"

#include <unistd.h>

#include "landergait/common/format.hpp"

namespace landergait::problems::detail {

double positive(YamlReader& r, const std::string& key, double fallback, const std::string& unit, double most) {
  const double v = r.number_or(key, fallback);
  if (!(v > 0.0)) r.fail_at(key, "must be positive, got " + format_number(v) + (unit.empty() ? "" : " " + unit));
  r.check_range(key, v, 0.0, most, unit, true);
  return v;
}

double non_negative(YamlReader& r, const std::string& key, double fallback, const std::string& unit, double most) {
  const double v = r.number_or(key, fallback);
  if (!(v >= 0.0)) r.fail_at(key, "must not be negative, got " + format_number(v) + (unit.empty() ? "" : " " + unit));
  r.check_range(key, v, 0.0, most, unit);
  return v;
}

void check_memory(YamlReader& r, const std::string& key, double count, double bytes_each, const std::string& what) {
  const double pages = static_cast<double>(::sysconf(_SC_PHYS_PAGES)), page = static_cast<double>(::sysconf(_SC_PAGESIZE));
  const double budget = pages > 0 && page > 0 ? 0.5 * pages * page : 4e9;  // half the machine's memory
  const double need = count * bytes_each;
  if (need > budget)
    r.fail_at(key, format_number(count) + " " + what + " would need about " + format_bytes(need) + " of memory (" +
                       format_bytes(bytes_each) + " each); the limit is half this machine's memory, " + format_bytes(budget));
}

int int_at_least(YamlReader& r, const std::string& key, int fallback, int lowest) {
  const int v = r.integer_or(key, fallback);
  if (v < lowest) r.fail_at(key, "must be at least " + std::to_string(lowest) + ", got " + std::to_string(v));
  return v;
}

YamlReader list(YamlReader& r, const std::string& key, const std::string& what) {
  if (r.has(key) && r.node()[key].IsNull()) r.fail_at(key, "empty: give a list with at least one " + what);
  YamlReader c = r.child(key);
  if (!c.is_sequence()) c.fail("expected a list, each element a " + what);
  if (c.size() == 0) c.fail("empty list: give at least one " + what);
  return c;
}

}  // namespace landergait::problems::detail
