#include "landergait/energy/leg_report.hpp"

#include <cmath>
#include <functional>
#include <iomanip>
#include <ostream>

namespace landergait {

namespace {

using Extract = std::function<double(const LegSample<double>&)>;
struct Column {
  std::string name;
  Extract get;
};

const std::vector<Column>& columns() {
  static const std::vector<Column> cols = [] {
    std::vector<Column> c;
    c.push_back({"t[s]", [](const LegSample<double>& s) { return s.foot.time; }});
    const char* axis = "xyz";
    for (int i = 0; i < 3; ++i) {
      c.push_back({std::string("foot_") + axis[i] + "@O0[m]", [i](const LegSample<double>& s) { return s.foot.position(i); }});
    }
    // The foot's rates too, so that the file reads back as a trajectory (foot_trajectory.hpp).
    for (int i = 0; i < 3; ++i) {
      c.push_back({std::string("foot_v") + axis[i] + "@O0[m/s]", [i](const LegSample<double>& s) { return s.foot.velocity(i); }});
    }
    for (int i = 0; i < 3; ++i) {
      c.push_back({std::string("foot_a") + axis[i] + "@O0[m/s^2]", [i](const LegSample<double>& s) { return s.foot.acceleration(i); }});
    }
    for (std::size_t j = 0; j < 3; ++j) {
      const std::string ta = "theta" + std::to_string(2 * j + 1), tb = "theta" + std::to_string(2 * j + 2);
      const std::string b = "b" + std::to_string(j + 1);
      auto st = [j](const LegSample<double>& s) -> const StrutState<double>& { return s.kinematics.struts[j]; };
      c.push_back({ta + "[rad]", [st](const LegSample<double>& s) { return st(s).angle_a; }});
      c.push_back({tb + "[rad]", [st](const LegSample<double>& s) { return st(s).angle_b; }});
      c.push_back({b + "[m]", [st](const LegSample<double>& s) { return st(s).extension; }});
      c.push_back({ta + "_dot[rad/s]", [st](const LegSample<double>& s) { return st(s).rate_a; }});
      c.push_back({tb + "_dot[rad/s]", [st](const LegSample<double>& s) { return st(s).rate_b; }});
      c.push_back({b + "_dot[m/s]", [st](const LegSample<double>& s) { return st(s).extension_rate; }});
      c.push_back({ta + "_ddot[rad/s^2]", [st](const LegSample<double>& s) { return st(s).acc_a; }});
      c.push_back({tb + "_ddot[rad/s^2]", [st](const LegSample<double>& s) { return st(s).acc_b; }});
      c.push_back({b + "_ddot[m/s^2]", [st](const LegSample<double>& s) { return st(s).extension_acc; }});
    }
    for (std::size_t j = 0; j < 3; ++j) {
      c.push_back({"f" + std::to_string(j + 1) + "_drive[N]", [j](const LegSample<double>& s) { return s.dynamics.drive_force[j]; }});
    }
    // Vectors in a strut's link frame (fixed and sliding parts share it).
    auto in_link = [](std::size_t j, const Vec3& v, const LegSample<double>& s) {
      return Vec3(s.kinematics.struts[j].rotation.transpose() * v);
    };
    static const char* const kPrism[3] = {"F12", "F34", "F56"};
    static const char* const kPrismM[3] = {"M12", "M34", "M56"};
    static const char* const kLink[3] = {"L1", "L3", "L5"};
    for (std::size_t j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i) {
        c.push_back({std::string(kPrism[j]) + "_" + axis[i] + "@" + kLink[j] + "[N]",
                     [=](const LegSample<double>& s) { return in_link(j, s.dynamics.prismatic_force[j], s)(i); }});
      }
      for (int i = 0; i < 3; ++i) {
        c.push_back({std::string(kPrismM[j]) + "_" + axis[i] + "@" + kLink[j] + "[N*m]",
                     [=](const LegSample<double>& s) { return in_link(j, s.dynamics.prismatic_moment[j], s)(i); }});
      }
    }
    static const char* const kBall[2] = {"F14", "F16"};
    for (std::size_t k = 0; k < 2; ++k) {
      for (int i = 0; i < 3; ++i) {
        c.push_back({std::string(kBall[k]) + "_" + axis[i] + "@O0[N]",
                     [=](const LegSample<double>& s) { return s.dynamics.ball_force[k](i); }});
      }
    }
    for (std::size_t j = 0; j < 3; ++j) {
      const std::string n = std::to_string(j + 1);
      for (int i = 0; i < 3; ++i) {
        c.push_back({"FJ" + n + "_" + axis[i] + "@" + kLink[j] + "[N]",
                     [=](const LegSample<double>& s) { return in_link(j, s.dynamics.hooke_force[j], s)(i); }});
      }
      for (int i = 0; i < 3; ++i) {
        c.push_back({"MJ" + n + "_" + axis[i] + "@" + kLink[j] + "[N*m]",
                     [=](const LegSample<double>& s) { return in_link(j, s.dynamics.hooke_moment[j], s)(i); }});
      }
    }
    for (std::size_t j = 0; j < 3; ++j) {
      const std::string n = std::to_string(j + 1);
      for (int i = 0; i < 3; ++i) {
        c.push_back({"Fbody_U" + n + "_" + axis[i] + "@O0[N]", [=](const LegSample<double>& s) { return s.dynamics.base_force[j](i); }});
      }
      for (int i = 0; i < 3; ++i) {
        c.push_back({"Mbody_U" + n + "_" + axis[i] + "@O0[N*m]", [=](const LegSample<double>& s) { return s.dynamics.base_moment[j](i); }});
      }
    }
    return c;
  }();
  return cols;
}

}  // namespace

