// The evaluator allocates nothing per scenario: a whole evaluation of the 64-scenario
// robust set, on one thread, performs fewer heap allocations than it has scenarios
// (the result slots, the reduction columns and TBB's bookkeeping only). Counted by
// replacing the global operator new for this test executable (it forwards to malloc).
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include <tbb/global_control.h>

#include "evaluate/evaluator.hpp"
#include "study/study.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Every replaceable form of the (unaligned) global new and delete is replaced, so each
// pair allocates and frees through malloc/free: replacing only some of them mixes our
// free with another allocator's operator new (AddressSanitizer reports that as
// alloc-dealloc-mismatch, e.g. for Catch2's nothrow-allocated test invokers).
namespace {
void* counted_malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
}  // namespace

void* operator new(std::size_t size) {
  if (void* p = counted_malloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = counted_malloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_malloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_malloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace smctune;

TEST_CASE("an evaluation allocates nothing per scenario", "[evaluator][allocation]") {
  Study study = load_study(std::string(SMCTUNE_SOURCE_DIR) + "/studies/robust-pendulum.toml");
  apply_override(study, "horizon=1");
  const Evaluator evaluator(evaluation_inputs(study));
  const std::size_t n = evaluator.scenario_set().scenarios.size();
  REQUIRE(n >= 64);
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  (void)evaluator.evaluate(evaluator.baseline_controller(), LawKind::pdprl);  // warm-up
  const long before = g_allocations.load();
  const Evaluation e = evaluator.evaluate(evaluator.baseline_controller(), LawKind::pdprl);
  const long used = g_allocations.load() - before;
  INFO(used << " allocations for " << n << " scenarios");
  CHECK(used < static_cast<long>(n));
  CHECK(e.scenarios.size() == n);
}
