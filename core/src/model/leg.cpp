#include "landergait/model/leg.hpp"

#include <algorithm>

namespace landergait {

const RigidBodyInertia& body_inertia(const LegModel& leg, int body) {
  const auto j = static_cast<std::size_t>(body / 3);
  switch (body % 3) {
    case 0: return leg.hooke[j].cross;
    case 1: return leg.struts[j].fixed_part;
    default: return leg.struts[j].sliding_part;
  }
}

LegMechanicalEnergy leg_mechanical_energy(const LegModel& leg, const LegDynamics<double>& d, const Vec3& gravity) {
  LegMechanicalEnergy e;
  for (int b = 0; b < kBodyCount; ++b) {
    const RigidBodyInertia& m = body_inertia(leg, b);
    const BodyMotion<double>& s = d.bodies[static_cast<std::size_t>(b)];
    const Mat3 I = s.rotation * m.inertia * s.rotation.transpose();
    e.kinetic += 0.5 * m.mass * s.com_velocity.squaredNorm() + 0.5 * s.angular_velocity.dot(I * s.angular_velocity);
    e.potential -= m.mass * gravity.dot(s.com);
  }
  return e;
}

double leg_balance_residual(const LegModel& leg, const LegKinematics<double>& k, const LegDynamics<double>& d) {
  double worst = 0.0;
  auto check = [&worst](const Vec3& r) { worst = std::max(worst, r.cwiseAbs().maxCoeff()); };
  for (std::size_t j = 0; j < 3; ++j) {
    const StrutState<double>& s = k.struts[j];
    const Vec3 U = leg.hooke[j].position;
    const Vec3 bearing = U + leg.hooke[j].force_offset * s.axis_b;
    const Vec3 fixed_end = U + leg.struts[j].fixed_length * s.rotation.col(0);
    // Wrenches about O0 from the reported forces and their stated points.
    const Vec3 Fb = d.base_force[j], Mb = d.base_moment[j] + U.cross(d.base_force[j]);
    const Vec3 Fj = d.hooke_force[j], Mj = d.hooke_moment[j] + bearing.cross(d.hooke_force[j]);
    const Vec3 Fp = d.prismatic_force[j], Mp = d.prismatic_moment[j] + fixed_end.cross(d.prismatic_force[j]);
    const Wrench<double>& Dc = d.inertial[cross_body(j)];
    const Wrench<double>& Df = d.inertial[fixed_body(j)];
    const Wrench<double>& Ds = d.inertial[sliding_body(j)];
    // Cross: body pushes on it, it pushes on the fixed part.
    check(Fb - Fj - Dc.force);
    check(Mb - Mj - Dc.moment);
    // Fixed part: from the cross, minus what it gives the sliding part (and link 1 the balls).
    Vec3 F = Fj - Fp, M = Mj - Mp;
    if (j == 0) {
      for (std::size_t b = 0; b < 2; ++b) {
        F -= d.ball_force[b];
        M -= k.ball[b].cross(d.ball_force[b]);
      }
    }
    check(F - Df.force);
    check(M - Df.moment);
    // Sliding part: from the fixed part plus its tip load.
    const Vec3 tip_load = (j == 0) ? d.foot_force : d.ball_force[j - 1];
    check(Fp + tip_load - Ds.force);
    check(Mp + s.tip.cross(tip_load) - Ds.moment);
    // Frictionless joints: no moment about either Hooke axis at U, drive force axial.
    const Vec3 Mj_U = Mj - U.cross(Fj);
    const Vec3 Mb_U = Mb - U.cross(Fb);
    check(Vec3(s.axis_b.dot(Mj_U), s.axis_a.dot(Mb_U), s.rotation.col(0).dot(Fp) - d.drive_force[j]));
  }
  return worst;
}

}  // namespace landergait
