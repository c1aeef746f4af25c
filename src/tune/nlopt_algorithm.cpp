#include "tune/nlopt_algorithm.hpp"

#include <array>

namespace smctune {
namespace {

constexpr std::array<NloptAlgorithmInfo, 15> kAlgorithms = {{
    {"GN_DIRECT_L", nlopt::GN_DIRECT_L, true, false, false},
    {"GN_CRS2_LM", nlopt::GN_CRS2_LM, true, false, false},
    {"GN_ISRES", nlopt::GN_ISRES, true, false, true},
    {"GN_ESCH", nlopt::GN_ESCH, true, false, false},
    {"GN_MLSL_LDS", nlopt::GN_MLSL_LDS, true, true, false},
    {"LN_BOBYQA", nlopt::LN_BOBYQA, false, false, false},
    {"LN_COBYLA", nlopt::LN_COBYLA, false, false, true},
    {"LN_NELDERMEAD", nlopt::LN_NELDERMEAD, false, false, false},
    {"LN_SBPLX", nlopt::LN_SBPLX, false, false, false},
    {"AUGLAG", nlopt::AUGLAG, false, true, true},
    {"AUGLAG_EQ", nlopt::AUGLAG_EQ, false, true, true},
    {"cmaes", nlopt::GN_CRS2_LM, true, false, false, true},
    {"xnes", nlopt::GN_CRS2_LM, true, false, false, true},
    {"sade", nlopt::GN_CRS2_LM, true, false, false, true},
    {"pso", nlopt::GN_CRS2_LM, true, false, false, true},
}};

}  // namespace

std::span<const NloptAlgorithmInfo> nlopt_algorithms() { return kAlgorithms; }

const NloptAlgorithmInfo* find_nlopt_algorithm(std::string_view name) {
  for (const auto& a : kAlgorithms)
    if (a.name == name) return &a;
  return nullptr;
}

std::string nlopt_algorithm_names(bool (*keep)(const NloptAlgorithmInfo&)) {
  std::string out;
  for (const auto& a : kAlgorithms)
    if (keep(a)) out += (out.empty() ? "" : ", ") + std::string(a.name);
  return out;
}

std::string equality_capable_algorithm_names() {
  return nlopt_algorithm_names([](const NloptAlgorithmInfo& a) { return a.accepts_equality; });
}

}  // namespace smctune
