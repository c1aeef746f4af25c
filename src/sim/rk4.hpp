#pragma once
// Classic fixed-step fourth-order Runge-Kutta step for y' = f(t, y), y a std::array.
// Global error O(h^4) on smooth right-hand sides (tested in tests/sim/rk4_test.cpp).
// f must be callable as f(t, y) -> std::array<T, N>, T = double or an xsimd batch (every
// lane takes the same step h at the same t). No allocation.
#include <array>
#include <cstddef>

namespace smctune {

/// One step given the first stage k1 = f(t, y) already evaluated (the closed loop
/// reuses the plant terms it computed for the control at the sample instant).
template <std::size_t N, class T = double, class F>
inline std::array<T, N> rk4_step_from(F&& f, double t, const std::array<T, N>& y, double h,
                                      const std::array<T, N>& k1) {
  std::array<T, N> tmp;
  for (std::size_t i = 0; i < N; ++i) tmp[i] = y[i] + 0.5 * h * k1[i];
  const std::array<T, N> k2 = f(t + 0.5 * h, tmp);
  for (std::size_t i = 0; i < N; ++i) tmp[i] = y[i] + 0.5 * h * k2[i];
  const std::array<T, N> k3 = f(t + 0.5 * h, tmp);
  for (std::size_t i = 0; i < N; ++i) tmp[i] = y[i] + h * k3[i];
  const std::array<T, N> k4 = f(t + h, tmp);
  std::array<T, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = y[i] + (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return out;
}

template <std::size_t N, class T = double, class F>
inline std::array<T, N> rk4_step(F&& f, double t, const std::array<T, N>& y, double h) {
  return rk4_step_from(f, t, y, h, f(t, y));
}

}  // namespace smctune
