#include "landergait/problems/swing_point_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>


namespace landergait::problems {

namespace {

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// The user's name of the solver's component k of a variable set.
std::string user_name(const std::string& set, int k, int K) {
  if (set == "via_time_gaps") {
    const std::string upper = k == K ? "T" : "t" + std::to_string(k + 1);
    return k == 0 ? upper : upper + " - t" + std::to_string(k);
  }
  return (set == "via_heights" ? "z" : "x") + std::to_string(k + 1);
}

/// "power limit of actuator f2, leg 1" from "power_f2" (margin_names()).
std::string limit_name(const std::string& margin, LegNumber leg) {
  const std::size_t cut = margin.rfind('_');
  const std::string kind = margin.substr(0, cut), what = margin.substr(cut + 1);
  std::string text = kind;
  std::replace(text.begin(), text.end(), '_', ' ');
  const bool angle = what.rfind("theta", 0) == 0;
  return text + " limit of " + (angle ? "Hooke angle " : "actuator ") + what + ", leg " + to_string(leg);
}

/// The unit of a margin_names() entry (m, N, W, rad).
std::string margin_unit(const std::string& margin) {
  if (margin.rfind("stroke", 0) == 0) return " m";
  if (margin.rfind("force", 0) == 0) return " N";
  if (margin.rfind("power", 0) == 0) return " W";
  return " rad";
}

}  // namespace

SwingPointReport describe_swing_point(const SwingSetup& setup, const Eigen::VectorXd& x, double tolerance) {
  const SwingProblemOptions& o = setup.options();
  const int K = o.via_points;
  const SwingCandidate c = setup.decode(x);  // checks the size
  SwingPointReport r;
  for (int k = 0; k < K; ++k) r.via.push_back({"t" + std::to_string(k + 1), "s", c.times[static_cast<std::size_t>(k)]});
  for (int k = 0; k < K; ++k) r.via.push_back({"x" + std::to_string(k + 1), "m", c.forward[static_cast<std::size_t>(k)]});
  for (int k = 0; k < K; ++k) r.via.push_back({"z" + std::to_string(k + 1), "m", c.heights[static_cast<std::size_t>(k)]});
  r.via.push_back({"T", "s", c.duration});

  // The same problem with the leg limits at every sample: the report checks
  // all of them, whatever the solver kept in its NLP.
  SwingProblemOptions every = o;
  every.limit_samples = 0;
  const auto full = std::make_shared<const SwingSetup>(setup.lander(), every);
  const std::unique_ptr<optim::Problem> problem = make_swing_problem(full);

  const Eigen::VectorXd lo = problem->lower_bounds(), hi = problem->upper_bounds(), vs = problem->variable_scales();
  for (int i = 0; i < problem->num_variables(); ++i) r.raw_names.push_back(problem->variable_name(i));
  for (const optim::VariableSet& set : problem->variable_sets()) {
    const int offset = problem->variable_offset(set.name());
    for (int k = 0; k < set.size(); ++k) {
      const int i = offset + k;
      const std::string unit = set.name() == "via_time_gaps" ? " s" : " m";
      const std::string why = set.name() == "via_time_gaps" ? " (min_time_gap)" : set.name() == "via_heights" ? " (0 or max_height)" : "";
      const std::string head = user_name(set.name(), k, K) + " = " + short_number(x(i)) + unit + ": at its ";
      if (std::abs(x(i) - lo(i)) <= tolerance * vs(i)) r.active_bounds.push_back(head + "lower bound " + short_number(lo(i)) + unit + why);
      else if (std::abs(x(i) - hi(i)) <= tolerance * vs(i)) r.active_bounds.push_back(head + "upper bound " + short_number(hi(i)) + unit + why);
    }
  }

  // Active rows of one kind at consecutive samples (the foot near the ground
  // at lift-off, a limit held over an interval) are listed as one interval.
  struct Hit {
    std::string what, unit;  ///< "ground clearance", "stroke lower limit of actuator b1, leg 1"
    int sample = 0;
    double value = 0.0, bound = 0.0;
    bool violated = false;
  };
  std::vector<Hit> hits;
  const Eigen::VectorXd g = problem->constraints(x), gs = problem->constraint_scales();
  for (int s = 0; s < problem->num_constraint_sets(); ++s) {
    const optim::ConstraintSet& set = problem->constraint_set(s);
    const int offset = problem->constraint_offset(set.name());
    for (int row = 0; row < set.rows(); ++row) {
      const int i = offset + row;
      const optim::Bounds& b = set.bounds()[static_cast<std::size_t>(row)];
      if (b.is_equality()) continue;  // the pinned duration is always "active"
      const bool at_lower = std::abs(g(i) - b.lower) <= tolerance * gs(i), at_upper = std::abs(g(i) - b.upper) <= tolerance * gs(i);
      const bool violated = g(i) < b.lower - tolerance * gs(i) || g(i) > b.upper + tolerance * gs(i);
      if (!at_lower && !at_upper && !violated) continue;
      const std::string& name = set.row_names()[static_cast<std::size_t>(row)];
      const double bound = g(i) > b.upper ? b.upper : b.lower;
      if (set.name() == "ground_clearance") {
        hits.push_back({"ground clearance", " m", std::stoi(name.substr(6)), g(i), bound, violated});  // "sample<i>"
      } else if (set.name() == "leg_limits") {
        const std::size_t at = name.find('@');
        const std::string margin = name.substr(0, at);
        hits.push_back({limit_name(margin, o.leg), margin_unit(margin), std::stoi(name.substr(at + 1)), g(i), bound, violated});
      } else {
        r.active_constraints.push_back(set.name() + "." + name + " = " + short_number(g(i)) + (violated ? " (VIOLATED)" : ""));
      }
    }
  }
  std::stable_sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.what < b.what; });
  const auto sample_time = [&](int i) { return short_number(c.duration * i / (o.samples - 1)); };
  for (std::size_t a = 0; a < hits.size();) {
    std::size_t e = a + 1;  // [a, e): one kind, consecutive samples, same violated flag
    while (e < hits.size() && hits[e].what == hits[a].what && hits[e].sample == hits[e - 1].sample + 1 &&
           hits[e].violated == hits[a].violated)
      ++e;
    const Hit* worst = &hits[a];
    for (std::size_t k = a; k < e; ++k)
      if (hits[k].value - hits[k].bound < worst->value - worst->bound) worst = &hits[k];
    const Hit& first = hits[a];
    const Hit& last = hits[e - 1];
    std::string text = first.what + " at t = " + sample_time(first.sample);
    if (e - a == 1)
      text += " s (sample " + std::to_string(first.sample) + "): ";
    else
      text += "-" + sample_time(last.sample) + " s (samples " + std::to_string(first.sample) + "-" + std::to_string(last.sample) +
              "): least ";
    text += "margin " + short_number(worst->value) + first.unit + ", bound " + short_number(worst->bound) + first.unit;
    r.active_constraints.push_back(text + (first.violated ? " (VIOLATED)" : ""));
    a = e;
  }
  return r;
}

}  // namespace landergait::problems
