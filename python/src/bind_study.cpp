#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/problems/study.hpp"
#include "landergait/problems/swing_study_problem.hpp"

namespace py = pybind11;

namespace landergait::python {

void bind_study(py::module_& m) {
  using problems::Study;
  py::class_<Study>(m, "Study", "A study read from its YAML file (docs/studies.md), read-only.")
      .def_readonly("source", &Study::source)
      .def_readonly("name", &Study::name)
      .def_readonly("description", &Study::description)
      .def_readonly("lander_source", &Study::lander_source)
      .def_readonly("lander", &Study::lander)
      .def_readonly("jobs", &Study::jobs)
      .def_property_readonly("solvers",
                             [](const Study& s) {
                               std::vector<std::string> labels;
                               for (const problems::StudySolver& v : s.solvers) labels.push_back(v.label);
                               return labels;
                             })
      .def_readonly("problem_type", &Study::problem_type)
      .def_property_readonly("leg", [](const Study& s) { return problems::swing_options(*s.problem).leg.number(); },
                             "1..4, as the file says; swing_via_points only")
      .def_property_readonly("samples", [](const Study& s) { return problems::swing_options(*s.problem).samples; },
                             "swing_via_points only")
      .def_property_readonly("metric", [](const Study& s) { return metric_name(s.energy.metric); })
      .def_property_readonly("smoothing", [](const Study& s) {
        const Smoothing sm = s.problem->smoothing();  // the problem's widths (scaled defaults included)
        py::dict d;
        d["velocity"] = sm.velocity;
        d["power"] = sm.power;
        d["force"] = sm.force;
        d["brake"] = sm.brake;
        return d;
      }, "the smoothing widths the solvers optimise with (m/s, W, N, m/s): smoothing_scales for LegEnergyEvaluator")
      .def_property_readonly("sweep_points", [](const Study& s) {
        std::vector<std::string> labels;
        for (const problems::SweepPoint& p : problems::expand_sweeps(s)) labels.push_back(p.label);
        return labels;
      })
      .def(
          "path",
          [](const Study& s, const Eigen::VectorXd& x, int sweep_point) {
            const std::vector<problems::SweepPoint> points = problems::expand_sweeps(s);
            if (sweep_point < 1 || sweep_point > static_cast<int>(points.size()))
              throw InputError("sweep point " + std::to_string(sweep_point) + ": must be 1.." +
                               std::to_string(points.size()));
            const problems::SweepPoint& p = points[static_cast<std::size_t>(sweep_point - 1)];
            const std::shared_ptr<const problems::StudyProblem> problem = problems::problem_at(s, p);
            const auto* swing = dynamic_cast<const problems::SwingStudyProblem*>(problem.get());
            if (!swing) throw InputError("path: the study's problem is " + s.problem_type + ", not swing_via_points");
            const problems::SwingSetup& setup = *swing->setup();
            if (x.size() != setup.variable_count())
              throw InputError("x has " + std::to_string(x.size()) + " entries, the problem has " +
                               std::to_string(setup.variable_count()) + " variables");
            return setup.decode(x).path;
          },
          py::arg("x"), py::arg("sweep_point") = 1,
          "The foot path of a variable vector (a record's best_x) at a sweep point (1-based, as in runs.json)")
      .def("__repr__", [](const Study& s) { return "<Study '" + s.name + "' from " + s.source + ">"; });

  m.def("load_study", &problems::load_study, py::arg("path"),
        "Read a study file; raises InputError naming the file, key and problem.");
  m.def("parse_study", &problems::parse_study, py::arg("text"), py::arg("source") = "<string>",
        py::arg("base_dir") = ".", "Read study YAML text (relative paths from base_dir).");
  m.def("check_study", &problems::validate_study, py::arg("study"),
        "Everything that can be checked without running (sweep points, solver options); raises InputError.");
  m.def(
      "run_study",
      [](const Study& study, const std::string& output_dir, int jobs, bool plots,
         const std::function<void(const std::string&)>& progress) {
        problems::StudyRunOptions options;
        options.output_dir = output_dir;
        options.jobs = jobs;
        options.plots = plots ? 1 : 0;
        if (progress) {
          options.progress = [&progress](const problems::StudyProgress& p) {
            py::gil_scoped_acquire gil;  // the runner calls from its own threads
            progress(problems::format_progress(p));
          };
        }
        problems::StudyResult r;
        {
          py::gil_scoped_release release;
          r = problems::run_study(study, options);
        }
        py::dict d;
        d["output_dir"] = output_dir;
        d["runs_finished"] = r.runs.size();
        d["runs_total"] = r.runs_total;
        d["interrupted"] = r.interrupted;
        d["wall_time_s"] = r.wall_time_s;
        d["files"] = r.files;
        d["warnings"] = r.warnings;
        return d;
      },
      py::arg("study"), py::arg("output_dir"), py::kw_only(), py::arg("jobs") = 0, py::arg("plots") = false,
      py::arg("progress") = nullptr,
      "Run a study and write its results folder (runs.json, runs.csv, summary.md, trajectories; plots if "
      "plots=True). `progress` gets one line per event. Returns what was written; read the records with "
      "landergait.read_runs(output_dir).");
}

}  // namespace landergait::python
