#include "landergait/problems/gait_report.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <sstream>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/energy/friction_label.hpp"
#include "landergait/common/file_output.hpp"
#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"

namespace landergait::problems {

namespace fs = std::filesystem;

namespace {

struct Column {
  std::string name;
  std::function<double(const CycleSample&)> value;
};

const std::vector<Column>& columns() {
  static const std::vector<Column> c = [] {
    std::vector<Column> c;
    const char* axis[] = {"x", "y", "z"};
    c.push_back({"t[s]", [](const CycleSample& s) { return s.lander.time; }});
    c.push_back({"phase", [](const CycleSample& s) { return static_cast<double>(s.phase + 1); }});
    for (int i = 0; i < 3; ++i) {
      c.push_back({std::string("body_") + axis[i] + "@W[m]", [i](const CycleSample& s) { return s.lander.pose.position(i); }});
      c.push_back({std::string("body_v") + axis[i] + "@W[m/s]", [i](const CycleSample& s) { return s.lander.pose.velocity(i); }});
      c.push_back({std::string("body_a") + axis[i] + "@W[m/s^2]", [i](const CycleSample& s) { return s.lander.pose.acceleration(i); }});
    }
    for (int i = 0; i < 3; ++i)
      c.push_back({std::string("com_") + axis[i] + "@W[m]", [i](const CycleSample& s) { return s.mass_centre(i); }});
    c.push_back({"stability_margin[m]", [](const CycleSample& s) { return s.stability_margin; }});
    c.push_back({"distribution_conditioning", [](const CycleSample& s) { return s.distribution.conditioning; }});
    c.push_back({"distribution_active_facets", [](const CycleSample& s) { return static_cast<double>(s.distribution.active_facets); }});
    for (std::size_t l = 0; l < static_cast<std::size_t>(kLegCount); ++l) {
      const std::string L = "L" + std::to_string(l + 1) + "_";
      c.push_back({L + "stance", [l](const CycleSample& s) { return s.lander.feet[l].stance ? 1.0 : 0.0; }});
      for (int i = 0; i < 3; ++i)
        c.push_back({L + "foot_" + axis[i] + "@W[m]", [l, i](const CycleSample& s) { return s.lander.feet[l].position(i); }});
      for (int i = 0; i < 3; ++i)
        c.push_back({L + "F_foot_" + axis[i] + "@W[N]", [l, i](const CycleSample& s) { return s.lander.feet[l].force(i); }});
      c.push_back({L + "F_normal[N]", [l](const CycleSample& s) { return s.contacts[l].normal_force; }});
      c.push_back({L + "friction_margin[N]", [l](const CycleSample& s) { return s.contacts[l].friction_margin; }});
      for (std::size_t j = 0; j < 3; ++j) {
        const std::string b = L + "b" + std::to_string(j + 1);
        c.push_back({b + "[m]", [l, j](const CycleSample& s) { return s.lander.legs[l].kinematics.struts[j].extension; }});
        c.push_back({b + "_dot[m/s]", [l, j](const CycleSample& s) { return s.lander.legs[l].kinematics.struts[j].extension_rate; }});
        c.push_back({b + "_ddot[m/s^2]", [l, j](const CycleSample& s) { return s.lander.legs[l].kinematics.struts[j].extension_acc; }});
        const std::string f = L + "f" + std::to_string(j + 1);
        c.push_back({f + "_drive[N]", [l, j](const CycleSample& s) { return s.lander.legs[l].dynamics.drive_force[j]; }});
        c.push_back({f + "[N]", [l, j](const CycleSample& s) { return s.terms[l].actuators[j].force; }});
        c.push_back({L + "P" + std::to_string(j + 1) + "[W]", [l, j](const CycleSample& s) { return s.terms[l].actuators[j].power; }});
        c.push_back({L + "I" + std::to_string(j + 1) + "[A]", [l, j](const CycleSample& s) { return s.terms[l].actuators[j].current; }});
        c.push_back({L + "Pel" + std::to_string(j + 1) + "[W]", [l, j](const CycleSample& s) { return s.terms[l].actuators[j].electrical; }});
      }
      // Hooke reactions (docs/conventions.md, "Forces") in W: the cross of U_j on
      // fixed part j, moment about the bearing point; the body on the cross of
      // U_j, moment about U_j. The leg model holds them in its O0.
      using Reaction = std::array<Vec3, 3> LegDynamics<double>::*;
      const struct { const char* name; const char* unit; Reaction part; } reactions[] = {
          {"FJ", "N", &LegDynamics<double>::hooke_force}, {"MJ", "N*m", &LegDynamics<double>::hooke_moment},
          {"Fbody_U", "N", &LegDynamics<double>::base_force}, {"Mbody_U", "N*m", &LegDynamics<double>::base_moment}};
      for (std::size_t j = 0; j < 3; ++j)
        for (const auto& r : reactions)
          for (int i = 0; i < 3; ++i)
            c.push_back({L + r.name + std::to_string(j + 1) + "_" + axis[i] + "@W[" + r.unit + "]",
                         [l, j, i, part = r.part](const CycleSample& s) {
                           return (s.lander.bases[l].rotation * (s.lander.legs[l].dynamics.*part)[j])(i);
                         }});
    }
    return c;
  }();
  return c;
}

/// Checked and atomic (file_output.hpp): a full disk is an OutputError, never a partial file.
void write_file(const fs::path& file, const std::string& text) { write_file_atomically(file.string(), text); }

/// Column number (1-based, for gnuplot) of a CSV column.
int col(const std::string& name) {
  const auto& c = columns();
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i].name == name) return static_cast<int>(i + 1);
  return 0;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::string gp_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("''") : std::string(1, ch);
  return q + "'";
}

