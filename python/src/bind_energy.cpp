#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/trajectory/foot_trajectory.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/kinematics/step_frame.hpp"

namespace py = pybind11;

namespace landergait::python {

namespace {

// An N x 3 array of one per-actuator series.
Eigen::MatrixXd rows(const std::vector<std::array<double, 3>>& v) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int j = 0; j < 3; ++j) out(static_cast<Eigen::Index>(i), j) = v[i][static_cast<std::size_t>(j)];
  return out;
}

// Foot samples in O0 from NumPy: t (N,), position, velocity, acceleration (N, 3).
FootTrajectory trajectory_from_arrays(const Eigen::VectorXd& t, const Eigen::MatrixXd& p, const Eigen::MatrixXd& v,
                                      const Eigen::MatrixXd& a) {
  const Eigen::Index n = t.size();
  const auto check = [n](const Eigen::MatrixXd& x, const char* name) {
    if (x.rows() != n || x.cols() != 3)
      throw InputError(std::string("trajectory: ") + name + " is " + std::to_string(x.rows()) + " x " +
                       std::to_string(x.cols()) + ", expected " + std::to_string(n) + " x 3 (one row per time)");
  };
  check(p, "position");
  check(v, "velocity");
  check(a, "acceleration");
  FootTrajectory samples(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    FootSample<double>& s = samples[static_cast<std::size_t>(i)];
    s.time = t(i);
    s.position = p.row(i).transpose();
    s.velocity = v.row(i).transpose();
    s.acceleration = a.row(i).transpose();
  }
  validate_trajectory(samples, "trajectory");
  return samples;
}

EnergyOptions make_options(const std::string& metric, bool smoothing, const py::dict& smoothing_scales, bool gradient,
                           bool margins, bool margin_jacobian, bool time_series, const std::string& instruction_set) {
  EnergyOptions o;
  o.metric = metric_from_name(metric);
  o.smoothing = smoothing_from(smoothing, smoothing_scales);
  o.gradient = gradient;
  o.margins = margins;
  o.margin_jacobian = margin_jacobian;
  o.time_series = time_series;
  o.instruction_set = instruction_set;
  return o;
}

// The evaluator with its leg's step frame, so Python passes step-frame paths.
struct LegEvaluator {
  LegEnergyEvaluator evaluator;
  StepFrame frame;
};

}  // namespace

Smoothing smoothing_from(bool enabled, const py::dict& scales) {
  Smoothing s;
  s.enabled = enabled;
  for (const auto& item : scales) {
    const std::string key = py::str(item.first);
    const double value = item.second.cast<double>();
    if (!(value > 0.0)) throw InputError("smoothing_scales['" + key + "']: must be positive");
    if (key == "velocity") s.velocity = value;
    else if (key == "power") s.power = value;
    else if (key == "force") s.force = value;
    else if (key == "brake") s.brake = value;
    else throw InputError("smoothing_scales: unknown key '" + key + "' (velocity, power, force, brake)");
  }
  return s;
}

