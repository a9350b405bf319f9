#include "landergait/energy/sample_cost_adjoint.hpp"

#include <stdexcept>

namespace landergait::adjoint_detail {

void refuse_moving_base() {
  throw std::logic_error("leg_reverse_sweep: the swing-phase reverse sweep needs a base at rest and no foot force");
}

}  // namespace landergait::adjoint_detail