/// Swing phases as shaded rectangles behind a time plot.
std::string shading(const GaitCycleResult& r) {
  std::ostringstream g;
  int n = 1;
  for (const CyclePhase& p : r.phases)
    if (p.swing_leg)
      g << "set object " << n++ << " rect from " << format_number(p.start) << ", graph 0 to " << format_number(p.end)
        << ", graph 1 fc rgb '#eeeeee' fs solid noborder behind\n";
  return g.str();
}

std::string preamble(const std::string& png, int width, int height) {
  std::ostringstream g;
  g << "# gnuplot script written by lander-gait gait; run from the results folder: gnuplot plots/"
    << fs::path(png).stem().string() << ".gp\n";
  g << "set terminal pngcairo size " << width << "," << height << " noenhanced font 'DejaVu Sans,11'\n";
  g << "set output " << gp_quote(png) << "\nset datafile separator ','\nset grid lc rgb '#dddddd'\n";
  g << "set key outside right top vertical\n";
  return g.str();
}

/// One panel per quantity, twelve actuator lines each, swing phases shaded.
std::string actuator_plot(const GaitCycleResult& r, const std::string& png, const std::string& title,
                          const std::string& ylabel, const std::function<std::string(int leg, int strut)>& column) {
  std::ostringstream g;
  g << preamble(png, 1200, 600) << shading(r) << "set title " << gp_quote(title) << "\nset xlabel 't (s)'\nset ylabel "
    << gp_quote(ylabel) << "\nplot ";
  const char* dash[] = {"1", "2", "4"};
  const char* colour[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e"};
  for (int l = 0; l < kLegCount; ++l)
    for (int j = 0; j < 3; ++j)
      g << (l || j ? ", " : "") << "'series.csv' every ::1 using 1:" << col(column(l, j)) << " with lines lc rgb '"
        << colour[l] << "' dt " << dash[j] << " title 'L" << l + 1 << " b" << j + 1 << "'";
  g << "\n";
  return g.str();
}

}  // namespace

std::vector<std::string> gait_csv_columns() {
  std::vector<std::string> n;
  for (const Column& c : columns()) n.push_back(c.name);
  return n;
}

