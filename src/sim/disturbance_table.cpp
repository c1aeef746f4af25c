#include "sim/disturbance_table.hpp"

#include <atomic>
#include <memory>

namespace smctune {

namespace {

std::atomic<std::size_t> tabulated_bytes{0};

}  // namespace

std::size_t DisturbanceTable::per_sample() const { return 3 * static_cast<std::size_t>(substeps); }

const double* DisturbanceTable::find(long n, double t) const {
  if (n < 0 || n > samples) return nullptr;
  const std::size_t per = per_sample();
  const std::size_t base = static_cast<std::size_t>(n) * per;
  for (std::size_t k = 0; k < per; ++k)
    if (times[base + k] == t) return &values[(base + k) * static_cast<std::size_t>(width)];
  return nullptr;
}

// Compiled with -ffp-contract=off (CMakeLists.txt), as the kernels are: a fused t + j * h
// would be another double than the kernel's, and every lookup of substeps >= 2 would miss.
std::vector<double> disturbance_instants(const SimulationOptions& options) {
  const long samples = options.sample_count();
  const double Ts = options.Ts;
  const double h = Ts / options.substeps;
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(samples + 1) * 3 * static_cast<std::size_t>(options.substeps));
  for (long n = 0; n <= samples; ++n) {
    // The same expressions as sim/closed_loop.hpp and sim/rk4.hpp, so the same doubles.
    const double t = static_cast<double>(n) * Ts;
    times.push_back(t);
    for (int j = 0; j < options.substeps; ++j) {
      const double tj = j == 0 ? t : t + j * h;
      if (j > 0) times.push_back(tj);
      times.push_back(tj + 0.5 * h);
      times.push_back(tj + h);
    }
  }
  return times;
}

DisturbanceTableCache::~DisturbanceTableCache() {
  if (table_) tabulated_bytes.fetch_sub(bytes_);
}

const DisturbanceTable* DisturbanceTableCache::get(const SimulationOptions& options, int width,
                                                   const std::function<void(DisturbanceTable&)>& fill) const {
  // The first uses_without_table_ calls compute d themselves (relaxed: which call builds
  // the table changes no bits, only when the speed-up starts).
  if (calls_.load(std::memory_order_relaxed) < uses_without_table_ &&
      calls_.fetch_add(1, std::memory_order_relaxed) < uses_without_table_)
    return nullptr;
  std::call_once(once_, [&] {
    auto table = std::make_unique<DisturbanceTable>();
    table->Ts = options.Ts;
    table->substeps = options.substeps;
    table->samples = options.sample_count();
    table->width = width;
    const std::size_t entries = static_cast<std::size_t>(table->samples + 1) * table->per_sample();
    const std::size_t bytes = entries * (static_cast<std::size_t>(width) + 1) * sizeof(double);
    if (tabulated_bytes.fetch_add(bytes) + bytes > max_table_bytes) {
      tabulated_bytes.fetch_sub(bytes);
      return;  // over the budget: this batch computes d itself
    }
    try {
      table->times = disturbance_instants(options);
      table->values = std::make_unique_for_overwrite<double[]>(entries * static_cast<std::size_t>(width));
      fill(*table);
    } catch (...) {  // nothing kept: the budget back, and call_once lets a later call retry
      tabulated_bytes.fetch_sub(bytes);
      throw;
    }
    bytes_ = bytes;
    table_ = std::move(table);
  });
  const DisturbanceTable* t = table_.get();
  if (t == nullptr || t->Ts != options.Ts || t->substeps != options.substeps || t->samples != options.sample_count() ||
      t->width != width)
    return nullptr;
  return t;
}

}  // namespace smctune
