#pragma once
// A batch's disturbance d(t) of (25) tabulated at every instant the closed loop asks for,
// computed once per scenario batch and reused by its later evaluations (the candidates of
// a tune, the laws). d is a function of t alone (sim/disturbance.hpp), so the table holds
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
// Memory: 3 substeps (N + 1) (W + 1) doubles per batch of W lanes (2.2 MB for 10 s at
// 1 kHz and 8 lanes). The tables of a process share a budget (max_table_bytes); past it a
// batch computes d itself (slower, the same bits).
#include <atomic>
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
  // [(n * per_sample + k) * width + lane]; not zeroed on allocation (the kernel's fill
  // writes every entry: a memset of the 1.9 MB was 7 % of a one-off `evaluate`)
  std::unique_ptr<double[]> values;

  // Out of line (disturbance_table.cpp, compiled for plain x86-64): an inline member would
  // also be compiled into each batch kernel with its -m flags, and the linker could hand
  // the AVX-512 copy to code every x86-64 runs (docs/batch-backend.md "Vector width").
  std::size_t per_sample() const;
  /// The W lanes of d at instant t of period n, or nullptr when t is not one of that
  /// period's instants (bitwise equality) or n is outside 0 .. N.
  const double* find(long n, double t) const;
};

/// The instants of every period for `options` (header comment), in table order.
std::vector<double> disturbance_instants(const SimulationOptions& options);

/// The process-wide budget of all tables alive (bytes).
inline constexpr std::size_t max_table_bytes = std::size_t{512} << 20;

/// One batch's table, built by the kernel that uses it (it alone computes d at its width's
/// bits; see the constructor for when) and kept for later evaluations; thread-safe (concurrent evaluations
/// of one batch build it once). A table is for one (Ts, substeps, horizon, width): a call
/// with other options, or one past the budget, gets nullptr (the loop then computes d). It
/// is not keyed by the disturbance: the batch's terms must not change once it has been
/// simulated (a ScenarioBatch is built once; its copies share the table).
class DisturbanceTableCache {
 public:
  /// The table is built at the first get() after `uses_without_table` calls that got
  /// none: a table costs about as much as a few evaluations (mostly the first touch of its
  /// pages), so a batch evaluated a few times only (a one-off `evaluate`: one evaluation per
  /// law) is faster without it (measured: 0.200 s against 0.237 s for tune-pendulum's 384
  /// simulations), while a tune evaluates each batch hundreds of times.
  static constexpr int default_uses_without_table = 3;
  explicit DisturbanceTableCache(int uses_without_table = default_uses_without_table)
      : uses_without_table_(uses_without_table) {}
  DisturbanceTableCache(const DisturbanceTableCache&) = delete;
  DisturbanceTableCache& operator=(const DisturbanceTableCache&) = delete;
  ~DisturbanceTableCache();

  /// fill(table) receives the instants in table.times and writes every entry of table.values.
  /// An exception of fill (or std::bad_alloc) propagates; nothing is kept and a later call
  /// tries again.
  const DisturbanceTable* get(const SimulationOptions& options, int width,
                              const std::function<void(DisturbanceTable&)>& fill) const;

 private:
  int uses_without_table_;
  mutable std::atomic<int> calls_{0};
  mutable std::once_flag once_;
  mutable std::unique_ptr<DisturbanceTable> table_;
  mutable std::size_t bytes_ = 0;
};

}  // namespace smctune