std::string gait_summary_markdown(const GaitCycleResult& r, const LanderModel& lander) {
  std::ostringstream md;
  md << "# Gait cycle: " << r.gait << "\n\n";
  md << "Lander: " << lander.name << " (" << format_number(r.mass) << " kg, all 37 bodies); gravity "
     << format_number(r.gravity) << " m/s^2.\n\n";
  md << "Cycle: " << format_number(r.duration) << " s, " << r.phases.size() << " phases, " << r.samples.size()
     << " samples; the body travels " << format_number(r.distance) << " m.\n\n";
  md << "## Energy per cycle\n\nFriction included: " << friction_label(lander) << ".\n\n";
  md << "| metric | E (J) | E/d (J/m) | E/(m g d) |\n| --- | --- | --- | --- |\n";
  for (const CycleEnergy& e : r.energy)
    md << "| " << metric_name(e.metric) << " | " << format_number(e.total) << " | " << format_number(e.per_metre) << " | "
       << format_number(e.dimensionless) << " |\n";
  md << "\n## Per phase (J)\n\n| phase | start (s) | end (s) | min stability margin (m) |";
  for (const CycleEnergy& e : r.energy) md << " " << metric_name(e.metric) << " |";
  md << "\n| --- | --- | --- | --- |";
  for (std::size_t k = 0; k < r.energy.size(); ++k) md << " --- |";
  md << "\n";
  for (std::size_t p = 0; p < r.phases.size(); ++p) {
    const CyclePhase& ph = r.phases[p];
    md << "| " << ph.name << " | " << format_number(ph.start) << " | " << format_number(ph.end) << " | "
       << format_number(ph.min_stability_margin) << " |";
    for (const CycleEnergy& e : r.energy) md << " " << format_number(e.per_phase[p]) << " |";
    md << "\n";
  }
  md << "\n## Per leg and actuator (J, electrical; positive work in brackets)\n\n| leg | b1 | b2 | b3 | leg total |\n| --- | --- | --- | --- | --- |\n";
  const CycleEnergy& el = r.energy_of(EnergyMetric::Electrical);
  const CycleEnergy& pw = r.energy_of(EnergyMetric::PositiveWork);
  for (std::size_t i = 0; i < el.per_leg.size(); ++i) {
    md << "| " << lander.legs[i].name << " |";
    for (std::size_t j = 0; j < 3; ++j)
      md << " " << format_number(el.per_actuator[i][j]) << " (" << format_number(pw.per_actuator[i][j]) << ") |";
    md << " " << format_number(el.per_leg[i]) << " (" << format_number(pw.per_leg[i]) << ") |\n";
  }
  double peak_force = 0.0, min_normal = INFINITY, min_friction = INFINITY;
  for (const CycleSample& s : r.samples)
    for (std::size_t i = 0; i < s.terms.size(); ++i) {
      for (const auto& a : s.terms[i].actuators) peak_force = std::max(peak_force, std::abs(a.force));
      if (s.lander.feet[i].stance) {
        min_normal = std::min(min_normal, s.contacts[i].normal_force);
        min_friction = std::min(min_friction, s.contacts[i].friction_margin);
      }
    }
  md << "\n## Margins\n\n- static stability margin, minimum: " << format_number(r.min_stability_margin) << " m\n";
  md << "- peak actuator force: " << format_number(peak_force) << " N\n";
  md << "- stance feet: minimum normal force " << format_number(min_normal) << " N, minimum friction-cone margin "
     << format_number(min_friction) << " N\n";
  int active_facets = 0, active_normals = 0;
  for (const CycleSample& s : r.samples) {
    active_facets += s.distribution.active_facets;
    active_normals += s.distribution.active_normals;
  }
  md << "- foot-force distribution: active friction-pyramid facets " << active_facets << ", feet at the minimum normal force "
     << active_normals << " (summed over the samples; 0 for least squares)\n";
  md << "- pulling or slipping stance feet: " << r.contact_flags.size() << " (leg, sample)\n";
  for (std::size_t k = 0; k < std::min<std::size_t>(r.contact_flags.size(), 20); ++k) {
    const ContactFlag& f = r.contact_flags[k];
    md << "  - " << lander.legs[static_cast<std::size_t>(f.leg.index())].name << " at t = " << format_number(f.time) << " s: "
       << (f.pulling ? "pulls" : "slips") << ", normal force " << format_number(f.margins.normal_force)
       << " N, friction margin " << format_number(f.margins.friction_margin) << " N\n";
  }
  return md.str();
}

std::string gait_series_csv(const GaitCycleResult& r) {
  std::ostringstream csv;
  const auto& c = columns();
  for (std::size_t i = 0; i < c.size(); ++i) csv << (i ? "," : "") << c[i].name;
  csv << "\n";
  for (const CycleSample& s : r.samples) {
    for (std::size_t i = 0; i < c.size(); ++i) csv << (i ? "," : "") << format_number(c[i].value(s));
    csv << "\n";
  }
  return csv.str();
}

