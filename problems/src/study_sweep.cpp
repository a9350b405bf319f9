// Sweep expansion: the cartesian product of the sweep axes, and the lander
// and problem at one sweep point.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "landergait/problems/study.hpp"
#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "study_documents.hpp"

namespace landergait::problems {

std::vector<SweepPoint> expand_sweeps(const Study& study) {
  GravityValue base_gravity;
  base_gravity.vector = study.lander.gravity_world;
  base_gravity.label = format_number(study.lander.gravity_world.norm());
  std::vector<SweepPoint> points(1);
  points[0].gravity = base_gravity;
  // Nested loops, the first axis slowest: each axis multiplies the points so far.
  for (const SweepAxis& a : study.sweeps.axes) {
    std::vector<SweepPoint> next;
    for (const SweepPoint& p : points)
      for (std::size_t i = 0; i < a.size(); ++i) {
        SweepPoint q = p;
        SweepValue v;
        v.kind = a.kind;
        v.axis = a.name;
        v.unit = a.unit;
        if (a.kind == SweepAxis::Kind::Gravity) {
          const GravityValue& g = a.gravity[i];
          q.gravity = g;
          v.value = g.vector.norm();
          v.text = g.label + (g.label == format_number(g.vector.norm()) ? " m/s^2" : "");
        } else {
          v.value = a.values[i];
          const std::size_t choice = static_cast<std::size_t>(v.value);  // a labelled axis holds 1..labels.size()
          v.text = !a.labels.empty() && choice >= 1 && choice <= a.labels.size()
                       ? a.labels[choice - 1]
                       : format_number(v.value) + (a.unit.empty() ? "" : " " + a.unit);
        }
        q.values.push_back(v);
        next.push_back(q);
      }
    points = std::move(next);
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    SweepPoint& p = points[i];
    p.index = static_cast<int>(i);
    for (std::size_t k = 0; k < p.values.size(); ++k) p.label += (k ? ", " : "") + p.values[k].axis + "=" + p.values[k].text;
    if (p.label.empty()) p.label = "base";
  }
  return points;
}

namespace detail {

PointModel model_at(const Study& study, const SweepPoint& point) {
  const std::string context = study.source + ": sweep point " + std::to_string(point.index + 1) + " (" + point.label + ")";
  if (point.values.empty()) {  // nothing swept: the study as read
    PointModel m;
    m.lander = study.lander;
    m.lander_source = study.lander_source;
    m.energy = study.energy;
    m.smoothing_location = study.smoothing_location;
    m.problem_type = study.problem_type;
    m.problem = study.problem;
    return m;
  }
  try {
    PointDocuments docs(study.text, study.source, study.base_dir);
    for (const SweepValue& v : point.values)
      if (v.kind == SweepAxis::Kind::KeyPath) docs.apply(v.axis, v.value);
    return read_point(docs, study.source, context, &point);
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(context, 0) == 0) throw;
    throw InputError(context + ": " + what);
  }
}

}  // namespace detail

LanderModel lander_at(const Study& study, const SweepPoint& point) { return detail::model_at(study, point).lander; }

std::shared_ptr<const StudyProblem> problem_at(const Study& study, const SweepPoint& point) {
  return detail::model_at(study, point).problem;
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
