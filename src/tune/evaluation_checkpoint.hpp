#pragma once
// The checkpoint a tuning run appends every cost evaluation to, and replays on resume.
// The tuner only sees this interface; the file behind it (results/<study>/
// evaluations.log, its format and its atomic appends) is report/evaluation_log.hpp.
//
// Replay contract: the k-th evaluation of a resumed run must request the k-th recorded
// point bit for bit (same seed and settings make NLopt repeat its path); it then takes
// the recorded cost and is neither re-simulated nor recorded again.
#include <vector>

namespace smctune {

struct EvaluationRecord {
  long index = 0;                  // 0-based, over the whole run
  int stage = 0;                   // 0-based index into [[tune.stage]]
  std::vector<double> decision;    // y in the unit box
  double cost = 0.0;               // as handed to NLopt (finite)
  std::vector<double> objectives;  // as the cost returned them (may be non-finite)
};

class EvaluationCheckpoint {
 public:
  virtual ~EvaluationCheckpoint() = default;
  /// Records to replay, in order (empty for a fresh run).
  virtual const std::vector<EvaluationRecord>& replay() const = 0;
  /// Appends one record; it must survive the process being killed right after.
  virtual void append(const EvaluationRecord& record) = 0;
  /// Makes every record appended so far durable (end of run).
  virtual void sync() = 0;
};

}  // namespace smctune
