// The double instantiation is compiled once here; other scalars (ceres::Jet)
// are instantiated where they are used.
#include "landergait/trajectory/quintic_segment.hpp"

namespace landergait {
template class QuinticSegment<double>;
}  // namespace landergait