void bind_energy(py::module_& m) {
  py::class_<ActuatorEnergyReport>(m, "ActuatorEnergyReport", "One actuator's figures (exact terms; J, N, W, A).")
      .def_readonly("energy", &ActuatorEnergyReport::energy)
      .def_readonly("positive_work", &ActuatorEnergyReport::positive_work)
      .def_readonly("negative_work", &ActuatorEnergyReport::negative_work)
      .def_readonly("electrical", &ActuatorEnergyReport::electrical)
      .def_readonly("peak_force", &ActuatorEnergyReport::peak_force)
      .def_readonly("peak_power", &ActuatorEnergyReport::peak_power)
      .def_readonly("rms_current", &ActuatorEnergyReport::rms_current);

  py::class_<PhaseEnergy>(m, "PhaseEnergy")
      .def_readonly("name", &PhaseEnergy::name)
      .def_readonly("start", &PhaseEnergy::start)
      .def_readonly("end", &PhaseEnergy::end)
      .def_readonly("energy", &PhaseEnergy::energy);

  py::class_<LimitViolation>(m, "LimitViolation")
      .def_property_readonly("leg", [](const LimitViolation& v) { return v.leg.number(); }, "1..4")
      .def_readonly("time", &LimitViolation::time)
      .def_readonly("limit", &LimitViolation::limit)
      .def_readonly("value", &LimitViolation::value)
      .def_readonly("bound", &LimitViolation::bound)
      .def("__str__", &LimitViolation::describe);

  py::class_<EnergyReport>(m, "EnergyReport", "The result of one evaluation (docs/energy.md).")
      .def_property_readonly("leg", [](const EnergyReport& r) { return r.leg.number(); }, "1..4")
      .def_property_readonly("metric", [](const EnergyReport& r) { return metric_name(r.metric); })
      .def_readonly("total", &EnergyReport::total, "J, the cost (smoothed when smoothing is on)")
      .def_readonly("total_exact", &EnergyReport::total_exact, "J, the same with exact terms")
      .def_property_readonly("actuators",
                             [](const EnergyReport& r) { return std::vector<ActuatorEnergyReport>(r.actuators.begin(), r.actuators.end()); })
      .def_readonly("phases", &EnergyReport::phases)
      .def_readonly("min_stroke_margin", &EnergyReport::min_stroke_margin)
      .def_readonly("min_force_margin", &EnergyReport::min_force_margin)
      .def_readonly("min_power_margin", &EnergyReport::min_power_margin)
      .def_readonly("min_hooke_margin", &EnergyReport::min_hooke_margin)
      .def_readonly("max_condition_number", &EnergyReport::max_condition_number)
      .def_readonly("violations", &EnergyReport::violations)
      .def_property_readonly("feasible", &EnergyReport::feasible)
      .def_readonly("gradient", &EnergyReport::gradient, "d total / d parameters (FootPath.parameter_names)")
      .def_readonly("margins", &EnergyReport::margins)
      .def_readonly("margin_jacobian", &EnergyReport::margin_jacobian)
      .def_readonly("jacobian_samples", &EnergyReport::jacobian_samples)
      .def_property_readonly(
          "series",
          [](const EnergyReport& r) {
            py::dict d;
            d["time"] = r.series.time;
            d["force"] = rows(r.series.force);
            d["friction"] = rows(r.series.friction);
            d["power"] = rows(r.series.power);
            d["current"] = rows(r.series.current);
            d["electrical"] = rows(r.series.electrical);
            return d;
          },
          "time (N,) and per-actuator force, friction, power, current, electrical (N, 3); needs time_series=True");

  py::class_<LegEvaluator>(m, "LegEnergyEvaluator",
                           "Actuator energy of one swing leg (leg 1..4, as everywhere). Immutable; evaluate "
                           "as often as wanted.")
      .def(py::init([](const LanderModel& lander, int leg, const std::string& metric, bool smoothing,
                       const py::dict& smoothing_scales, bool gradient, bool margins, bool margin_jacobian,
                       bool time_series, const std::string& instruction_set) {
             const LegNumber number(leg);  // throws InputError unless 1..4
             return LegEvaluator{LegEnergyEvaluator(lander, number,
                                                    make_options(metric, smoothing, smoothing_scales, gradient,
                                                                 margins, margin_jacobian, time_series,
                                                                 instruction_set)),
                                 step_frame(lander, number)};
           }),
           py::arg("lander"), py::arg("leg") = 1, py::kw_only(), py::arg("metric") = "electrical",
           py::arg("smoothing") = true, py::arg("smoothing_scales") = py::dict(), py::arg("gradient") = false, py::arg("margins") = false,
           py::arg("margin_jacobian") = false, py::arg("time_series") = false, py::arg("instruction_set") = "auto")
      .def_property_readonly("leg", [](const LegEvaluator& e) { return e.evaluator.leg().number().number(); }, "1..4")
      .def_property_readonly("instruction_set", [](const LegEvaluator& e) { return e.evaluator.instruction_set(); })
      .def_property_readonly("metric", [](const LegEvaluator& e) { return metric_name(e.evaluator.options().metric); })
      .def(
          "evaluate",
          [](const LegEvaluator& e, const FootPath<double>& path, int samples) {
            if (samples < 2) throw InputError("samples " + std::to_string(samples) + ": need at least 2");
            const ParametrizedTrajectory tr = parametrize_in_leg(path, e.frame, samples);
            py::gil_scoped_release release;
            return e.evaluator.evaluate(tr);
          },
          py::arg("path"), py::arg("samples") = kPaperSampleCount,
          "Energy along a step-frame FootPath sampled at `samples` uniform times; with gradient=True, "
          "the exact gradient with respect to path.parameter_names")
      .def(
          "evaluate_samples",
          [](const LegEvaluator& e, const Eigen::VectorXd& t, const Eigen::MatrixXd& p, const Eigen::MatrixXd& v,
             const Eigen::MatrixXd& a) {
            const FootTrajectory tr = trajectory_from_arrays(t, p, v, a);
            py::gil_scoped_release release;
            return e.evaluator.evaluate(tr);
          },
          py::arg("t"), py::arg("position"), py::arg("velocity"), py::arg("acceleration"),
          "Energy along sampled foot motion in the leg base frame O0: t (N,), the others (N, 3); no gradient");

  m.def("margin_names", &margin_names, "Names of the per-sample margins, in EnergyReport.margins order.");
  m.attr("METRICS") = std::vector<std::string>{"positive_work", "absolute_work", "net_work", "electrical"};
}

}  // namespace landergait::python
