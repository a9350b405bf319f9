// Sweep expansion: the cartesian product of the sweep axes, and the lander
// and problem options at one sweep point.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "landergait/problems/study.hpp"
#include "landergait/format.hpp"

namespace landergait::problems {

namespace {


double tallest_obstacle(const GroundProfile& g) {
  double tallest = 0.0;
  for (const Obstacle& o : g.obstacles())
    for (double h : o.h) tallest = std::max(tallest, h);
  return tallest;
}

}  // namespace

std::vector<SweepPoint> expand_sweeps(const Study& study) {
  const StudySweeps& w = study.sweeps;
  GravityValue base_gravity;
  base_gravity.vector = study.lander.gravity_world;
  base_gravity.label = format_number(study.lander.gravity_world.norm());
  const std::vector<GravityValue> gravity = w.gravity.empty() ? std::vector<GravityValue>{base_gravity} : w.gravity;
  const std::vector<double> step = w.step_length.empty() ? std::vector<double>{study.problem.step_length} : w.step_length;
  const std::vector<double> height =
      w.obstacle_height.empty() ? std::vector<double>{tallest_obstacle(study.problem.ground)} : w.obstacle_height;
  const std::vector<double> duration = w.duration.empty() ? std::vector<double>{study.problem.duration} : w.duration;

  std::vector<SweepPoint> points;
  for (const GravityValue& g : gravity)
    for (double l : step)
      for (double h : height)
        for (double T : duration) {
          SweepPoint p;
          p.index = static_cast<int>(points.size());
          p.gravity = g;
          p.step_length = l;
          p.obstacle_height = h;
          p.duration = T;
          std::vector<std::string> parts;
          if (!w.gravity.empty()) parts.push_back("gravity=" + g.label + (g.label == format_number(g.vector.norm()) ? " m/s^2" : ""));
          if (!w.step_length.empty()) parts.push_back("step_length=" + format_number(l) + " m");
          if (!w.obstacle_height.empty()) parts.push_back("obstacle_height=" + format_number(h) + " m");
          if (!w.duration.empty()) parts.push_back("duration=" + format_number(T) + " s");
          for (std::size_t i = 0; i < parts.size(); ++i) p.label += (i ? ", " : "") + parts[i];
          if (p.label.empty()) p.label = "base";
          points.push_back(p);
        }
  return points;
}

LanderModel lander_at(const Study& study, const SweepPoint& point) {
  LanderModel m = study.lander;
  m.gravity_world = point.gravity.vector;
  return m;
}

SwingProblemOptions problem_at(const Study& study, const SweepPoint& point) {
  SwingProblemOptions o = study.problem;
  const double time_scale = point.duration / study.problem.duration;
  const double length_scale = point.step_length / study.problem.step_length;
  o.duration = point.duration;
  o.step_length = point.step_length;
  for (FootViaPoint<double>& v : o.start) {
    v.time *= time_scale;
    v.forward *= length_scale;
  }
  const double tallest = tallest_obstacle(study.problem.ground);
  if (tallest > 0.0 && point.obstacle_height != tallest) {
    const double k = point.obstacle_height / tallest;
    std::vector<Obstacle> scaled = study.problem.ground.obstacles();
    for (Obstacle& ob : scaled)
      for (double& h : ob.h) h *= k;
    o.ground = GroundProfile(std::move(scaled));
  }
  return o;
}

std::string file_safe(const std::string& label) {
  std::string out;
  for (char c : label) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
    if (keep) {
      out += c;
    } else if (!out.empty() && out.back() != '-') {
      out += '-';
    }
  }
  while (!out.empty() && (out.back() == '-' || out.back() == '.')) out.pop_back();
  return out.empty() ? "solver" : out;
}

}  // namespace landergait::problems
