#pragma once
// A deliberately asymmetric leg for tests: off-axis centres of mass, full
// inertia tensors, a moved auxiliary attachment and ball joint. The
// reference leg is symmetric (centres of mass on the strut axes, diagonal
// inertias) and would hide the terms these exercise.
#include "landergait/model/lander_model.hpp"

namespace landergait::test {

inline LegModel asymmetric_leg(const LegModel& base) {
  LegModel leg = base;
  Mat3 I;
  I << 0.50, 0.02, -0.01, 0.02, 0.45, 0.015, -0.01, 0.015, 0.06;
  leg.struts[0].fixed_part.com = Vec3(0.45, 0.02, -0.015);
  leg.struts[0].fixed_part.inertia = I;
  leg.struts[0].sliding_part.com = Vec3(-0.2, -0.01, 0.02);
  leg.struts[0].sliding_part.inertia = 0.3 * I;
  leg.struts[1].fixed_part.com = Vec3(0.3, 0.01, -0.005);
  leg.struts[1].sliding_part.com = Vec3(-0.15, 0.004, 0.01);
  leg.struts[2].fixed_part.inertia = 0.15 * I;
  leg.struts[2].sliding_part.inertia = 0.1 * I;
  leg.hooke[0].cross.com = Vec3(0.003, 0.004, -0.003);
  leg.hooke[0].cross.inertia = 1e-3 * I;
  leg.hooke[1].cross.com = Vec3(-0.002, 0.001, 0.003);
  leg.hooke[2].cross.inertia = 5e-4 * I;
  leg.hooke[1].position += Vec3(0.02, -0.05, 0.03);
  leg.ball_in_o3[1] = Vec3(0.02, 0.07, -0.02);
  return leg;
}

}  // namespace landergait::test