std::vector<std::string> leg_csv_columns() {
  std::vector<std::string> n;
  for (const auto& c : columns()) n.push_back(c.name);
  return n;
}

void write_leg_csv_header(std::ostream& out) {
  const auto& cols = columns();
  for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i].name;
  out << '\n' << std::setprecision(17);  // reads back exactly
}

void write_leg_csv_row(std::ostream& out, const LegSample<double>& s) {
  const auto& cols = columns();
  for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i].get(s);
  out << '\n';
}

void write_leg_csv(std::ostream& out, const std::vector<LegSample<double>>& samples) {
  write_leg_csv_header(out);
  for (const auto& s : samples) write_leg_csv_row(out, s);
}

std::string first_non_finite_column(const LegSample<double>& s) {
  for (const Column& c : columns())
    if (!std::isfinite(c.get(s))) return c.name;
  return "";
}

void LegPeakTracker::add(const LegSample<double>& s) {
  if (count_ == 0) first_time_ = s.foot.time;
  for (std::size_t j = 0; j < 3; ++j) {
    const double f = s.dynamics.drive_force[j];
    const double P = f * s.kinematics.struts[j].extension_rate;
    peaks_.drive_force[j] = std::max(peaks_.drive_force[j], std::abs(f));
    peaks_.drive_power[j] = std::max(peaks_.drive_power[j], std::abs(P));
    peaks_.hooke_force[j] = std::max(peaks_.hooke_force[j], s.dynamics.hooke_force[j].norm());
    peaks_.base_moment[j] = std::max(peaks_.base_moment[j], s.dynamics.base_moment[j].norm());
    if (count_ > 0) peaks_.positive_work[j] += 0.5 * (std::max(P, 0.0) + std::max(last_power_[j], 0.0)) * (s.foot.time - last_time_);
    last_power_[j] = P;
  }
  for (std::size_t k = 0; k < 2; ++k) peaks_.ball_force[k] = std::max(peaks_.ball_force[k], s.dynamics.ball_force[k].norm());
  last_time_ = s.foot.time;
  ++count_;
}

LegPeaks leg_peaks(const std::vector<LegSample<double>>& samples) {
  LegPeakTracker t;
  for (const auto& s : samples) t.add(s);
  return t.peaks();
}

void print_leg_summary(std::ostream& out, const std::string& title, const std::vector<LegSample<double>>& samples) {
  LegPeakTracker t;
  for (const auto& s : samples) t.add(s);
  print_leg_summary(out, title, t);
}

void print_leg_summary(std::ostream& out, const std::string& title, const LegPeakTracker& t) {
  const LegPeaks& p = t.peaks();
  out << title << " (" << t.count() << " samples, t = " << t.first_time() << " .. " << t.last_time() << " s)\n";
  out << std::fixed << std::setprecision(3);
  // f, P and the work are the Newton-Euler drive force's alone: no friction (docs/energy.md, "Friction labels").
  out << "  drive force only, no friction:\n";
  out << "  strut      peak |f| [N]   peak |P| [W]   positive work [J]   peak |F_J| [N]   peak |M_body| [N m]\n";
  static const char* const kName[3] = {"main  b1", "aux   b2", "aux   b3"};
  for (std::size_t j = 0; j < 3; ++j) {
    out << "  " << kName[j] << std::setw(15) << p.drive_force[j] << std::setw(15) << p.drive_power[j] << std::setw(20)
        << p.positive_work[j] << std::setw(17) << p.hooke_force[j] << std::setw(21) << p.base_moment[j] << "\n";
  }
  out << "  ball joints: peak |F14| = " << p.ball_force[0] << " N, peak |F16| = " << p.ball_force[1] << " N\n";
  out.unsetf(std::ios::floatfield);
}

}  // namespace landergait
