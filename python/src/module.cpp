// The compiled part of the `landergait` Python package (python/landergait/).
#include "bindings.hpp"
#include "landergait/common/input_error.hpp"

PYBIND11_MODULE(_landergait, m) {
  m.doc() = "LanderGait: gait and energy optimisation of a four-legged walking lander";
  // Bad input raises landergait.InputError (a ValueError) with the C++ message.
  pybind11::register_exception<landergait::InputError>(m, "InputError", PyExc_ValueError);
  landergait::python::bind_build_info(m);
  landergait::python::bind_lander(m);
  landergait::python::bind_foot_path(m);
  landergait::python::bind_energy(m);
  landergait::python::bind_cycle(m);
  landergait::python::bind_study(m);
}
