#pragma once
// Legs are numbered 1..4 at every surface: the command line, study and gait
// files, reports, CSV, Python (docs/conventions.md, "Leg numbers"). Inside,
// arrays use the index 0..3. A constructor that takes a leg takes a
// LegNumber, explicit and checked, so an index cannot pass for a number.
#include <array>
#include <ostream>
#include <string>

#include "landergait/common/input_error.hpp"

namespace landergait {

class LegNumber {
 public:
  /// Throws InputError unless 1 <= number <= 4.
  explicit LegNumber(int number) : number_(number) {
    if (number < 1 || number > 4) throw InputError("leg number " + std::to_string(number) + ": must be 1..4");
  }
  /// From an array index 0..3; throws InputError otherwise.
  static LegNumber from_index(int index) {
    if (index < 0 || index > 3) throw InputError("leg index " + std::to_string(index) + ": must be 0..3");
    return LegNumber(index + 1);
  }
  int number() const { return number_; }     ///< 1..4
  int index() const { return number_ - 1; }  ///< 0..3, for arrays
  bool operator==(const LegNumber& other) const { return number_ == other.number_; }
  bool operator!=(const LegNumber& other) const { return number_ != other.number_; }

 private:
  int number_;
};

/// Legs 1..4 in order, for loops over the lander's legs.
inline std::array<LegNumber, 4> all_legs() { return {{LegNumber(1), LegNumber(2), LegNumber(3), LegNumber(4)}}; }

/// "1".."4": a leg prints as its number, never as its index.
inline std::string to_string(LegNumber leg) { return std::to_string(leg.number()); }
inline std::ostream& operator<<(std::ostream& out, LegNumber leg) { return out << leg.number(); }

}  // namespace landergait