GaitReportFiles write_gait_report(const GaitCycleResult& r, const LanderModel& lander, const std::string& folder) {
  GaitReportFiles files;
  const fs::path out(folder);
  std::error_code ec;
  fs::create_directories(out / "plots", ec);
  if (ec) throw OutputError(folder + ": cannot create folder: " + ec.message());
  {
    write_file(out / "series.csv", gait_series_csv(r));
    files.written.push_back("series.csv");
  }
  write_file(out / "summary.md", gait_summary_markdown(r, lander));
  files.written.push_back("summary.md");

  // ---- plots -------------------------------------------------------------------
  std::vector<std::pair<std::string, std::string>> scripts;
  auto name = [](const char* what, int l, int j) { return "L" + std::to_string(l + 1) + "_" + what + std::to_string(j + 1); };
  scripts.push_back({"strokes", actuator_plot(r, "plots/strokes.png", "Actuator strokes (swing phases shaded)", "b (m)",
                                              [&](int l, int j) { return name("b", l, j) + "[m]"; })});
  scripts.push_back({"forces", actuator_plot(r, "plots/forces.png", "Actuator forces with friction (swing phases shaded)", "f (N)",
                                             [&](int l, int j) { return name("f", l, j) + "[N]"; })});
  scripts.push_back({"power", actuator_plot(r, "plots/power.png", "Motor electrical power (swing phases shaded)", "P_el (W)",
                                            [&](int l, int j) { return name("Pel", l, j) + "[W]"; })});
  {
    std::ostringstream g;
    g << preamble("plots/foot_forces.png", 1200, 800) << shading(r) << "set multiplot layout 2,1\n"
      << "set title 'Normal force of the stance feet'\nset ylabel 'F_n (N)'\nplot ";
    for (int l = 0; l < kLegCount; ++l)
      g << (l ? ", " : "") << "'series.csv' every ::1 using 1:($" << col("L" + std::to_string(l + 1) + "_stance") << ">0?$"
        << col("L" + std::to_string(l + 1) + "_F_normal[N]") << ":1/0) with lines title " << gp_quote(lander.legs[static_cast<std::size_t>(l)].name);
    g << "\nset title 'Friction-cone margin mu F_n - |F_t| (negative: slips)'\nset xlabel 't (s)'\nset ylabel 'margin (N)'\nplot ";
    for (int l = 0; l < kLegCount; ++l)
      g << (l ? ", " : "") << "'series.csv' every ::1 using 1:($" << col("L" + std::to_string(l + 1) + "_stance") << ">0?$"
        << col("L" + std::to_string(l + 1) + "_friction_margin[N]") << ":1/0) with lines title " << gp_quote(lander.legs[static_cast<std::size_t>(l)].name);
    g << "\nunset multiplot\n";
    scripts.push_back({"foot_forces", g.str()});
  }
  {
    std::ostringstream g;
    g << preamble("plots/stability.png", 1000, 500) << shading(r)
      << "set title 'Static stability margin (swing phases shaded)'\nset xlabel 't (s)'\nset ylabel 'margin (m)'\n"
      << "plot 'series.csv' every ::1 using 1:" << col("stability_margin[m]") << " with lines lw 2 title 'margin', 0 with lines lc rgb 'black' notitle\n";
    scripts.push_back({"stability", g.str()});
  }
  {
    // Top view: the support triangle at the middle of each swing, the feet, the CoM path.
    std::ostringstream data;
    for (const CyclePhase& p : r.phases) {
      if (!p.swing_leg) continue;
      const CycleSample& s = r.samples[static_cast<std::size_t>((p.first_sample + p.last_sample) / 2)];
      std::vector<Vec3> pts;
      for (const auto& f : s.lander.feet)
        if (f.stance) pts.push_back(f.position);
      pts.push_back(pts.front());
      for (const Vec3& q : pts) data << format_number(q.x()) << "," << format_number(q.y()) << "\n";
      data << "\n\n";
    }
    write_file(out / "plots" / "support_polygons.csv", data.str());
    files.written.push_back("plots/support_polygons.csv");
    std::ostringstream g;
    g << preamble("plots/top_view.png", 900, 900) << "set title 'Top view: feet, support triangles at mid-swing, centre of mass'\n"
      << "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\nplot ";
    int n = 0;
    for (const CyclePhase& p : r.phases)
      if (p.swing_leg) {
        g << (n ? ", " : "") << "'plots/support_polygons.csv' index " << n << " using 1:2 with lines title " << gp_quote(p.name);
        ++n;
      }
    for (int l = 0; l < kLegCount; ++l)
      g << ", 'series.csv' every ::1 using " << col("L" + std::to_string(l + 1) + "_foot_x@W[m]") << ":"
        << col("L" + std::to_string(l + 1) + "_foot_y@W[m]") << " with lines lc rgb 'gray' notitle";
    g << ", 'series.csv' every ::1 using " << col("com_x@W[m]") << ":" << col("com_y@W[m]") << " with lines lw 2 lc rgb 'black' title 'centre of mass'\n";
    scripts.push_back({"top_view", g.str()});
  }
  for (const auto& [stem, text] : scripts) {
    write_file(out / "plots" / (stem + ".gp"), text);
    files.written.push_back("plots/" + stem + ".gp");
  }
  const bool gnuplot = std::system("gnuplot -e 'set terminal pngcairo' > /dev/null 2>&1") == 0;
  if (!gnuplot) {
    files.warnings.push_back("plots: gnuplot with the pngcairo terminal was not found; the scripts are in plots/");
    return files;
  }
  for (const auto& [stem, text] : scripts) {
    const std::string cmd = "cd " + shell_quote(out.string()) + " && gnuplot plots/" + stem + ".gp > plots/gnuplot.log 2>&1";
    if (std::system(cmd.c_str()) == 0)
      files.written.push_back("plots/" + stem + ".png");
    else
      files.warnings.push_back("plots: gnuplot failed on plots/" + stem + ".gp (see plots/gnuplot.log)");
  }
  return files;
}

}  // namespace landergait::problems
