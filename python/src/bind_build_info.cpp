#include <pybind11/stl.h>

#include "bindings.hpp"
#include "landergait/build_info.hpp"

namespace py = pybind11;

namespace landergait::python {

void bind_build_info(py::module_& m) {
  m.def(
      "build_info",
      [] {
        const BuildInfo b = build_info();
        py::dict d;
        d["version"] = b.version;
        d["git_commit"] = b.git_commit;
        d["build_type"] = b.build_type;
        d["compiler"] = b.compiler;
        d["shared_libraries"] = b.shared_libraries;
        d["ipopt"] = b.ipopt;
        d["nlopt"] = b.nlopt;
        d["ceres"] = b.ceres;
        d["eigen"] = b.eigen;
        d["kernel"] = b.kernel;
        d["kernels_built"] = b.kernels_built;
        return d;
      },
      "The program version, git commit, library versions and sample kernel (as `lander-gait --version`).");
  m.attr("__version__") = build_info().version;
}

}  // namespace landergait::python
