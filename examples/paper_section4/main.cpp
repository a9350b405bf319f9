// paper_section4: the paper's section-4 check (its Figs. 7-9). The swing
// step of the paper (100 s, 100 mm forward, 50 mm high, 400 samples) is run
// through the project's Newton-Euler model (Leg::evaluate) and through the
// independent Simbody virtual prototype; the joint forces of links 1, 3 and 5
// at their prismatic joints are written side by side as CSV, plotted with
// gnuplot, and the largest model/prototype deviation of every curve is printed.
//
//   paper_section4 [lander.yaml] [--out DIR] [--leg 1..4] [--duration T] [--samples N] [--no-plots]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "landergait/trajectory/foot_path.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/model/leg.hpp"
#include "landergait/model/leg_number.hpp"
#include "landergait/virtual_prototype.hpp"

using namespace landergait;

namespace {

constexpr std::array<const char*, 3> kAxis{{"x", "y", "z"}};
constexpr std::array<int, 3> kFixedLink{{1, 3, 5}};
constexpr std::array<int, 3> kSlidingLink{{2, 4, 6}};

struct Curves {
  std::vector<double> t;
  // [strut][axis][sample]
  std::array<std::array<std::vector<double>, 3>, 3> model, proto;
  double foot_error = 0.0;  // m, prototype foot vs commanded path
};

struct Deviation {
  double max_abs = 0.0;  // N
  double peak = 0.0;     // N, peak |model|
  double at_time = 0.0;  // s
};

Deviation deviation(const std::vector<double>& t, const std::vector<double>& a, const std::vector<double>& b) {
  Deviation d;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d.peak = std::max(d.peak, std::abs(a[i]));
    const double e = std::abs(a[i] - b[i]);
    if (e > d.max_abs) {
      d.max_abs = e;
      d.at_time = t[i];
    }
  }
  return d;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

void write_csv(const std::filesystem::path& file, const Curves& c, const LanderModel& lander, int leg,
               double duration) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << "# paper_section4: joint forces at the prismatic joints of links 1, 3, 5 (paper Figs. 7-9)\n"
      << "# lander: " << lander.name << " (" << lander.source << "), leg " << leg + 1 << " ("
      << lander.legs[static_cast<std::size_t>(leg)].name << "), paper swing step, T = " << duration << " s, "
      << c.t.size() << " samples\n"
      << "# F_12, F_34, F_56: force ON the sliding part (link 2, 4, 6) BY the fixed part (link 1, 3, 5), N,\n"
      << "# in the link frame of link 1, 3, 5: x along the strut towards its end (x = drive force),\n"
      << "# z = the second Hooke axis, y = z cross x.\n"
      << "# model = LanderGait Newton-Euler (Leg::evaluate); vp = Simbody virtual prototype.\n";
  out << "t_s";
  for (std::size_t j = 0; j < 3; ++j)
    for (const char* src : {"model", "vp"})
      for (std::size_t a = 0; a < 3; ++a) out << ",link" << kFixedLink[j] << "_" << src << "_F" << kAxis[a] << "_N";
  out << "\n";
  char buf[40];
  for (std::size_t i = 0; i < c.t.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.6f", c.t[i]);
    out << buf;
    for (std::size_t j = 0; j < 3; ++j) {
      for (const auto* src : {&c.model, &c.proto}) {
        for (std::size_t a = 0; a < 3; ++a) {
          std::snprintf(buf, sizeof buf, ",%.12e", (*src)[j][a][i]);
          out << buf;
        }
      }
    }
    out << "\n";
  }
}

/// One PNG per link, three panels (x, y, z), model as a line and the
/// prototype as open circles on every k-th sample so both stay visible.
/// Text for a single-quoted gnuplot string in enhanced mode.
std::string gnuplot_text(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '_' || ch == '^' || ch == '{' || ch == '}' || ch == '@' || ch == '&' || ch == '~') out += '\\';
    if (ch == '\'') {
      out += "''";
      continue;
    }
    out += ch;
  }
  return out;
}

