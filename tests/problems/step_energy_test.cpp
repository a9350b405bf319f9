// The energy of one given step (`lander-gait energy`, step_energy.hpp):
// its figures against LegEnergyEvaluator's for every metric, the actuator
// split's energy balance, the via-point inputs, and the trajectory files
// the program writes read back to the same energy (issue 15, items 2 and 3).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "landergait/common/input_error.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/energy/friction_label.hpp"
#include "landergait/energy/leg_report.hpp"
#include "landergait/kinematics/step_frame.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/problems/step_energy.hpp"
#include "landergait/trajectory/foot_path.hpp"
#include "landergait/trajectory/foot_trajectory.hpp"

using namespace landergait;
using namespace landergait::problems;
namespace fs = std::filesystem;

namespace {

const LegNumber kLeg(2);

FootTrajectory paper_step(const LanderModel& lander, int samples = kPaperSampleCount) {
  return sample_in_leg(fast_paper_swing_step(2.0), step_frame(lander, kLeg), samples);
}

double exact_energy(const LanderModel& lander, const FootTrajectory& tr, EnergyMetric metric) {
  EnergyOptions o;
  o.metric = metric;
  return LegEnergyEvaluator(lander, kLeg, o).evaluate(tr).total_exact;
}

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("landergait_step_energy_" + std::to_string(::getpid()) + "_" + name);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(StepEnergy, EveryMetricEqualsTheEvaluators) {
  const LanderModel lander = default_lander();
  const FootTrajectory tr = paper_step(lander);
  const StepEnergy e = evaluate_step_energy(lander, kLeg, tr, EnergyOptions{}, "paper step");
  const auto near = [](double a, double b) { EXPECT_NEAR(a, b, 1e-12 * std::abs(b)) << a << " vs " << b; };
  near(e.positive_work, exact_energy(lander, tr, EnergyMetric::PositiveWork));
  near(e.absolute_work, exact_energy(lander, tr, EnergyMetric::AbsoluteWork));
  near(e.net_work, exact_energy(lander, tr, EnergyMetric::NetWork));
  near(e.electrical, exact_energy(lander, tr, EnergyMetric::Electrical));
  EXPECT_EQ(e.energy, exact_energy(lander, tr, EnergyMetric::Electrical));
  EXPECT_EQ(e.leg, kLeg);
  EXPECT_EQ(e.samples, tr.size());
  EXPECT_GT(e.positive_work, 0.0);
}

TEST(StepEnergy, ActuatorSplitBalances) {
  LanderModel lander = default_lander();
  for (StrutModel& s : lander.legs[static_cast<std::size_t>(kLeg.index())].struts) s.actuator.drive.regeneration_efficiency = 0.6;  // some generation returned
  const FootTrajectory tr = paper_step(lander);
  const StepEnergy e = evaluate_step_energy(lander, kLeg, tr, EnergyOptions{}, "paper step");
  double electrical = 0.0;
  for (const ActuatorStepEnergy& a : e.actuators) {
    // The drive force's work (rates from the kinematics) plus friction's is
    // the evaluator's mechanical work (its powers).
    const double scale = std::abs(a.drive_work) + a.friction_loss;
    EXPECT_NEAR(a.drive_work + a.friction_loss, a.mechanical_work, 1e-12 * scale);
    EXPECT_NEAR(a.positive_work + a.negative_work, a.mechanical_work, 1e-12 * scale);
    EXPECT_GT(a.friction_loss, 0.0);  // friction always takes energy
    EXPECT_GT(a.copper_loss, 0.0);
    EXPECT_GE(a.unrecovered_generation, 0.0);
    EXPECT_GE(a.drive_positive_work, a.drive_work);
    EXPECT_NEAR(a.mechanical_work + a.copper_loss + a.drive_train_loss + a.unrecovered_generation, a.electrical,
                1e-12 * (std::abs(a.electrical) + a.copper_loss));
    electrical += a.electrical;
  }
  EXPECT_NEAR(electrical, e.electrical, 1e-12 * e.electrical);
  // `forces` reports the drive force alone; with friction, the work is larger.
  EXPECT_GT(e.positive_work, e.drive_positive_work);
}

TEST(StepEnergy, FrictionIsNamed) {
  FrictionModel f;
  EXPECT_EQ(friction_label(f), "none");
  f.coulomb = 12.0;
  f.static_force = 12.0;
  f.viscous = 80.0;
  EXPECT_EQ(friction_label(f), "Coulomb + viscous (Fc = 12 N, c = 80 N s/m)");
  const LanderModel lander = default_lander();
  const std::string leg = friction_label(lander.legs[0]);
  EXPECT_NE(leg.find("b1: Coulomb + Stribeck + viscous + load-dependent (Fc = 15 N, Fs = 22 N, vs = 0.002 m/s, delta = 2, c = 150 N s/m, mu = 0.05)"),
            std::string::npos) << leg;
  const StepEnergy e = evaluate_step_energy(lander, LegNumber(1), paper_step(lander), EnergyOptions{}, "paper step");
  EXPECT_EQ(e.friction, leg);
}

TEST(StepEnergy, ViaPointsAreNamed) {
  const FootViaPoint<double> p = parse_via_point("height=0.2,t=40,lateral=0.01,forward=0.1");
  EXPECT_EQ(p.time, 40.0);
  EXPECT_EQ(p.forward, 0.1);
  EXPECT_EQ(p.height, 0.2);
  EXPECT_EQ(p.lateral, 0.01);
  EXPECT_EQ(parse_via_point("time=40,forward=0.1,height=0.2").lateral, 0.0);
  EXPECT_NE(error_of([] { parse_via_point("t=40,x=0.1,height=0.2"); }).find("unknown key 'x'"), std::string::npos);
  EXPECT_NE(error_of([] { parse_via_point("t=40,forward=0.1"); }).find("missing height"), std::string::npos);
  EXPECT_NE(error_of([] { parse_via_point("t=40,forward=abc,height=0.2"); }).find("forward = 'abc' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_via_point("t=40,forward=nan,height=0.2"); }).find("not a finite number"), std::string::npos);
}

TEST(StepEnergy, ViaPointFileGivesThePathsEnergy) {
  const LanderModel lander = default_lander();
  const fs::path file = temp_file("step.yaml");
  {
    std::ofstream out(file);
    out.precision(17);
    out << "duration: 2\nstep_length: " << kPaperStepLength << "\nvia_points:\n";
    for (const FootViaPoint<double>& v : paper_swing_via_points(2.0))
      out << "  - {time: " << v.time << ", height: " << v.height << ", forward: " << v.forward << "}\n";
  }
  const ViaPointStep step = read_via_point_step(file.string());
  fs::remove(file);
  ASSERT_EQ(step.via_points.size(), 3u);
  const FootTrajectory tr = via_point_trajectory(lander, kLeg, step, kPaperSampleCount);
  const double expected = exact_energy(lander, paper_step(lander), EnergyMetric::Electrical);
  EXPECT_NEAR(evaluate_step_energy(lander, kLeg, tr, EnergyOptions{}, "file").energy, expected, 1e-12 * expected);

  const fs::path bad = temp_file("bad.yaml");
  std::ofstream(bad) << "duration: 2\nstep_length: 0.1\nvia_points:\n  - {time: 1.5, forward: 0.05, height: 0.02}\n  - {time: 1, forward: 0.06, height: 0.02}\n";
  EXPECT_NE(error_of([&] { read_via_point_step(bad.string()); }).find("via point 2 time = 1 is not greater than via point 1"), std::string::npos);
  std::ofstream(bad) << "duration: 2\nstep_length: 0.1\nvia_points:\n  - {time: 1, forward: 0.05, hieght: 0.02}\n";
  EXPECT_NE(error_of([&] { read_via_point_step(bad.string()); }).find("'via_points[0].height'"), std::string::npos)
      << error_of([&] { read_via_point_step(bad.string()); });
  fs::remove(bad);
}

TEST(TrajectoryRoundTrip, ForcesCsvReadsBackToTheSameEnergy) {
  const LanderModel lander = default_lander();
  const FootTrajectory tr = paper_step(lander);
  const Leg leg(lander, kLeg);
  std::vector<LegSample<double>> samples(tr.size());
  for (std::size_t i = 0; i < tr.size(); ++i) leg.evaluate(tr[i], samples[i]);
  std::stringstream csv;
  write_leg_csv(csv, samples);
  const FootTrajectory back = read_foot_trajectory_csv(csv, "forces.csv");
  ASSERT_EQ(back.size(), tr.size());
  const double expected = exact_energy(lander, tr, EnergyMetric::Electrical);
  EXPECT_NEAR(exact_energy(lander, back, EnergyMetric::Electrical), expected, 1e-9 * expected);
  for (std::size_t i = 0; i < tr.size(); ++i) {  // 17 digits: the same doubles
    EXPECT_EQ(back[i].time, tr[i].time);
    EXPECT_EQ(back[i].position, tr[i].position);
    EXPECT_EQ(back[i].velocity, tr[i].velocity);
    EXPECT_EQ(back[i].acceleration, tr[i].acceleration);
  }
}

TEST(TrajectoryRoundTrip, ShortFormatReadsBackExactly) {
  const LanderModel lander = default_lander();
  const FootTrajectory tr = paper_step(lander, 50);
  const fs::path file = temp_file("short.csv");
  write_foot_trajectory_csv(file.string(), tr);
  const FootTrajectory back = read_foot_trajectory_csv(file.string());
  fs::remove(file);
  ASSERT_EQ(back.size(), tr.size());
  for (std::size_t i = 0; i < tr.size(); ++i) {
    EXPECT_EQ(back[i].time, tr[i].time);
    EXPECT_EQ(back[i].position, tr[i].position);
    EXPECT_EQ(back[i].velocity, tr[i].velocity);
    EXPECT_EQ(back[i].acceleration, tr[i].acceleration);
  }
}

TEST(TrajectoryRoundTrip, HeaderWithoutTheFootInO0IsNamed) {
  std::istringstream study_csv("t[s],foot_x@step[m],foot_y@step[m],foot_z@step[m]\n0,0,0,0\n1,0,0,0\n");
  const std::string what = error_of([&] { read_foot_trajectory_csv(study_csv, "old.csv"); });
  EXPECT_NE(what.find("old.csv:1: header has no column 'px'; a foot trajectory (in O0) needs the columns t,px,py,pz,vx,vy,vz,ax,ay,az or t,foot_x@O0"),
            std::string::npos) << what;
  std::istringstream short_row("t,px,py,pz,vx,vy,vz,ax,ay,az\n0,0,0,0,0,0,0,0,0\n");
  EXPECT_NE(error_of([&] { read_foot_trajectory_csv(short_row, "s.csv"); }).find("s.csv:2: has 9 fields, the header has 10"), std::string::npos);
  std::istringstream twice("t,px,py,pz,vx,vy,vz,ax,ay,az,px\n");
  EXPECT_NE(error_of([&] { read_foot_trajectory_csv(twice, "d.csv"); }).find("column 'px' appears more than once"), std::string::npos);
}
