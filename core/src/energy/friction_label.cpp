#include "landergait/energy/friction_label.hpp"

#include <algorithm>
#include <vector>

#include "landergait/common/format.hpp"

namespace landergait {

namespace {

std::string side_terms(const FrictionSide<double>& s, double exponent, std::vector<std::string>& kinds, bool name_kinds) {
  std::vector<std::string> values;
  if (s.coulomb != 0.0) {
    if (name_kinds) kinds.push_back("Coulomb");
    values.push_back("Fc = " + format_number(s.coulomb) + " N");
  }
  if (s.static_force != s.coulomb) {
    if (name_kinds) kinds.push_back("Stribeck");
    values.push_back("Fs = " + format_number(s.static_force) + " N");
    values.push_back("vs = " + format_number(s.stribeck_velocity) + " m/s");
    values.push_back("delta = " + format_number(exponent));
  }
  if (s.viscous != 0.0) {
    if (name_kinds) kinds.push_back("viscous");
    values.push_back("c = " + format_number(s.viscous) + " N s/m");
  }
  std::string text;
  for (const std::string& v : values) text += (text.empty() ? "" : ", ") + v;
  return text;
}

bool same(const FrictionModel& a, const FrictionModel& b) {
  const auto side_same = [](const FrictionSide<double>& x, const FrictionSide<double>& y) {
    return x.coulomb == y.coulomb && x.static_force == y.static_force && x.stribeck_velocity == y.stribeck_velocity &&
           x.viscous == y.viscous;
  };
  return side_same(a.extension(), b.extension()) && a.stribeck_exponent == b.stribeck_exponent &&
         a.load_coefficient == b.load_coefficient && a.asymmetric == b.asymmetric &&
         (!a.asymmetric || side_same(a.retraction, b.retraction));
}

}  // namespace

std::string friction_label(const FrictionModel& f) {
  std::vector<std::string> kinds;
  std::string values = side_terms(f.extension(), f.stribeck_exponent, kinds, true);
  if (f.load_coefficient != 0.0) {
    kinds.push_back("load-dependent");
    values += (values.empty() ? "" : ", ") + std::string("mu = ") + format_number(f.load_coefficient);
  }
  if (f.asymmetric) {
    std::vector<std::string> retraction_kinds;
    const std::string r = side_terms(f.retraction, f.stribeck_exponent, retraction_kinds, true);
    for (const std::string& k : retraction_kinds)
      if (std::find(kinds.begin(), kinds.end(), k) == kinds.end()) kinds.push_back(k);
    kinds.push_back("asymmetric");
    values += "; retraction: " + (r.empty() ? std::string("none") : r);
  }
  if (kinds.empty()) return "none";
  std::string name;
  for (const std::string& k : kinds) name += (name.empty() ? "" : " + ") + k;
  return name + " (" + values + ")";
}

std::string friction_label(const LegModel& leg) {
  const FrictionModel& first = leg.struts[0].actuator.friction;
  if (same(first, leg.struts[1].actuator.friction) && same(first, leg.struts[2].actuator.friction))
    return friction_label(first) + ", all three struts";
  std::string text;
  for (std::size_t j = 0; j < 3; ++j)
    text += (j ? "; b" : "b") + std::to_string(j + 1) + ": " + friction_label(leg.struts[j].actuator.friction);
  return text;
}

std::string friction_label(const LanderModel& lander) {
  const std::string first = friction_label(lander.legs[0]);
  bool same_everywhere = true;
  for (const LegModel& leg : lander.legs) same_everywhere = same_everywhere && friction_label(leg) == first;
  if (same_everywhere) return first + ", every leg";
  std::string text;
  for (std::size_t i = 0; i < lander.legs.size(); ++i) text += (i ? "; leg " : "leg ") + std::to_string(i + 1) + ": " + friction_label(lander.legs[i]);
  return text;
}

}  // namespace landergait
