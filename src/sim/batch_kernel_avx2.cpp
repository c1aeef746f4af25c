// The batch backend at width 4 (AVX2 + FMA), compiled with this instruction set's flags
// only here (CMakeLists.txt); selected at run time by sim/batch_simulation.cpp.
// xsimd 8.1 defines two non-template inline functions (the Payne-Hanek argument reduction
// of sin and cos); renamed per translation unit, so the linker cannot pick this file's
// wide-instruction copy for another kernel's call (docs/batch-backend.md).
#define __ieee754_rem_pio2 smctune_avx2_ieee754_rem_pio2
#define __kernel_rem_pio2 smctune_avx2_kernel_rem_pio2
#include "sim/batch_kernel.hpp"

namespace smctune {

#if XSIMD_WITH_FMA3_AVX2 && !defined(SMCTUNE_WITHOUT_WIDTH_4)
static_assert(xsimd::batch<double, xsimd::fma3<xsimd::avx2>>::size == 4);

void simulate_batch_avx2(const ScenarioBatch& batch, const ControllerSpec& controller, const PlantParams& model,
                          const SimulationOptions& options, std::span<SimulationResult> out) {
  batch_detail::simulate_batch_kernel<xsimd::fma3<xsimd::avx2>>(batch, controller, model, options, out);
}

#else
// Not compiled for this instruction set (another architecture): never selected.
void simulate_batch_avx2(const ScenarioBatch& batch, const ControllerSpec& controller, const PlantParams& model,
                          const SimulationOptions& options, std::span<SimulationResult> out) {
  (void)batch, (void)controller, (void)model, (void)options, (void)out;
}
#endif

}  // namespace smctune
