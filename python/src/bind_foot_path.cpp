#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "landergait/model/leg_number.hpp"
#include "landergait/trajectory/foot_path.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/kinematics/step_frame.hpp"

namespace py = pybind11;

namespace landergait::python {

namespace {
using Path = FootPath<double>;
using Via = FootViaPoint<double>;

// Samples as rows (N x 3), the NumPy habit; the C++ struct holds columns.
py::dict samples_dict(const FootSamples<double>& s) {
  py::dict d;
  d["t"] = Eigen::VectorXd(s.t);
  d["position"] = Eigen::MatrixXd(s.position.transpose());
  d["velocity"] = Eigen::MatrixXd(s.velocity.transpose());
  d["acceleration"] = Eigen::MatrixXd(s.acceleration.transpose());
  return d;
}
}  // namespace

void bind_foot_path(py::module_& m) {
  // Keyword-only fields: ViaPoint(time=..., forward=..., height=...) cannot be
  // mistaken for an (x, y, z) triple.
  py::class_<Via>(m, "ViaPoint", "One interior via point of a step, in the step frame (s, m).")
      .def(py::init([](double time, double forward, double height, double lateral) {
             return Via::at(time).with_forward(forward).with_height(height).with_lateral(lateral);
           }),
           py::kw_only(), py::arg("time"), py::arg("forward"), py::arg("height"), py::arg("lateral") = 0.0)
      .def_readwrite("time", &Via::time, "s, strictly inside (0, duration)")
      .def_readwrite("forward", &Via::forward, "m, step-frame x")
      .def_readwrite("height", &Via::height, "m, step-frame z")
      .def_readwrite("lateral", &Via::lateral, "m, step-frame y (not an optimisation parameter)")
      .def("__repr__", [](const Via& v) {
        return "ViaPoint(time=" + std::to_string(v.time) + ", forward=" + std::to_string(v.forward) +
               ", height=" + std::to_string(v.height) + ", lateral=" + std::to_string(v.lateral) + ")";
      });

  py::class_<Path>(m, "FootPath",
                   "Quintic via-point foot path in the step frame (x forward, y left, z up; origin at the "
                   "start), at rest at both ends (docs/trajectories.md).")
      .def(py::init<const double&, const Vec3&, const std::vector<Via>&>(), py::arg("duration"),
           py::arg("end_position"), py::arg("via_points"))
      .def_property_readonly("duration", &Path::duration)
      .def_property_readonly("end_position", [](const Path& p) { return Vec3(p.end_position()); })
      .def_property("via_points", &Path::via_points, &Path::set_via_points)
      .def_property_readonly("knot_times", &Path::knot_times)
      .def_property_readonly("parameter_names", &Path::parameter_names,
                             "t1..tK, x1..xK, z1..zK: the order of parameters() and of the energy gradient")
      .def("parameters", [](const Path& p) { return Eigen::VectorXd(p.parameters()); })
      .def("set_parameters", [](Path& p, const Eigen::VectorXd& theta) { p.set_parameters(theta); },
           py::arg("theta"))
      .def(
          "evaluate",
          [](const Path& p, double t) {
            const FootState<double> s = p.evaluate(t);
            return py::make_tuple(Vec3(s.position), Vec3(s.velocity), Vec3(s.acceleration));
          },
          py::arg("t"), "(position, velocity, acceleration) at time t")
      .def("sample", [](const Path& p, int count) { return samples_dict(p.sample(count)); },
           py::arg("count") = kPaperSampleCount,
           "dict of t (N,) and position, velocity, acceleration (N, 3) at N uniform times");

  m.def("paper_swing_step", &paper_swing_step, "The paper's step: 100 s, 0.1 m forward, via heights 20, 50, 20 mm.");
  m.def("fast_paper_swing_step", &fast_paper_swing_step, py::arg("duration") = 2.0,
        "The paper's step with its times scaled to `duration` (s).");
  m.def("paper_swing_via_points", &paper_swing_via_points<double>, py::arg("duration") = kPaperStepDuration);
  m.attr("PAPER_SAMPLE_COUNT") = kPaperSampleCount;
  m.def(
      "step_frame",
      [](const LanderModel& lander, int leg) {
        const StepFrame f = step_frame(lander, LegNumber(leg));  // legs 1..4
        return py::make_tuple(Vec3(f.origin), Mat3(f.rotation));
      },
      py::arg("lander"), py::arg("leg"),
      "(origin, rotation) of a leg's step frame in its base frame O0: p_O0 = origin + rotation @ p_step");
}

}  // namespace landergait::python
