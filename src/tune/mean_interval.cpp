#include "tune/mean_interval.hpp"

#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/students_t.hpp>

namespace smctune {

MeanInterval mean_interval(const std::vector<double>& values, double level) {
  if (values.empty()) throw std::invalid_argument("mean_interval: no values");
  if (!(level > 0.0 && level < 1.0)) throw std::invalid_argument("mean_interval: level outside (0, 1)");
  MeanInterval m;
  m.repeats = values.size();
  double sum = 0.0;
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("mean_interval: a non-finite value");
    sum += v;
  }
  const double n = static_cast<double>(values.size());
  m.mean = sum / n;
  m.lower = m.upper = m.mean;
  if (values.size() < 2) return m;
  double squares = 0.0;  // two-pass: no cancellation for values far from 0
  for (double v : values) squares += (v - m.mean) * (v - m.mean);
  m.standard_deviation = std::sqrt(squares / (n - 1.0));
  const boost::math::students_t t_distribution(n - 1.0);
  const double t = boost::math::quantile(t_distribution, 0.5 + 0.5 * level);
  const double half = t * m.standard_deviation / std::sqrt(n);
  m.lower = m.mean - half;
  m.upper = m.mean + half;
  m.spread_known = true;
  return m;
}

IntervalOrder compare_intervals(const MeanInterval& a, const MeanInterval& b, bool higher_is_better) {
  if (!a.spread_known || !b.spread_known) return IntervalOrder::overlapping;
  const bool a_above = a.lower > b.upper, b_above = b.lower > a.upper;
  if (a_above) return higher_is_better ? IntervalOrder::better : IntervalOrder::worse;
  if (b_above) return higher_is_better ? IntervalOrder::worse : IntervalOrder::better;
  return IntervalOrder::overlapping;
}

std::string_view to_string(IntervalOrder order) {
  switch (order) {
    case IntervalOrder::better: return "better";
    case IntervalOrder::worse: return "worse";
    case IntervalOrder::overlapping: return "overlapping";
  }
  return "overlapping";
}

}  // namespace smctune
