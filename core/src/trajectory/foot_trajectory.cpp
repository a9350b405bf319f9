#include "landergait/trajectory/foot_trajectory.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "landergait/common/file_output.hpp"
#include "landergait/common/input_error.hpp"
#include "common/number_text.hpp"

namespace landergait {

namespace {
// The two namings of a foot trajectory's columns: the short one of
// write_foot_trajectory_csv, and the one of the forces CSV and the study's
// trajectories (leg_report.cpp, swing_study_problem.cpp).
const char* const kShortColumns[10] = {"t", "px", "py", "pz", "vx", "vy", "vz", "ax", "ay", "az"};
const char* const kLeg0Columns[10] = {"t",          "foot_x@O0",  "foot_y@O0",  "foot_z@O0",  "foot_vx@O0",
                                      "foot_vy@O0", "foot_vz@O0", "foot_ax@O0", "foot_ay@O0", "foot_az@O0"};

std::string scheme_text(const char* const* scheme) {
  std::string s;
  for (int c = 0; c < 10; ++c) s += (c ? "," : "") + std::string(scheme[c]);
  return s;
}

// Strips what std::isspace calls white space (the same idiom as optim's
// solver-name trim; the layers stay independent).
std::string trim(const std::string& s) {
  const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
  const auto b = std::find_if_not(s.begin(), s.end(), space);
  const auto e = std::find_if_not(s.rbegin(), s.rend(), space).base();
  return b < e ? std::string(b, e) : std::string();
}
}  // namespace

FootTrajectory sample_in_leg(const FootPath<double>& path, const StepFrame& frame, int count) {
  const FootSamples<double> s = path.sample(count);
  FootTrajectory out(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    out[static_cast<std::size_t>(i)] = frame.to_leg<double>(s.t(i), s.position.col(i), s.velocity.col(i), s.acceleration.col(i));
  }
  return out;
}

ParametrizedTrajectory parametrize_in_leg(const FootPath<double>& path, const StepFrame& frame, int count) {
  ParametrizedTrajectory p;
  p.samples = sample_in_leg(path, frame, count);
  p.parameter_names = path.parameter_names();
  const FootSampleJacobian<double> J = path.sample_jacobian(count);
  const auto P = static_cast<Eigen::Index>(p.parameter_names.size());
  const auto N = static_cast<Eigen::Index>(count);
  p.d_position.resize(3 * N, P);
  p.d_velocity.resize(3 * N, P);
  p.d_acceleration.resize(3 * N, P);
  p.d_time = Eigen::MatrixXd::Zero(N, P);  // uniform samples on a fixed duration
  for (Eigen::Index i = 0; i < N; ++i) {
    p.d_position.middleRows<3>(3 * i) = frame.rotation * J.position.middleRows<3>(3 * i);
    p.d_velocity.middleRows<3>(3 * i) = frame.rotation * J.velocity.middleRows<3>(3 * i);
    p.d_acceleration.middleRows<3>(3 * i) = frame.rotation * J.acceleration.middleRows<3>(3 * i);
  }
  return p;
}

void validate_trajectory(const FootTrajectory& tr, const std::string& source) {
  if (tr.size() < 2) throw InputError(source + ": a trajectory needs at least 2 samples, got " + std::to_string(tr.size()));
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const FootSample<double>& f = tr[i];
    // The message is built only on an error: the common path allocates nothing.
    auto fail = [&](const char* what) {
      std::ostringstream where;
      where << source << ": sample " << i << " (t = " << f.time << " s): " << what;
      throw InputError(where.str());
    };
    if (!std::isfinite(f.time)) fail("time is not finite");
    if (!f.position.allFinite() || !f.velocity.allFinite() || !f.acceleration.allFinite())
      fail("position, velocity or acceleration is not finite");
    if (i > 0 && !(f.time > tr[i - 1].time)) fail("times must increase strictly");
  }
}

FootTrajectory read_foot_trajectory_csv(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw InputError(path + ": is a folder, expected a CSV file");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  return read_foot_trajectory_csv(in, path);
}

