#pragma once
// The exact reaching-time curve T(s0) = int_0^s0 ds/R(s) of s' = -R(s) (Section 2.1.2) on
// a logarithmic grid of s0, for one law and gain set: the data every fit is
// made against. T by reaching_time_quadrature (1e-10 relative), the supremum T_inf where
// the law is fixed-time (nullopt for FPRL). Units: s0 in units of s, times in seconds.
// Failure behaviour: a bad grid throws std::invalid_argument ("key: expected ..., got ...").
#include <cstddef>
#include <optional>
#include <vector>

#include "control/reaching_gains.hpp"

namespace smctune {

/// n points from lo to hi, equally spaced in ln s0, both ends included (lo > 0, n >= 2).
std::vector<double> log_grid(double lo, double hi, std::size_t n);

struct ReachingTimeCurve {
  LawKind law = LawKind::pdprl;
  std::vector<double> s0;            // grid, increasing
  std::vector<double> exact;         // T(s0) [s] by quadrature
  std::optional<double> supremum;    // T_inf [s]; nullopt when not fixed-time
};

ReachingTimeCurve exact_reaching_time_curve(LawKind law, const ReachingGains& gains,
                                            const std::vector<double>& s0_grid);

}  // namespace smctune
