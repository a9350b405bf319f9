#pragma once
// Umbrella header for the optimisation layer.

#include "landergait/optim/bounds.hpp"
#include "landergait/optim/constraint_set.hpp"
#include "landergait/optim/cost_term.hpp"
#include "landergait/optim/evaluation_tracker.hpp"
#include "landergait/optim/finite_difference.hpp"
#include "landergait/optim/ipopt_solver.hpp"
#include "landergait/optim/multistart.hpp"
#include "landergait/optim/nlopt_solver.hpp"
#include "landergait/optim/problem.hpp"
#include "landergait/optim/run_options.hpp"
#include "landergait/optim/run_record.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/optim/status.hpp"
#include "landergait/optim/variable_layout.hpp"
#include "landergait/optim/variable_set.hpp"
#include "landergait/optim/variable_values.hpp"
