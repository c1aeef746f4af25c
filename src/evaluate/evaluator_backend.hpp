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
  int batch_width = 0;  // lanes per batch: 0 = the widest this CPU runs (8 AVX-512, 4 AVX2, 2 SSE2)
};

}  // namespace smctune
