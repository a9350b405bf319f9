#pragma once
// The inputs a study gives its problem type, as the reader builds them for a
// study file in data/studies/ on the reference lander and the electrical
// metric: shared by the tests that build study problems from YAML text.
#include <string>

#include "landergait/model/lander_io.hpp"
#include "landergait/problems/study_problem.hpp"

namespace landergait::test {

inline problems::StudyProblemInputs electrical_study_inputs() {
  problems::StudyProblemInputs in;
  in.lander = default_lander();
  in.energy.metric = EnergyMetric::Electrical;
  in.base_dir = std::string(LANDERGAIT_DATA_DIR) + "/studies";
  in.source = "study.yaml";
  in.context = "study.yaml: sweep point 1 (base)";
  return in;
}

}  // namespace landergait::test
