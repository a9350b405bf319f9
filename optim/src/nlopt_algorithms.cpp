#include "nlopt_algorithms.hpp"

#include <array>
#include <stdexcept>

#include <nlopt.h>

namespace landergait::optim::detail {

namespace {
//                       key           algorithm          grad   global ineq   eq     sub    localsub pop
constexpr std::array<NloptAlgorithmInfo, 15> kAlgorithms{{
    {"slsqp",      nlopt::LD_SLSQP,      true,  false, true,  true,  false, false, false},
    {"mma",        nlopt::LD_MMA,        true,  false, true,  false, false, false, false},
    {"ccsaq",      nlopt::LD_CCSAQ,      true,  false, true,  false, false, false, false},
    {"lbfgs",      nlopt::LD_LBFGS,      true,  false, false, false, false, false, false},
    {"cobyla",     nlopt::LN_COBYLA,     false, false, true,  true,  false, false, false},
    {"bobyqa",     nlopt::LN_BOBYQA,     false, false, false, false, false, false, false},
    {"neldermead", nlopt::LN_NELDERMEAD, false, false, false, false, false, false, false},
    {"sbplx",      nlopt::LN_SBPLX,      false, false, false, false, false, false, false},
    {"direct_l",   nlopt::GN_DIRECT_L,   false, true,  false, false, false, false, false},
    {"crs2_lm",    nlopt::GN_CRS2_LM,    false, true,  false, false, false, false, true},
    {"isres",      nlopt::GN_ISRES,      false, true,  true,  true,  false, false, true},
    {"esch",       nlopt::GN_ESCH,       false, true,  false, false, false, false, true},
    {"mlsl",       nlopt::G_MLSL_LDS,    false, true,  false, false, true,  true,  true},
    {"auglag",     nlopt::AUGLAG,        false, false, true,  true,  true,  false, false},
    {"auglag_eq",  nlopt::AUGLAG_EQ,     false, false, true,  true,  true,  false, false},
}};

}  // namespace

const NloptAlgorithmInfo* find_nlopt_algorithm(std::string_view key) {
  for (const auto& a : kAlgorithms)
    if (a.key == key) return &a;
  return nullptr;
}

std::vector<std::string> nlopt_algorithm_names() {
  std::vector<std::string> names;
  for (const auto& a : kAlgorithms) names.emplace_back(a.key);
  return names;
}

std::vector<const NloptAlgorithmInfo*> parse_nlopt_chain(const std::string& text) {
  std::vector<const NloptAlgorithmInfo*> chain;
  std::string rest = text;  // exact: make_solver trimmed the name
  while (true) {
    const auto open = rest.find('(');
    const std::string key = open == std::string::npos ? rest : rest.substr(0, open);
    const NloptAlgorithmInfo* info = find_nlopt_algorithm(key);
    if (!info) {
      std::string known;
      for (const auto& a : kAlgorithms) known += (known.empty() ? "" : ", ") + std::string(a.key);
      throw std::invalid_argument("unknown NLopt algorithm '" + key + "' in 'nlopt:" + text + "' (known: " + known + ")");
    }
    if (!chain.empty() && chain.back()->local_subsidiary && (info->global || info->subsidiary))
      throw std::invalid_argument("'nlopt:" + text + "': the local solver of " + std::string(chain.back()->key) +
                                  " must be a local algorithm, not " + key);
    if (!chain.empty() && (info->algorithm == nlopt::AUGLAG || info->algorithm == nlopt::AUGLAG_EQ))
      throw std::invalid_argument("'nlopt:" + text + "': AUGLAG can only be the outermost algorithm");
    chain.push_back(info);
    if (open == std::string::npos) {
      if (info->subsidiary)
        throw std::invalid_argument("'nlopt:" + text + "': " + key + " needs a subsidiary solver, e.g. nlopt:" + key +
                                    "(lbfgs)");
      return chain;
    }
    if (!info->subsidiary)
      throw std::invalid_argument("'nlopt:" + text + "': " + key + " takes no subsidiary solver");
    if (rest.back() != ')') throw std::invalid_argument("'nlopt:" + text + "': unbalanced parentheses");
    rest = rest.substr(open + 1, rest.size() - open - 2);
  }
}

std::string describe_chain(const std::vector<const NloptAlgorithmInfo*>& chain) {
  std::string out, close;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    out += nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(chain[i]->algorithm));
    if (i + 1 < chain.size()) {
      out += "(";
      close += ")";
    }
  }
  return out + close;
}

}  // namespace landergait::optim::detail
