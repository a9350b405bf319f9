#include "landergait/fitting/friction_report.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "landergait/format.hpp"
#include "landergait/input_error.hpp"
#include "landergait/lander_io.hpp"

namespace landergait::fitting {

namespace {

const char* const kRoles[3] = {"main", "aux_left", "aux_right"};

std::string num(double v) { return std::isnan(v) ? std::string("—") : format_number(v); }

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void write_friction_report(std::ostream& o, const FrictionFitSummary& s) {
  const FrictionFitOptions& opt = s.options;
  o << "# Friction fit\n\n";
  o << "- data: `" << s.source << "`\n";
  o << "- model: " << to_string(opt.form) << (opt.load_dependent ? " + load-dependent mu |F_perp|" : "");
  if (opt.form == FrictionForm::Stribeck) o << " (exponent fixed at " << format_number(opt.stribeck_exponent) << ")";
  o << "\n- loss: " << to_string(opt.loss);
  if (opt.loss != RobustLoss::Squared) o << ", scale " << format_number(opt.loss_scale) << " N";
  o << "\n- held-out motions: ";
  if (opt.holdout.empty()) o << "none";
  for (std::size_t i = 0; i < opt.holdout.size(); ++i) o << (i ? ", " : "") << "`" << opt.holdout[i] << "`";
  o << "\n- minimiser: Ceres trust region (Levenberg-Marquardt) with bounds; Fs = Fc + (Fs - Fc), Fs - Fc >= 0\n";
  o << "- every parameter identifiable: **" << (s.identifiable() ? "yes" : "no") << "**\n";
  for (const std::string& n : s.notes) o << "- note: " << n << "\n";
  for (const ActuatorFrictionFit& a : s.actuators) {
    o << "\n## Actuator " << a.actuator << " (" << kRoles[a.actuator - 1] << ", all legs)\n\n";
    o << "| | |\n| --- | --- |\n";
    o << "| termination | " << a.termination << (a.usable ? "" : " (solution not usable)") << " |\n";
    o << "| iterations | " << a.iterations << " |\n";
    o << "| initial cost | " << num(a.initial_cost) << " |\n";
    o << "| final cost | " << num(a.final_cost) << " |\n";
    o << "| samples fit / held out | " << a.fit_samples << " / " << a.holdout_samples << " |\n";
    o << "| parameters / Jacobian rank | " << a.estimated_count << " / " << a.jacobian_rank << " |\n";
    o << "| residual std (" << (opt.loss == RobustLoss::Squared ? "sqrt(2 cost / (n - p))" : "1.4826 MAD sqrt(n / (n - p))") << ") | " << num(a.residual_std) << " N |\n";
    o << "| RMS / max residual, fit | " << num(a.rms_fit) << " / " << num(a.max_fit) << " N |\n";
    o << "| RMS / max residual, held out | " << num(a.rms_holdout) << " / " << num(a.max_holdout) << " N |\n";
    o << "| covariance | " << (a.covariance_available ? "computed (ceres::Covariance, dense SVD), scaled by the residual variance" : "not computed")
      << (a.covariance_message.empty() ? "" : "; " + a.covariance_message) << " |\n\n";
    o << "| parameter | value | 1 sigma | 95 % interval | truth | flags |\n| --- | --- | --- | --- | --- | --- |\n";
    for (const ParameterEstimate& e : a.estimates) {
      o << "| " << e.name << " [" << e.unit << "] | " << num(e.value) << " | ";
      if (!e.estimated) {
        const bool unused = opt.form == FrictionForm::CoulombViscous && e.name != "load_coefficient";
        o << (unused ? (e.name == "static_force" ? "= coulomb (no Stribeck term)" : "not used (no Stribeck term)") : "fixed") << " | — | "
          << num(e.truth) << " | |\n";
        continue;
      }
      o << num(e.std_error) << " | [" << num(e.lower_95) << ", " << num(e.upper_95) << "] | " << num(e.truth) << " | "
        << (e.identifiable() ? "" : "**not identifiable**: " + e.flags()) << " |\n";
    }
    auto has = [&a](int k) { return !a.estimates[static_cast<std::size_t>(k)].no_covariance && a.estimates[static_cast<std::size_t>(k)].estimated; };
    if (a.covariance_available) {
      o << "\nCorrelation of the estimated parameters:\n\n|";
      for (int k = 0; k < kFrictionParameterCount; ++k)
        if (has(k)) o << " | " << a.estimates[static_cast<std::size_t>(k)].name;
      o << " |\n| ---";
      for (int k = 0; k < kFrictionParameterCount; ++k)
        if (has(k)) o << " | ---";
      o << " |\n";
      for (int i = 0; i < kFrictionParameterCount; ++i) {
        if (!has(i)) continue;
        o << "| " << a.estimates[static_cast<std::size_t>(i)].name;
        for (int j = 0; j < kFrictionParameterCount; ++j) {
          if (!has(j)) continue;
          char buf[32];
          std::snprintf(buf, sizeof buf, "%.3f", a.correlation(i, j));
          o << " | " << buf;
        }
        o << " |\n";
      }
    }
    o << "\n<details><summary>Ceres FullReport</summary>\n\n```\n" << a.ceres_report << "```\n</details>\n";
  }
}

std::vector<std::string> write_friction_plots(const std::string& dir, const FrictionData& data, const FrictionFitSummary& summary,
                                              const FrictionTruth& truth) {
  namespace fs = std::filesystem;
  std::vector<std::string> written;
  const bool gnuplot = std::system("command -v gnuplot > /dev/null 2>&1") == 0;
  for (const ActuatorFrictionFit& a : summary.actuators) {
    const std::string stem = "friction_actuator_" + std::to_string(a.actuator);
    double vmax = 0.0, fperp = 0.0;
    std::size_t n = 0;
    {
      std::ofstream d(fs::path(dir) / (stem + "_data.dat"));
      d << "# stroke_velocity[m/s] measured-model[N]\n";
      for (const FrictionSample& s : data.samples) {
        if (s.actuator != a.actuator) continue;
        d << format_number(s.velocity) << " " << format_number(s.force - s.model_force) << "\n";
        vmax = std::max(vmax, std::abs(s.velocity));
        fperp += s.transverse_force;
        ++n;
      }
    }
    fperp = n ? fperp / static_cast<double>(n) : 0.0;  // the curves at the mean |F_perp|
    const std::optional<FrictionModel>& t = truth[static_cast<std::size_t>(a.actuator - 1)];
    {
      std::ofstream c(fs::path(dir) / (stem + "_curve.dat"));
      c << "# stroke_velocity[m/s] fitted[N] true[N] (at |F_perp| = " << format_number(fperp) << " N)\n";
      const int m = 2001;
      for (int i = 0; i < m; ++i) {
        // Denser near zero velocity, where the Stribeck term lives.
        const double u = -1.0 + 2.0 * i / (m - 1);
        FrictionSample s;
        s.velocity = vmax * u * u * u;
        s.transverse_force = fperp;
        c << format_number(s.velocity) << " " << format_number(friction_of(a.parameters, s)) << " "
          << (t ? format_number(friction_of(*t, s)) : std::string("NaN")) << "\n";
      }
    }
    const std::string zoom = format_number(std::max(10.0 * a.parameters.stribeck_velocity, 0.05 * vmax));
    {
      std::ofstream g(fs::path(dir) / (stem + ".gp"));
      g << "# gnuplot script written by lander-gait fit-friction; run in this folder\n"
        << "set terminal pngcairo size 1400,560 noenhanced\nset output '" << stem << ".png'\n"
        << "set multiplot layout 1,2 title 'actuator " << a.actuator << " (" << kRoles[a.actuator - 1] << "): friction against stroke velocity'\n"
        << "set xlabel 'stroke velocity [m/s]'\nset ylabel 'measured - model force [N]'\nset grid\nset key top left\n";
      const std::string plot = "plot '" + stem + "_data.dat' using 1:2 with points pt 7 ps 0.3 lc rgb '#999999' title 'data', '" + stem +
                               "_curve.dat' using 1:2 with lines lw 2 lc rgb '#0060c0' title 'fitted'" +
                               (t ? ", '" + stem + "_curve.dat' using 1:3 with lines lw 1 dt 2 lc rgb '#c00000' title 'true'" : "") + "\n";
      g << "set title 'all'\n" << plot;
      g << "set title 'near zero velocity'\nset xrange [-" << zoom << ":" << zoom << "]\n" << plot << "unset multiplot\n";
    }
    if (gnuplot) {
      const std::string cmd = "cd " + shell_quote(dir) + " && gnuplot " + shell_quote(stem + ".gp") + " > /dev/null 2>&1";
      if (std::system(cmd.c_str()) == 0) written.push_back((fs::path(dir) / (stem + ".png")).string());
    }
  }
  if (!gnuplot) written.push_back("gnuplot not found: the scripts are in " + dir);
  return written;
}

void write_fitted_lander(const std::string& lander_path, const std::string& out_path, const FrictionFitSummary& summary) {
  std::ifstream in(lander_path, std::ios::binary);
  if (!in) throw InputError(lander_path + ": cannot open file");
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(lander_path + ": " + e.what());
  }
  const YAML::Node legs = root["legs"];
  std::vector<YAML::Node> leg_nodes;
  if (legs && legs["placement"] && legs["placement"].as<std::string>() == "individual") {
    for (const YAML::Node& l : legs["list"]) leg_nodes.push_back(l["leg"]);
  } else if (legs) {
    leg_nodes.push_back(legs["leg"]);
  }
  struct Edit {
    std::size_t pos, length;
    std::string value;
  };
  std::vector<Edit> edits;
  const char* const keys[6] = {"coulomb", "static_force", "stribeck_velocity", "stribeck_exponent", "viscous", "load_coefficient"};
  for (const ActuatorFrictionFit& a : summary.actuators) {
    const double values[6] = {a.parameters.coulomb, a.parameters.static_force, a.parameters.stribeck_velocity,
                              a.parameters.stribeck_exponent, a.parameters.viscous, a.parameters.load_coefficient};
    for (const YAML::Node& leg : leg_nodes) {
      const YAML::Node f = leg[kRoles[a.actuator - 1]]["actuator"]["friction"];
      if (!f || !f.IsMap()) throw InputError(lander_path + ": no friction map for the " + std::string(kRoles[a.actuator - 1]) + " strut");
      for (int k = 0; k < 6; ++k) {
        const YAML::Node v = f[keys[k]];
        if (!v || !v.IsScalar()) throw InputError(lander_path + ": friction of " + kRoles[a.actuator - 1] + " has no scalar '" + keys[k] + "'");
        const std::size_t pos = static_cast<std::size_t>(v.Mark().pos);
        const std::size_t end = text.find_first_of(",}] \t\r\n#", pos);
        char num[40];
        std::snprintf(num, sizeof num, "%.17g", values[k]);
        edits.push_back({pos, (end == std::string::npos ? text.size() : end) - pos, num});
      }
    }
  }
  std::sort(edits.begin(), edits.end(), [](const Edit& x, const Edit& y) { return x.pos > y.pos; });
  for (const Edit& e : edits) text.replace(e.pos, e.length, e.value);
  {
    std::ofstream out(out_path, std::ios::binary);
    if (!out) throw InputError(out_path + ": cannot write file");
    out << text;
  }
  // Read the copy back: it must load and carry the fitted values.
  const LanderModel check = load_lander(out_path);
  for (const ActuatorFrictionFit& a : summary.actuators)
    for (const LegModel& leg : check.legs) {
      const FrictionModel& m = leg.struts[static_cast<std::size_t>(a.actuator - 1)].actuator.friction;
      if (m.asymmetric && !a.parameters.asymmetric)
        throw InputError(lander_path + ": the friction of actuator " + std::to_string(a.actuator) +
                         " has a retraction block, which the (symmetric) fit would leave stale: remove it and fit again");
      if (m.coulomb != a.parameters.coulomb || m.static_force != a.parameters.static_force || m.viscous != a.parameters.viscous ||
          m.stribeck_velocity != a.parameters.stribeck_velocity || m.stribeck_exponent != a.parameters.stribeck_exponent ||
          m.load_coefficient != a.parameters.load_coefficient)
        throw InputError(out_path + ": the written lander does not carry the fitted friction of actuator " + std::to_string(a.actuator));
    }
}

}  // namespace landergait::fitting
