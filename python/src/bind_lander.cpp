#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "landergait/model/lander_io.hpp"

namespace py = pybind11;

namespace landergait::python {

void bind_lander(py::module_& m) {
  // Immutable from Python: a lander is read from a file (docs/lander-file.md).
  py::class_<LanderModel>(m, "LanderModel", "A lander description (body, four legs, limits), read-only.")
      .def_readonly("name", &LanderModel::name)
      .def_readonly("source", &LanderModel::source, "the file it came from")
      .def_property_readonly("gravity", [](const LanderModel& l) { return Vec3(l.gravity_world); },
                             "m/s^2, world frame (z up)")
      .def("__repr__", [](const LanderModel& l) { return "<LanderModel '" + l.name + "' from " + l.source + ">"; });
  m.def("load_lander", &load_lander, py::arg("path"),
        "Load and validate a lander file; raises InputError naming the file, key path and problem.");
  m.def("parse_lander", &parse_lander, py::arg("text"), py::arg("source") = "<string>",
        "Parse lander YAML text; `source` names it in error messages.");
  m.def("default_lander", &default_lander, "The reference lunar lander embedded in the library.");
  m.def("default_lander_text", &default_lander_text, "The embedded reference lander's YAML text.");
}

}  // namespace landergait::python
