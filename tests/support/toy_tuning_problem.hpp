#pragma once
// The toy tuning problem of the tuner's tests: the paper's PDPRL controller table started
// at lambda1 = 0.6, gamma1 = 1.05, k = 2, with three free parameters (lambda1 in
// [0.5, 10], gamma1 in [1.05, 1.95], k in [0.1, 100] log), and an in-memory checkpoint.
#include <string>
#include <vector>

#include "study/study.hpp"
#include "tune/evaluation_checkpoint.hpp"
#include "tune/parameter_space.hpp"

namespace smctune::test {

inline const std::string kToyStudy = R"([study]
name = "toy"
[controller]
laws = ["pdprl"]
k = 2.0
k1 = 2.0
k2 = 6.0
eps1 = 5.0
eps2 = 5.0
lambda1 = 0.6
gamma1 = 1.05
)";

// Optimum of the toy costs lambda1 = 3, gamma1 = 1.6, k = 5: in unit-box coordinates
// (0.263, 0.611, 0.566).
inline const std::string kToySpace = R"([tune.free]
lambda1 = { lower = 0.5, upper = 10.0 }
gamma1 = { lower = 1.05, upper = 1.95 }
k = { lower = 0.1, upper = 100.0, log = true }
)";

struct ToyProblem {
  Study study;
  TuneSettings settings;
  ParameterSpace space;
};

/// The toy study with `tune_table` appended (a [tune] table, its free space, stages).
inline ToyProblem toy_problem(const std::string& tune_table) {
  Study study = parse_study(kToyStudy + tune_table, "toy.toml");
  TuneSettings settings = study.tune.value();
  ParameterSpace space = ParameterSpace::build(study.controller, study.fixed_time, settings);
  return {std::move(study), std::move(settings), std::move(space)};
}

/// An in-memory checkpoint: records appended, optionally replayed.
struct MemoryCheckpoint final : EvaluationCheckpoint {
  std::vector<EvaluationRecord> records, to_replay;
  const std::vector<EvaluationRecord>& replay() const override { return to_replay; }
  void append(const EvaluationRecord& r) override { records.push_back(r); }
  void sync() override {}
};

}  // namespace smctune::test
