#include "sim/disturbance_table.hpp"

#include <atomic>

namespace smctune {

namespace {

std::atomic<std::size_t> tabulated_bytes{0};

}  // namespace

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
    table->times = disturbance_instants(options);
    table->values.assign(entries * static_cast<std::size_t>(width), 0.0);
    fill(*table);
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
