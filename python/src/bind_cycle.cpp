#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/gait/gait.hpp"
#include "landergait/gait/gait_cycle.hpp"

namespace py = pybind11;

namespace landergait::python {

namespace {

/// An (N, 4, width) array of one per-leg, per-sample quantity: out(i, leg, k) = get(sample i, leg, k).
template <class Get>
py::array_t<double> per_leg(const std::vector<CycleSample>& samples, py::ssize_t width, Get get) {
  py::array_t<double> a({static_cast<py::ssize_t>(samples.size()), static_cast<py::ssize_t>(kLegCount), width});
  auto v = a.mutable_unchecked<3>();
  for (py::ssize_t i = 0; i < v.shape(0); ++i)
    for (int leg = 0; leg < kLegCount; ++leg)
      for (py::ssize_t k = 0; k < width; ++k) v(i, leg, k) = get(samples[static_cast<std::size_t>(i)], static_cast<std::size_t>(leg), static_cast<std::size_t>(k));
  return a;
}

/// An (N, 4, 3) array of one actuator quantity per leg.
template <class Get>
py::array_t<double> per_actuator(const std::vector<CycleSample>& samples, Get get) {
  return per_leg(samples, 3, [&](const CycleSample& s, std::size_t leg, std::size_t j) { return get(s.terms[leg].actuators[j]); });
}

/// The per-sample report as NumPy arrays (docs/python.md, "Gait cycles").
py::dict sample_report(const GaitCycleResult& r) {
  const std::vector<CycleSample>& s = r.samples;
  const Eigen::Index n = static_cast<Eigen::Index>(s.size());
  Eigen::VectorXd time(n), stability(n);
  Eigen::VectorXi phase(n);
  Eigen::MatrixXd body(n, 3), mass_centre(n, 3);
  py::array_t<bool> stance({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(kLegCount)});
  auto st = stance.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < n; ++i) {
    const CycleSample& c = s[static_cast<std::size_t>(i)];
    time(i) = c.lander.time;
    phase(i) = c.phase;
    stability(i) = c.stability_margin;
    body.row(i) = c.lander.pose.position.transpose();
    mass_centre.row(i) = c.mass_centre.transpose();
    for (int leg = 0; leg < kLegCount; ++leg) st(i, leg) = c.lander.feet[static_cast<std::size_t>(leg)].stance;
  }
  const auto contact = [&](double ContactMargins::*field) {
    return per_leg(s, 1, [field](const CycleSample& c, std::size_t leg, std::size_t) { return c.contacts[leg].*field; })
        .reshape({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(kLegCount)});
  };
  py::dict d;
  d["time"] = time;
  d["phase"] = phase;
  d["body_position"] = body;
  d["mass_centre"] = mass_centre;
  d["stability_margin"] = stability;
  d["stance"] = stance;
  d["foot_position"] = per_leg(s, 3, [](const CycleSample& c, std::size_t leg, std::size_t k) { return c.lander.feet[leg].position(static_cast<Eigen::Index>(k)); });
  d["foot_force"] = per_leg(s, 3, [](const CycleSample& c, std::size_t leg, std::size_t k) { return c.lander.feet[leg].force(static_cast<Eigen::Index>(k)); });
  d["normal_force"] = contact(&ContactMargins::normal_force);
  d["tangential_force"] = contact(&ContactMargins::tangential_force);
  d["friction_margin"] = contact(&ContactMargins::friction_margin);
  d["extension"] = per_leg(s, 3, [](const CycleSample& c, std::size_t leg, std::size_t j) { return c.lander.legs[leg].kinematics.struts[j].extension; });
  d["drive_force"] = per_leg(s, 3, [](const CycleSample& c, std::size_t leg, std::size_t j) { return c.lander.legs[leg].dynamics.drive_force[j]; });
  d["actuator_force"] = per_actuator(s, [](const ActuatorSample<double>& a) { return a.force; });
  d["friction"] = per_actuator(s, [](const ActuatorSample<double>& a) { return a.friction; });
  d["power"] = per_actuator(s, [](const ActuatorSample<double>& a) { return a.power; });
  d["current"] = per_actuator(s, [](const ActuatorSample<double>& a) { return a.current; });
  d["electrical"] = per_actuator(s, [](const ActuatorSample<double>& a) { return a.electrical; });
  d["margins"] = per_leg(s, kMarginsPerSample, [](const CycleSample& c, std::size_t leg, std::size_t k) { return c.terms[leg].margins[k]; });
  return d;
}

Eigen::MatrixXd per_actuator_energy(const CycleEnergy& e) {
  Eigen::MatrixXd m(kLegCount, 3);
  for (int leg = 0; leg < kLegCount; ++leg)
    for (int j = 0; j < 3; ++j) m(leg, j) = e.per_actuator[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)];
  return m;
}