bool plot(const std::filesystem::path& dir, const std::string& csv_name, const Curves& c,
          const std::array<std::array<Deviation, 3>, 3>& dev, double duration, const std::string& subtitle) {
  const std::filesystem::path script = dir / "paper_section4.gp";
  std::ofstream gp(script);
  if (!gp) return false;
  const std::size_t every = std::max<std::size_t>(1, c.t.size() / 40);
  gp << "# gnuplot script written by paper_section4; run: gnuplot paper_section4.gp (in this folder)\n"
     << "set datafile separator ','\n"
     << "set datafile commentschars '#t'  # '#' notes and the 't_s,...' header line\n"
     << "set terminal pngcairo size 1000,1100 enhanced font 'DejaVu Sans,12' linewidth 1.5\n"
     << "set grid lc rgb '#dddddd'\n"
     << "set key top center horizontal box opaque samplen 2 spacing 1.1\n"
     << "set offsets 0, 0, graph 0.30, graph 0.08  # room for the key above the curves\n"
     << "set lmargin 12\n"
     << "set xrange [0:" << duration << "]\n"
     << "set format y '%g'\n";
  const std::array<int, 3> figure{{7, 8, 9}};
  for (std::size_t j = 0; j < 3; ++j) {
    const std::string png = "fig" + std::to_string(figure[j]) + "_link" + std::to_string(kFixedLink[j]) + ".png";
    gp << "\nset output '" << png << "'\n"
       << "set multiplot layout 3,1 title 'Joint force of link " << kFixedLink[j] << " at its prismatic joint: F_{"
       << kFixedLink[j] << kSlidingLink[j] << "} on link " << kSlidingLink[j] << ", link-" << kFixedLink[j]
       << " frame (cf. paper Fig. " << figure[j] << ")'.\"\\n\".'" << gnuplot_text(subtitle) << "' font ',13'\n";
    for (std::size_t a = 0; a < 3; ++a) {
      // Columns: 1 = t; strut j occupies 6 columns from 2 + 6 j: model x,y,z then vp x,y,z.
      const std::size_t model_col = 2 + 6 * j + a, vp_col = model_col + 3;
      gp << "set ylabel 'F_" << kAxis[a] << " (N)'\n"
         << (a == 2 ? "set xlabel 'time t (s)'\n" : "unset xlabel\n")
         << "set title '" << kAxis[a] << " component -- max |model - prototype| = "
         << format("%.2e", dev[j][a].max_abs) << " N' font ',11'\n"
         << "plot '" << csv_name << "' using 1:" << model_col
         << " with lines lw 2 lc rgb '#1f4e9c' title 'model (Newton-Euler)', \\\n"
         << "     '' every " << every << " using 1:" << vp_col
         << " with points pt 6 ps 1.1 lc rgb '#d62728' title 'virtual prototype (Simbody)'\n";
    }
    gp << "unset multiplot\n";
  }
  gp.close();
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot paper_section4.gp";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Paper section 4: model vs Simbody virtual prototype, joint forces of links 1, 3, 5"};
  std::string lander_file;
  std::string out_dir = "paper_section4_out";
  int leg_number = 1;  // 1..4, as everywhere (docs/conventions.md)
  double duration = kPaperStepDuration;
  int samples = kPaperSampleCount;
  bool no_plots = false;
  app.add_option("lander", lander_file, "lander file (YAML); default: the reference lander");
  app.add_option("-o,--out", out_dir, "output folder")->capture_default_str();
  app.add_option("-l,--leg", leg_number, "swing leg 1..4")->check(CLI::Range(1, 4))->capture_default_str();
  app.add_option("-T,--duration", duration, "step duration in s (the paper's: 100; its times are scaled)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("-n,--samples", samples, "samples along the step")->check(CLI::Range(2, 1000000))->capture_default_str();
  app.add_flag("--no-plots", no_plots, "write the CSV only");
  CLI11_PARSE(app, argc, argv);

  try {
    const int leg = LegNumber(leg_number).index();
    const LanderModel lander = lander_file.empty() ? default_lander() : load_lander(lander_file);
    const FootPath<double> path = fast_paper_swing_step(duration);
    const FootMotion motion = step_foot_motion(lander, leg, path);
    const Leg model(lander, LegNumber(leg_number));
    VirtualPrototype vp(lander, leg);
    vp.set_foot_motion(motion);

    Curves c;
    for (int i = 0; i < samples; ++i) {
      const double t = duration * (static_cast<double>(i) / (samples - 1));
      LegSample<double> m;
      model.evaluate(motion(t), m);
      const PrototypeSample p = vp.evaluate(t);
      c.t.push_back(t);
      c.foot_error = std::max(c.foot_error, p.foot_position_error);
      for (std::size_t j = 0; j < 3; ++j) {
        // The model's F_12 etc. are in O0; express them in the model's own link frame.
        const Vec3 fm = m.kinematics.struts[j].rotation.transpose() * m.dynamics.prismatic_force[j];
        for (std::size_t a = 0; a < 3; ++a) {
          c.model[j][a].push_back(fm(static_cast<Eigen::Index>(a)));
          c.proto[j][a].push_back(p.prismatic_force_link[j](static_cast<Eigen::Index>(a)));
        }
      }
    }

    std::array<std::array<Deviation, 3>, 3> dev;
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t a = 0; a < 3; ++a) dev[j][a] = deviation(c.t, c.model[j][a], c.proto[j][a]);

    const std::filesystem::path dir(out_dir);
    std::filesystem::create_directories(dir);
    const std::string csv_name = "paper_section4_leg" + std::to_string(leg_number) + ".csv";
    write_csv(dir / csv_name, c, lander, leg, duration);

    std::cout << "paper section 4: " << lander.name << ", leg " << leg + 1 << ", T = " << duration << " s, " << samples
              << " samples\n"
              << "prototype foot vs commanded path: max " << format("%.2e", c.foot_error) << " m\n"
              << "largest deviation, model vs virtual prototype (force on link 2/4/6 by link 1/3/5, link frame):\n";
    for (std::size_t j = 0; j < 3; ++j) {
      for (std::size_t a = 0; a < 3; ++a) {
        const Deviation& d = dev[j][a];
        std::cout << "  link " << kFixedLink[j] << " F" << kAxis[a] << ": " << format("%10.3e", d.max_abs)
                  << " N  (peak |F| " << format("%9.4f", d.peak) << " N, relative "
                  << format("%.2e", d.peak > 0 ? d.max_abs / d.peak : 0.0) << ", at t = " << format("%.3f", d.at_time)
                  << " s)\n";
      }
    }
    std::cout << "CSV: " << (dir / csv_name).string() << "\n";
    if (!no_plots) {
      std::ostringstream subtitle;
      subtitle << lander.name << ", leg " << leg + 1 << " (" << lander.legs[static_cast<std::size_t>(leg)].name
               << "), paper swing step, T = " << duration << " s";
      if (plot(dir, csv_name, c, dev, duration, subtitle.str())) {
        std::cout << "plots: " << (dir / "fig7_link1.png").string() << ", fig8_link3.png, fig9_link5.png\n";
      } else {
        std::cerr << "paper_section4: gnuplot failed (is gnuplot installed?); the CSV and "
                  << (dir / "paper_section4.gp").string() << " are written\n";
        return 2;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "paper_section4: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
