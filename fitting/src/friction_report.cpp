#include "landergait/fitting/friction_report.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "landergait/common/file_output.hpp"
#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"

namespace landergait::fitting {

namespace {

const char* const kRoles[3] = {"main", "aux_left", "aux_right"};

std::string num(double v) { return std::isnan(v) ? std::string("—") : format_number(v); }

/// Which motions a parameter describes: both (symmetric), extension or
/// retraction, or shared by the two directions of an asymmetric fit.
const char* direction_label(const FrictionParameterInfo& p, bool asymmetric) {
  switch (p.direction) {
    case FrictionDirection::Extension: return "extension";
    case FrictionDirection::Retraction: return "retraction";
    case FrictionDirection::Both: break;
  }
  return asymmetric ? "shared" : "both";
}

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
  o << (opt.asymmetric ? "; asymmetric: extension and retraction each have their own Fc, Fs, vs, c (delta and mu shared)" : "");
  o << "\n- loss: " << to_string(opt.loss);
  if (opt.loss != RobustLoss::Squared) o << ", scale " << format_number(opt.loss_scale) << " N";
  o << "\n- held-out motions: ";
  if (opt.holdout.empty()) o << "none";
  for (std::size_t i = 0; i < opt.holdout.size(); ++i) o << (i ? ", " : "") << "`" << opt.holdout[i] << "`";
  o << "\n- minimiser: Ceres trust region (Levenberg-Marquardt) with bounds; Fs = Fc + (Fs - Fc), Fs - Fc >= 0 (per direction)\n";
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
    o << "| parameter | direction | value | 1 sigma | 95 % interval | truth | flags |\n| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const ParameterEstimate& e : a.estimates) {
      o << "| " << e.name << " [" << e.unit << "] | " << direction_label(e.info, opt.asymmetric) << " | " << num(e.value) << " | ";
      if (!e.estimated) {
        const bool unused = opt.form == FrictionForm::CoulombViscous && e.info.term != FrictionTerm::LoadCoefficient;
        o << (unused ? (e.info.term == FrictionTerm::StaticForce ? "= coulomb (no Stribeck term)" : "not used (no Stribeck term)") : "fixed")
          << " | — | " << num(e.truth) << " | |\n";
        continue;
      }
      o << num(e.std_error) << " | [" << num(e.lower_95) << ", " << num(e.upper_95) << "] | " << num(e.truth) << " | "
        << (e.identifiable() ? "" : "**not identifiable**: " + e.flags()) << " |\n";
    }
    std::vector<std::size_t> with_covariance;  // the estimated parameters that have a variance
    for (std::size_t k = 0; k < a.estimates.size(); ++k)
      if (a.estimates[k].estimated && !a.estimates[k].no_covariance) with_covariance.push_back(k);
    if (a.covariance_available) {
      o << "\nCorrelation of the estimated parameters:\n\n|";
      for (std::size_t k : with_covariance) o << " | " << a.estimates[k].name;
      o << " |\n| ---";
      for (std::size_t k = 0; k < with_covariance.size(); ++k) o << " | ---";
      o << " |\n";
      for (std::size_t i : with_covariance) {
        o << "| " << a.estimates[i].name;
        for (std::size_t j : with_covariance) {
          char buf[32];
          std::snprintf(buf, sizeof buf, "%.3f", a.correlation(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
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
    write_file_atomically((fs::path(dir) / (stem + "_data.dat")).string(), [&](std::ostream& d) {
      d << "# stroke_velocity[m/s] measured-model[N]\n";
      for (const FrictionSample& s : data.samples) {
        if (s.actuator != a.actuator) continue;
        d << format_number(s.velocity) << " " << format_number(s.force - s.model_force) << "\n";
        vmax = std::max(vmax, std::abs(s.velocity));
        fperp += s.transverse_force;
        ++n;
      }
    });
    fperp = n ? fperp / static_cast<double>(n) : 0.0;  // the curves at the mean |F_perp|
    const std::optional<FrictionModel>& t = truth[static_cast<std::size_t>(a.actuator - 1)];
    write_file_atomically((fs::path(dir) / (stem + "_curve.dat")).string(), [&](std::ostream& c) {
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
    });
    const std::string zoom = format_number(std::max(10.0 * a.parameters.stribeck_velocity, 0.05 * vmax));
    write_file_atomically((fs::path(dir) / (stem + ".gp")).string(), [&](std::ostream& g) {
      g << "# gnuplot script written by lander-gait fit-friction; run in this folder\n"
        << "set terminal pngcairo size 1400,560 noenhanced\nset output '" << stem << ".png'\n"
        << "set multiplot layout 1,2 title 'actuator " << a.actuator << " (" << kRoles[a.actuator - 1] << "): friction against stroke velocity'\n"
        << "set xlabel 'stroke velocity [m/s]'\nset ylabel 'measured - model force [N]'\nset grid\nset key top left\n";
      const std::string plot = "plot '" + stem + "_data.dat' using 1:2 with points pt 7 ps 0.3 lc rgb '#999999' title 'data', '" + stem +
                               "_curve.dat' using 1:2 with lines lw 2 lc rgb '#0060c0' title 'fitted'" +
                               (t ? ", '" + stem + "_curve.dat' using 1:3 with lines lw 1 dt 2 lc rgb '#c00000' title 'true'" : "") + "\n";
      g << "set title 'all'\n" << plot;
      g << "set title 'near zero velocity'\nset xrange [-" << zoom << ":" << zoom << "]\n" << plot << "unset multiplot\n";
    });
    if (gnuplot) {
      const std::string cmd = "cd " + shell_quote(dir) + " && gnuplot " + shell_quote(stem + ".gp") + " > /dev/null 2>&1";
      if (std::system(cmd.c_str()) == 0) written.push_back((fs::path(dir) / (stem + ".png")).string());
    }
  }
  if (!gnuplot) written.push_back("gnuplot not found: the scripts are in " + dir);
  return written;
}

namespace {

/// Where a flow collection that opens at `open` ('{' or '[') closes (the
/// index of its bracket), skipping quoted scalars and comments.
std::size_t flow_end(const std::string& t, std::size_t open, const std::string& file) {
  int depth = 0;
  for (std::size_t i = open; i < t.size(); ++i) {
    const char c = t[i];
    if (c == '"' || c == '\'') {
      for (++i; i < t.size() && t[i] != c; ++i)
        if (c == '"' && t[i] == '\\') ++i;
    } else if (c == '#' && (i == 0 || std::isspace(static_cast<unsigned char>(t[i - 1])))) {
      i = t.find('\n', i);
      if (i == std::string::npos) break;
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if ((c == '}' || c == ']') && --depth == 0) {
      return i;
    }
  }
  throw InputError(file + ": a flow collection at byte " + std::to_string(open) + " does not close");
}

/// One past the last character of the block collection whose first key is at
/// `pos` (column `column`): the end of its last line indented at least as far
/// (blank and comment lines between its lines belong to it, trailing ones do not).
std::size_t block_end(const std::string& t, std::size_t pos, std::size_t column) {
  std::size_t end = t.find('\n', pos);
  if (end == std::string::npos) return t.size();
  for (std::size_t line = end + 1; line < t.size();) {
    std::size_t next = t.find('\n', line);
    if (next == std::string::npos) next = t.size();
    const std::size_t first = t.find_first_not_of(" \t", line);
    const bool blank = first >= next || t[first] == '#';
    if (!blank) {
      if (first - line < column) break;
      end = next;
    }
    line = next + 1;
  }
  return end;
}

/// One past the end of a node's text: a plain scalar, a flow or a block collection.
std::size_t node_end(const std::string& t, const YAML::Node& n, const std::string& file) {
  const auto pos = static_cast<std::size_t>(n.Mark().pos);
  if (t[pos] == '{' || t[pos] == '[') return flow_end(t, pos, file) + 1;
  if (n.IsMap() || n.IsSequence()) return block_end(t, pos, static_cast<std::size_t>(n.Mark().column));
  const std::size_t end = t.find_first_of(",}] \t\r\n#", pos);
  return end == std::string::npos ? t.size() : end;
}

std::string number17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string retraction_flow_map(const FrictionSide<double>& r) {
  return "{coulomb: " + number17(r.coulomb) + ", static_force: " + number17(r.static_force) + ", stribeck_velocity: " +
         number17(r.stribeck_velocity) + ", viscous: " + number17(r.viscous) + "}";
}

bool same_friction(const FrictionModel& a, const FrictionModel& b) {
  const bool sides = a.coulomb == b.coulomb && a.static_force == b.static_force && a.stribeck_velocity == b.stribeck_velocity &&
                     a.viscous == b.viscous && a.stribeck_exponent == b.stribeck_exponent && a.load_coefficient == b.load_coefficient;
  if (!sides || a.asymmetric != b.asymmetric) return false;
  return !a.asymmetric || (a.retraction.coulomb == b.retraction.coulomb && a.retraction.static_force == b.retraction.static_force &&
                           a.retraction.stribeck_velocity == b.retraction.stribeck_velocity && a.retraction.viscous == b.retraction.viscous);
}

}  // namespace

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
  // Text edits, applied from the back: replace [pos, pos + length) by value.
  struct Edit {
    std::size_t pos, length;
    std::string value;
  };
  std::vector<Edit> edits;
  auto replace_scalars = [&](const YAML::Node& map, const std::string& where, const std::vector<std::pair<const char*, double>>& values) {
    for (const auto& [key, value] : values) {
      const YAML::Node v = map[key];
      if (!v || !v.IsScalar()) throw InputError(lander_path + ": " + where + " has no scalar '" + key + "'");
      const auto pos = static_cast<std::size_t>(v.Mark().pos);
      edits.push_back({pos, node_end(text, v, lander_path) - pos, number17(value)});
    }
  };
  for (const ActuatorFrictionFit& a : summary.actuators) {
    const FrictionModel& m = a.parameters;
    const std::string role = kRoles[a.actuator - 1];
    for (const YAML::Node& leg : leg_nodes) {
      const YAML::Node f = leg[role]["actuator"]["friction"];
      if (!f || !f.IsMap()) throw InputError(lander_path + ": no friction map for the " + role + " strut");
      replace_scalars(f, "friction of " + role, {{"coulomb", m.coulomb}, {"static_force", m.static_force}, {"stribeck_velocity", m.stribeck_velocity},
                                                {"stribeck_exponent", m.stribeck_exponent}, {"viscous", m.viscous}, {"load_coefficient", m.load_coefficient}});
      YAML::Node key, block;  // the retraction entry, if any
      bool has_retraction = false;
      for (auto it = f.begin(); it != f.end(); ++it)
        if (it->first.IsScalar() && it->first.Scalar() == "retraction") {
          key.reset(it->first);
          block.reset(it->second);
          has_retraction = true;
        }
      const auto fpos = static_cast<std::size_t>(f.Mark().pos);
      const bool flow = text[fpos] == '{';
      if (m.asymmetric && has_retraction) {
        if (!block.IsMap()) throw InputError(lander_path + ": friction of " + role + ": 'retraction' is not a map");
        replace_scalars(block, "retraction friction of " + role, {{"coulomb", m.retraction.coulomb}, {"static_force", m.retraction.static_force},
                                                                  {"stribeck_velocity", m.retraction.stribeck_velocity}, {"viscous", m.retraction.viscous}});
      } else if (m.asymmetric) {
        // A new retraction entry at the end of the friction map.
        const std::string entry = "retraction: " + retraction_flow_map(m.retraction);
        if (flow)
          edits.push_back({flow_end(text, fpos, lander_path), 0, ", " + entry});
        else
          edits.push_back({node_end(text, f, lander_path), 0, "\n" + std::string(static_cast<std::size_t>(f.Mark().column), ' ') + entry});
      } else if (has_retraction) {
        // A symmetric fit: the old retraction entry goes (it would overrule the fit for v < 0).
        std::size_t from = static_cast<std::size_t>(key.Mark().pos), to = node_end(text, block, lander_path);
        if (flow) {
          const std::size_t comma = text.find_last_not_of(" \t\r\n", from - 1);
          if (text[comma] == ',') {
            from = comma;
          } else {  // the first entry: take the comma after it instead
            to = text.find_first_not_of(" \t\r\n", to);
            if (to < text.size() && text[to] == ',') to = text.find_first_not_of(" \t\r\n", to + 1);
          }
        } else {
          from = text.rfind('\n', from) + 1;  // its whole lines
          to = to < text.size() ? to + 1 : to;
        }
        edits.push_back({from, to - from, ""});
      }
    }
  }
  std::sort(edits.begin(), edits.end(), [](const Edit& x, const Edit& y) { return x.pos > y.pos; });
  for (const Edit& e : edits) text.replace(e.pos, e.length, e.value);
  write_file_atomically(out_path, text);
  // Read the copy back: it must load and carry exactly the fitted values.
  const LanderModel check = load_lander(out_path);
  for (const ActuatorFrictionFit& a : summary.actuators)
    for (const LegModel& leg : check.legs)
      if (!same_friction(leg.struts[static_cast<std::size_t>(a.actuator - 1)].actuator.friction, a.parameters))
        throw InputError(out_path + ": the written lander does not carry the fitted friction of actuator " + std::to_string(a.actuator));
}

}  // namespace landergait::fitting
