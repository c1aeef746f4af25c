#include "analysis/run_review.hpp"

#include "util/study_error.hpp"

namespace smctune {
namespace {

RunReview review(const std::filesystem::path& dir) {
  RunReview r{load_run_record(dir), {}, {}, {}};
  r.verb = r.run.record["verb"].get<std::string>();
  if (r.verb == "tune") r.tune = review_tune_run(r.run, dir);
  else if (r.verb == "evaluate") r.evaluate = review_evaluate_run(r.run, dir);
  else if (r.verb != "fit" && r.verb != "pareto")
    throw StudyError((dir / "run.json").string() + ": corrupt: verb '" + r.verb + "' (tune, evaluate, fit or pareto)");
  return r;
}

}  // namespace

RunReview review_run_folder(const std::filesystem::path& dir) {
  try {
    return review(dir);
  } catch (const nlohmann::json::exception& e) {
    // A field of the folder's JSON of another type than its writer writes (a string
    // where a number goes, ...): a corrupt folder, refused like the others (exit 2).
    throw StudyError(dir.string() + ": corrupt run folder: a JSON field of the wrong type or shape (" + e.what() + ")");
  }
}

}  // namespace smctune
