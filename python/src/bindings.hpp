#pragma once
// The Python module _landergait is bound one concern a file; each file adds
// its classes and functions to the module. A new binding (e.g. the
// whole-lander cycle evaluator) is one more bind_*.cpp and one line in module.cpp.
#include <pybind11/pybind11.h>

#include "landergait/energy/energy_model.hpp"

namespace landergait::python {

void bind_lander(pybind11::module_& m);     // lander files, the embedded reference lander
void bind_foot_path(pybind11::module_& m);  // quintic via-point foot paths
void bind_energy(pybind11::module_& m);     // LegEnergyEvaluator and its report
void bind_cycle(pybind11::module_& m);      // gait files, GaitCycleEvaluator, its report and gradient
void bind_study(pybind11::module_& m);      // studies: load, check, run
void bind_build_info(pybind11::module_& m); // version, commit, libraries, kernel

/// The smoothing of `smoothing=`, `smoothing_scales=` (keys velocity, power,
/// force; positive). Throws InputError for another key or a value <= 0.
Smoothing smoothing_from(bool enabled, const pybind11::dict& scales);

}  // namespace landergait::python
