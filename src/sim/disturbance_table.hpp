#pragma once
// A batch's disturbance d(t) of (25) tabulated at every instant the closed loop asks for,
// computed once per scenario batch and reused by every evaluation of it (every candidate of
// a tune, every law). d is a function of t alone (sim/disturbance.hpp), so the table holds
// exactly what the loop would compute: the same function, the same lane type, the same
// instants (the loop looks an instant up by its exact double value, and computes d itself
// where the table has no entry), hence the same bits. It saves the disturbance's sines:
// 8 per noise term at two new instants per sample period, about a tenth of a batch
// evaluation of studies/tune-pendulum.toml (docs/batch-backend.md "Disturbance table").
//
// Instants of sample period n, in the loop's order (sim/closed_loop.hpp, sim/rk4.hpp),
// h = Ts / substeps:
//   t_n = n Ts                                          the control (and RK4 stage 1)
//   for substep j = 0 .. substeps - 1, t_j = t_n + j h:
//     t_j (j >= 1), t_j + 0.5 h (stages 2, 3), t_j + h (stage 4)
// so 3 substeps entries per period, for n = 0 .. N (N = horizon / Ts).
//
// Memory: 3 substeps (N + 1) (W + 1) doubles per batch of W lanes (1.9 MB for 10 s at
// 1 kHz and 8 lanes). The tables of a process share a budget (max_table_bytes); past it a
// batch computes d itself (slower, the same bits).
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "sim/simulation_types.hpp"

namespace smctune {

struct DisturbanceTable {
  double Ts = 0.0;
  int substeps = 0;
  long samples = 0;  // N: periods 0 .. N
  int width = 0;     // lanes per entry
  std::vector<double> times;   // [n * per_sample + k], the instants above
  std::vector<double> values;  // [(n * per_sample + k) * width + lane]

  std::size_t per_sample() const { return 3 * static_cast<std::size_t>(substeps); }
  /// The W lanes of d at instant t of period n, or nullptr when t is not one of that
  /// period's instants (bitwise equality) or n is outside 0 .. N.
  const double* find(long n, double t) const {
    if (n < 0 || n > samples) return nullptr;
    const std::size_t base = static_cast<std::size_t>(n) * per_sample();
    for (std::size_t k = 0; k < per_sample(); ++k)
      if (times[base + k] == t) return &values[(base + k) * static_cast<std::size_t>(width)];
    return nullptr;
  }
};

/// The instants of every period for `options` (header comment), in table order.
std::vector<double> disturbance_instants(const SimulationOptions& options);

/// The process-wide budget of all tables alive (bytes).
inline constexpr std::size_t max_table_bytes = std::size_t{512} << 20;

/// One batch's table, built on first use by the kernel that needs it (it alone computes d
/// at its width's bits) and kept for later evaluations; thread-safe (concurrent evaluations
/// of one batch build it once). A table is for one (Ts, substeps, horizon): a call with
/// other options, or one past the budget, gets nullptr (the loop then computes d).
class DisturbanceTableCache {
 public:
  DisturbanceTableCache() = default;
  DisturbanceTableCache(const DisturbanceTableCache&) = delete;
  DisturbanceTableCache& operator=(const DisturbanceTableCache&) = delete;
  ~DisturbanceTableCache();

  /// fill(table) receives the instants in table.times and writes table.values.
  const DisturbanceTable* get(const SimulationOptions& options, int width,
                              const std::function<void(DisturbanceTable&)>& fill) const;

 private:
  mutable std::once_flag once_;
  mutable std::unique_ptr<DisturbanceTable> table_;
  mutable std::size_t bytes_ = 0;
};

}  // namespace smctune
