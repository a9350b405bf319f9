#include "landergait/optim/run_options.hpp"

#include "json_number.hpp"

namespace landergait::optim {

nlohmann::json to_json(const RunOptions& o) {
  return {
      {"seed", o.seed},
      {"run_index", o.run_index},
      {"max_evaluations", o.max_evaluations},
      {"max_wall_time", detail::number_to_json(o.max_wall_time)},
      {"feasibility_tolerance", detail::number_to_json(o.feasibility_tolerance)},
      {"has_stop_flag", o.stop != nullptr},
      {"custom_start", o.start.has_value()},
  };
}

}  // namespace landergait::optim
