#pragma once
// Which simulator an Evaluator runs its scenarios on (docs/batch-backend.md).
#include <string_view>

namespace smctune {

/// `batch` advances W scenarios that share Ts and the plant type in lock-step on SIMD
/// lanes with the same per-lane maths as `scalar` but vector sin, cos, exp and log:
/// metrics agree with the scalar path's to the documented tolerance, statuses exactly in
/// the tested sets. Where no batch width is available (no SIMD support compiled in or run
/// by the CPU) `batch` falls back to `scalar`.
enum class EvaluatorBackend { scalar, batch };

std::string_view to_string(EvaluatorBackend backend);

struct BackendOptions {
  EvaluatorBackend backend = EvaluatorBackend::batch;
  // Lanes per batch: 0 = chosen when the Evaluator is built (the widest this CPU runs, or
  // every MPI rank runs: 16 with AVX-512 for a set of at least 32 scenarios per core,
  // threads times ranks, and 8 otherwise; 4 with AVX2, 2 with SSE2), or 16, 8, 4, 2.
  // Widths 16 and 8 give the same bits, and 4 too for the built-in plants.
  int batch_width = 0;
};

}  // namespace smctune
