#pragma once
// Whole generations of a pagmo algorithm evaluated together, with the sequential
// algorithm's results bit for bit.
//
// pagmo 2.18's cmaes, xnes, sade, pso and moead take no batch fitness evaluator: they
// ask for one point at a time. But cmaes, xnes, sade (with jDE adaptation,
// variant_adptv = 1, as the tuner builds it) and nsga2 draw a generation's points from
// their own random stream and the previous generation alone, so once the first point of
// a generation is asked for, the rest of the generation's requests do not depend on its
// answers. (nsga2 alone has pagmo's set_bfe; it goes the same way as the others here, so
// that every population method shares one path.) GenerationReplay uses that without changing pagmo:
//
//   1. it runs the `procedure` (build the population, evolve it) from its start; every
//      fitness call k is answered from the committed answers when k has one;
//   2. at the first call without one it starts *gathering*: it records the point and
//      answers a placeholder, and keeps recording the following calls until `limit(k)`
//      points are gathered (the rest of the generation, at most what the caller's budget
//      allows), then throws out of pagmo;
//   3. `prefetch` evaluates the gathered points together (threads, SIMD lanes: the
//      caller's business; results kept by the caller);
//   4. it runs the procedure again from its start (same seeds: the same requests), and
//      every request that reaches a prefetched point goes to `commit`, in call order, as
//      the sequential run would have made it.
//
// Only committed answers ever reach the algorithm past step 2's generation, so the run
// is the sequential one whatever was gathered: a speculation that does not hold (a point
// the next run does not ask for, as in pso, whose particles move one after another)
// costs its evaluation and nothing else. `limit(k) <= 1` commits call k at once (no
// speculation: pso after its first population, a resumed run's logged calls, a budget
// that is spent).
//
// Cost: run r replays r generations of the algorithm's own arithmetic (no simulation):
// quadratic in the number of generations, microseconds per generation for the
// populations used here.
//
// Failure behaviour: whatever `commit` or `prefetch` throws leaves run() unchanged; a
// replay that asks for a different point where an answer is committed (a procedure that
// is not deterministic) throws std::logic_error.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <set>
#include <utility>
#include <vector>

#include <pagmo/types.hpp>

namespace smctune {

class GenerationReplay {
 public:
  /// The sequential evaluation of call k's point y: its side effects (log, caps,
  /// progress) happen here, once, in call order; returns pagmo's fitness vector.
  using Commit = std::function<pagmo::vector_double(const pagmo::vector_double& y)>;
  /// Evaluates the gathered points (their results to be used by later commits).
  using Prefetch = std::function<void(const std::vector<pagmo::vector_double>& points)>;
  /// How many points may be gathered from call k (k = the number of calls committed).
  using Limit = std::function<std::size_t(std::size_t k)>;

  GenerationReplay(std::size_t objectives, Commit commit, Prefetch prefetch, Limit limit);

  /// pagmo's fitness for the current call (the UDP's fitness() forwards here).
  pagmo::vector_double fitness(const pagmo::vector_double& y);

  /// Runs `procedure` until it completes with every call committed.
  void run(const std::function<void()>& procedure);

  /// Points evaluated by prefetch that no commit used (speculation that did not hold).
  std::size_t unused_prefetches() const { return unused_.size(); }
  std::size_t prefetched() const { return prefetched_; }
  std::size_t replays() const { return replays_; }

  /// A point's identity: its coordinates' bits.
  using Key = std::vector<std::uint64_t>;
  static Key key_of(const std::vector<double>& y);

 private:
  pagmo::vector_double commit(const pagmo::vector_double& y);

  std::size_t objectives_;
  Commit commit_;
  Prefetch prefetch_;
  Limit limit_;
  std::vector<std::pair<Key, pagmo::vector_double>> committed_;  // call k's point and answer
  std::set<Key> ready_;                                          // prefetched (kept: a point may be asked for again)
  std::set<Key> unused_;                                         // prefetched, never committed
  std::vector<pagmo::vector_double> gathering_;
  std::size_t gather_limit_ = 0;
  std::size_t calls_ = 0;  // calls of the current run of the procedure
  std::size_t prefetched_ = 0;
  std::size_t replays_ = 0;
};

}  // namespace smctune
