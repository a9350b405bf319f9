#pragma once
// Internal to the study and problem-type readers: the checked reads they
// share (positive numbers, counts, lists, memory estimates) and the
// physically meaningful ranges of docs/studies.md, "Ranges and limits".
#include <limits>
#include <string>

#include "landergait/common/yaml_reader.hpp"

namespace landergait::problems::detail {

// A walking lander's step, not a mistyped exponent.
constexpr double kMaxDuration = 3600.0;  // s, one swing step
constexpr double kMaxDistance = 10.0;    // m: step length, heights, obstacle positions, margins
constexpr double kMaxGravity = 100.0;    // m/s^2
constexpr int kMaxSamples = 1000000;
constexpr int kMaxStarts = 100000;

/// The problem type of a study without a 'problem' section.
constexpr const char* kDefaultProblemType = "swing_via_points";

/// A number > 0 (and at most `most`); `unit` for the message.
double positive(YamlReader& r, const std::string& key, double fallback, const std::string& unit,
                double most = std::numeric_limits<double>::max());
/// A number >= 0 (and at most `most`).
double non_negative(YamlReader& r, const std::string& key, double fallback, const std::string& unit,
                    double most = std::numeric_limits<double>::max());
/// A whole number >= lowest.
int int_at_least(YamlReader& r, const std::string& key, int fallback, int lowest);
/// Refuses a count whose memory would not fit: the message says how much it needs.
void check_memory(YamlReader& r, const std::string& key, double count, double bytes_each, const std::string& what);
/// A key that must hold a list: null, a scalar or an empty list are errors.
/// `what` names one element, e.g. "value (m)".
YamlReader list(YamlReader& r, const std::string& key, const std::string& what);

}  // namespace landergait::problems::detail
