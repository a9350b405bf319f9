#pragma once
// Shared by the whole-lander prototype tests: an asymmetric lander that
// Simbody accepts as a set of rigid bodies, and the relative deviation of a
// curve from the model's.
#include <Eigen/Core>

#include <algorithm>

#include "asymmetric_leg.hpp"
#include "landergait/model/lander_io.hpp"

namespace landergait::test {

/// Adds an isotropic part so that the principal moments satisfy the triangle
/// inequality. test::asymmetric_leg's full tensor (principal moments 0.059,
/// 0.444, 0.507) violates it by 0.004: no rigid body has it, and Simbody's
/// Inertia check rejects it once it is re-expressed in Ground
/// (calcSystemMomentumAboutGroundOrigin).
inline void make_physical(RigidBodyInertia& b) { b.inertia += 0.05 * b.inertia.trace() / 3.0 * Mat3::Identity(); }

/// The reference lander with every leg made asymmetric (off-axis centres of
/// mass, full inertia tensors, moved U2 and S3) and an off-centre body with a
/// full inertia tensor: hides none of the terms a symmetric lander cancels.
inline const LanderModel& physical_asymmetric_lander() {
  static const LanderModel m = [] {
    LanderModel l = default_lander();
    for (LegModel& leg : l.legs) {
      leg = asymmetric_leg(leg);
      for (std::size_t j = 0; j < 3; ++j) {
        make_physical(leg.hooke[j].cross);
        make_physical(leg.struts[j].fixed_part);
        make_physical(leg.struts[j].sliding_part);
      }
    }
    l.body.inertia.com = Vec3(0.02, -0.015, 0.03);
    l.body.inertia.inertia << 48.5, 1.2, -0.8, 1.2, 50.1, 0.6, -0.8, 0.6, 64.5;
    return l;
  }();
  return m;
}

/// Largest deviation of a curve from the model's, relative to the model's peak.
struct Deviation {
  double worst = 0.0, peak = 0.0;
  void add(const Eigen::VectorXd& model, const Eigen::VectorXd& proto) {
    worst = std::max(worst, (model - proto).norm());
    peak = std::max(peak, model.norm());
  }
  void add(double model, double proto) {
    add(Eigen::VectorXd::Constant(1, model), Eigen::VectorXd::Constant(1, proto));
  }
  double relative() const { return peak > 0.0 ? worst / peak : worst; }
};

}  // namespace landergait::test