FootTrajectory read_foot_trajectory_csv(std::istream& in, const std::string& path) {
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file (expected a header " + scheme_text(kShortColumns) + ")");
  if (line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // a UTF-8 byte-order mark
  // The header's names without units ("t[s]" -> "t"); the ten columns are
  // found by name in either naming, other columns are ignored.
  std::vector<std::string> names;
  {
    std::stringstream h(line);
    std::string cell;
    while (std::getline(h, cell, ',')) {
      cell = trim(cell);
      names.push_back(trim(cell.substr(0, cell.find('['))));
    }
    if (!line.empty() && line.back() == ',') names.push_back("");
  }
  std::array<std::size_t, 10> index{};
  std::array<std::string, 10> column_name{};
  {
    const char* const* best_scheme = kShortColumns;
    std::string best_missing;
    int best_found = -1;
    bool matched = false;
    for (const char* const* scheme : {kShortColumns, kLeg0Columns}) {
      int found = 0;
      std::string missing, duplicate;
      for (int c = 0; c < 10; ++c) {
        const auto at = std::find(names.begin(), names.end(), scheme[c]);
        if (at == names.end()) {
          if (missing.empty()) missing = scheme[c];
          continue;
        }
        if (std::find(at + 1, names.end(), scheme[c]) != names.end()) duplicate = scheme[c];
        index[static_cast<std::size_t>(c)] = static_cast<std::size_t>(at - names.begin());
        column_name[static_cast<std::size_t>(c)] = scheme[c];
        ++found;
      }
      if (!duplicate.empty()) throw InputError(path + ":1: column '" + duplicate + "' appears more than once in the header");
      if (found == 10) {
        matched = true;
        break;
      }
      if (found > best_found) {
        best_found = found;
        best_scheme = scheme;
        best_missing = missing;
      }
    }
    if (!matched)
      throw InputError(path + ":1: header has no column '" + best_missing + "'; a foot trajectory (in O0) needs the columns " +
                       scheme_text(best_scheme) + (best_scheme == kShortColumns ? " or " + scheme_text(kLeg0Columns) : std::string()) +
                       " (units in brackets allowed; other columns are ignored)");
  }
  FootTrajectory out;
  int line_no = 1;
  std::vector<std::string> cells;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    cells.clear();
    {
      std::stringstream row(line);
      std::string cell;
      while (std::getline(row, cell, ',')) cells.push_back(trim(cell));
      if (line.back() == ',') cells.push_back("");
    }
    if (cells.size() != names.size())
      throw InputError(path + ":" + std::to_string(line_no) + ": has " + std::to_string(cells.size()) + " fields, the header has " +
                       std::to_string(names.size()));
    double v[10];
    for (int c = 0; c < 10; ++c) {
      const std::string problem = detail::parse_finite_number(cells[index[static_cast<std::size_t>(c)]], v[c]);
      if (!problem.empty()) {
        std::ostringstream w;
        w << path << ":" << line_no << ": column '" << column_name[static_cast<std::size_t>(c)] << "'";
        if (c > 0) w << " (t = " << v[0] << " s)";
        throw InputError(w.str() + ": " + problem);
      }
    }
    FootSample<double> f;
    f.time = v[0];
    f.position = Vec3(v[1], v[2], v[3]);
    f.velocity = Vec3(v[4], v[5], v[6]);
    f.acceleration = Vec3(v[7], v[8], v[9]);
    out.push_back(f);
  }
  if (in.bad()) throw InputError(path + ": read error");
  validate_trajectory(out, path);
  return out;
}

void write_foot_trajectory_csv(const std::string& path, const FootTrajectory& tr) {
  write_file_atomically(path, [&tr](std::ostream& out) {
    out << "t[s],px[m],py[m],pz[m],vx[m/s],vy[m/s],vz[m/s],ax[m/s^2],ay[m/s^2],az[m/s^2]\n";
    out.precision(17);
    for (const auto& f : tr) {
      out << f.time;
      for (const Vec3* v : {&f.position, &f.velocity, &f.acceleration})
        for (int c = 0; c < 3; ++c) out << ',' << (*v)(c);
      out << '\n';
    }
  });
}

void differentiate_numerically(FootTrajectory& tr) {
  validate_trajectory(tr, "numerical differentiation");
  const std::size_t n = tr.size();
  // Second-order differences on a possibly non-uniform grid.
  auto derivative = [&](auto get, auto set) {
    std::vector<Vec3> d(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (n == 2) {
        d[i] = (get(1) - get(0)) / (tr[1].time - tr[0].time);
        continue;
      }
      const std::size_t a = i == 0 ? 0 : (i == n - 1 ? n - 3 : i - 1);
      const double t0 = tr[a].time, t1 = tr[a + 1].time, t2 = tr[a + 2].time, t = tr[i].time;
      // Derivative of the quadratic through three points, at t.
      const double w0 = (2 * t - t1 - t2) / ((t0 - t1) * (t0 - t2));
      const double w1 = (2 * t - t0 - t2) / ((t1 - t0) * (t1 - t2));
      const double w2 = (2 * t - t0 - t1) / ((t2 - t0) * (t2 - t1));
      d[i] = w0 * get(a) + w1 * get(a + 1) + w2 * get(a + 2);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!d[i].allFinite()) {
        std::ostringstream where;
        where << "numerical differentiation: sample " << i + 1 << " (t = " << tr[i].time
              << " s): the finite difference is not finite (time steps too small for double precision?)";
        throw InputError(where.str());
      }
      set(i, d[i]);
    }
  };
  derivative([&](std::size_t i) { return tr[i].position; }, [&](std::size_t i, const Vec3& v) { tr[i].velocity = v; });
  derivative([&](std::size_t i) { return tr[i].velocity; }, [&](std::size_t i, const Vec3& v) { tr[i].acceleration = v; });
}

}  // namespace landergait