/// A method of the evaluator taking (metric, smoothing) as Python's
/// (metric name, smoothing=, smoothing_scales=), computed without the GIL.
template <class Result>
auto with_smoothing(Result (GaitCycleEvaluator::*method)(EnergyMetric, const Smoothing&) const) {
  return [method](const GaitCycleEvaluator& e, const std::string& metric, bool smoothing, const py::dict& scales) {
    const EnergyMetric m = metric_from_name(metric);
    const Smoothing s = smoothing_from(smoothing, scales);
    py::gil_scoped_release release;
    return (e.*method)(m, s);
  };
}

}  // namespace

void bind_cycle(py::module_& m) {
  py::class_<GaitSpec>(m, "Gait", "A static crawl gait read from a gait file (docs/gait.md), read-only.")
      .def_readonly("name", &GaitSpec::name)
      .def_readonly("source", &GaitSpec::source)
      .def_readonly("step_length", &GaitSpec::step_length, "m")
      .def_readonly("samples_per_phase", &GaitSpec::samples_per_phase)
      .def_property_readonly("swing_order", [](const GaitSpec& g) {
        std::vector<int> legs;
        for (const GaitStep& s : g.steps) legs.push_back(s.leg.number());
        return legs;
      }, "leg numbers 1..4 in swing order (docs/conventions.md)")
      .def_property_readonly("parameter_names", &gait_parameter_names, "the free parameters, in parameters() order")
      .def("parameters", &gait_parameters, "the free parameters (start offset, shifts, durations, step length, via points)")
      .def("with_parameters", [](const GaitSpec& g, const Eigen::VectorXd& theta) {
        if (theta.size() != gait_parameters(g).size())
          throw InputError("gait parameters: " + std::to_string(theta.size()) + " values, expected " +
                           std::to_string(gait_parameters(g).size()) + " (Gait.parameter_names)");
        return with_gait_parameters(g, theta);
      }, py::arg("theta"), "This gait with parameters theta (step 4's shift recomputed to close the cycle)")
      .def("__repr__", [](const GaitSpec& g) { return "<Gait '" + g.name + "' from " + g.source + ">"; });
  m.def("load_gait", &load_gait, py::arg("path"), py::arg("lander"),
        "Load a gait file; leg names are looked up in `lander`. Raises InputError naming file, key path and problem.");
  m.def("parse_gait", &parse_gait, py::arg("text"), py::arg("source"), py::arg("lander"), "Parse gait YAML text.");

  py::class_<CyclePhase>(m, "CyclePhase")
      .def_readonly("name", &CyclePhase::name)
      .def_property_readonly("swing_leg", [](const CyclePhase& p) -> py::object {
        return p.swing_leg ? py::object(py::int_(p.swing_leg->number())) : py::object(py::none());
      }, "the swinging leg's number 1..4; None: four feet down")
      .def_readonly("start", &CyclePhase::start)
      .def_readonly("end", &CyclePhase::end)
      .def_readonly("first_sample", &CyclePhase::first_sample)
      .def_readonly("last_sample", &CyclePhase::last_sample)
      .def_readonly("min_stability_margin", &CyclePhase::min_stability_margin);

  py::class_<CycleEnergy>(m, "CycleEnergy", "One metric's energy of a cycle (exact terms; J, J/m).")
      .def_property_readonly("metric", [](const CycleEnergy& e) { return metric_name(e.metric); })
      .def_readonly("total", &CycleEnergy::total)
      .def_readonly("per_phase", &CycleEnergy::per_phase)
      .def_readonly("per_leg", &CycleEnergy::per_leg)
      .def_property_readonly("per_actuator", &per_actuator_energy, "(4, 3): leg, actuator")
      .def_readonly("per_metre", &CycleEnergy::per_metre, "J/m, cost of transport")
      .def_readonly("dimensionless", &CycleEnergy::dimensionless, "E / (m g d)");

  py::class_<ContactFlag>(m, "ContactFlag", "A stance foot that pulls on the ground or slips.")
      .def_property_readonly("leg", [](const ContactFlag& f) { return f.leg.number(); }, "1..4")
      .def_readonly("time", &ContactFlag::time)
      .def_property_readonly("normal_force", [](const ContactFlag& f) { return f.margins.normal_force; })
      .def_property_readonly("tangential_force", [](const ContactFlag& f) { return f.margins.tangential_force; })
      .def_property_readonly("friction_margin", [](const ContactFlag& f) { return f.margins.friction_margin; })
      .def_readonly("pulling", &ContactFlag::pulling)
      .def_readonly("slipping", &ContactFlag::slipping);

  py::class_<GaitCycleResult>(m, "CycleResult", "One evaluated gait cycle (docs/gait.md).")
      .def_readonly("gait", &GaitCycleResult::gait)
      .def_readonly("duration", &GaitCycleResult::duration, "s")
      .def_readonly("distance", &GaitCycleResult::distance, "m")
      .def_readonly("mass", &GaitCycleResult::mass, "kg")
      .def_readonly("gravity", &GaitCycleResult::gravity, "m/s^2")
      .def_readonly("phases", &GaitCycleResult::phases)
      .def_property_readonly("energy", [](const GaitCycleResult& r) {
        py::dict d;
        for (const CycleEnergy& e : r.energy) d[py::str(metric_name(e.metric))] = e;
        return d;
      }, "metric name -> CycleEnergy, every metric")
      .def_readonly("contact_flags", &GaitCycleResult::contact_flags)
      .def_readonly("min_stability_margin", &GaitCycleResult::min_stability_margin, "m")
      .def_property_readonly("samples", &sample_report,
                             "time, phase, stability_margin (N,); body_position, mass_centre (N, 3); stance, normal_force, "
                             "tangential_force, friction_margin (N, 4); foot_position, foot_force (N, 4, 3, W); extension, "
                             "drive_force, actuator_force (drive + friction), friction, power, current, electrical (N, 4, 3); "
                             "margins (N, 4, 24, margin_names() order)");

  py::class_<CycleEnergyGradient>(m, "CycleGradient", "A cycle's smoothed energy and its exact gradient.")
      .def_readonly("value", &CycleEnergyGradient::value, "J per cycle")
      .def_readonly("gradient", &CycleEnergyGradient::gradient, "dE/dtheta, Gait.parameter_names order")
      .def_readonly("names", &CycleEnergyGradient::names);

  py::class_<GaitCycleEvaluator>(m, "GaitCycleEvaluator", "One cycle of a static crawl gait on a lander. Immutable.")
      .def(py::init<const LanderModel&, GaitSpec>(), py::arg("lander"), py::arg("gait"))
      .def_property_readonly("gait", &GaitCycleEvaluator::gait)
      .def_property_readonly("duration", &GaitCycleEvaluator::duration)
      .def(
          "evaluate",
          [](const GaitCycleEvaluator& e) {
            py::gil_scoped_release release;
            return e.evaluate();
          },
          "The cycle: energy of every metric, phases, per-sample report, contact flags. Raises InputError for a "
          "foot outside its workspace, a swing foot below the ground, a lost static stability, an unbalanced support.")
      .def("smoothed_energy", with_smoothing(&GaitCycleEvaluator::smoothed_energy), py::arg("metric") = "electrical",
           py::kw_only(), py::arg("smoothing") = true, py::arg("smoothing_scales") = py::dict(),
           "J per cycle with the smoothing's terms: the function energy_gradient differentiates")
      .def("energy_gradient", with_smoothing(&GaitCycleEvaluator::energy_gradient), py::arg("metric") = "electrical",
           py::kw_only(), py::arg("smoothing") = true, py::arg("smoothing_scales") = py::dict(),
           "The smoothed energy and its exact gradient w.r.t. Gait.parameter_names (timing: shift_duration1..4, "
           "swing_duration1..4)");
}

}  // namespace landergait::python
