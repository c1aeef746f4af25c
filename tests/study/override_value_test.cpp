// `--set name=value` takes exactly one value: a value that carries more TOML after a
// newline (another key, a table) is refused naming the --set, where it used to be cut
// silently to its first line. Found reviewing the --set fuzz target's input format.
#include <catch2/catch.hpp>

#include <string>

#include "study/study.hpp"
#include "util/study_error.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

Study shipped() { return load_study(std::string(SMCTUNE_SOURCE_DIR) + "/studies/paper-pendulum.toml"); }

std::string refusal(const std::string& assignment) {
  Study study = shipped();
  try {
    apply_override(study, assignment);
  } catch (const StudyError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("set override: a value with more TOML after a newline is refused", "[study][set]") {
  CHECK_THAT(refusal("k=2\nk1=99"), Contains("--set k=2\nk1=99: key 'k': rule a single value (a number)"));
  CHECK_THAT(refusal("zdot=exact\"\nw=\"x"), Contains("key 'zdot'"));
  CHECK_THAT(refusal("gamma1=1.2\n[x]\ny=1"), Contains("key 'gamma1'"));
  // One value, with or without a comment, is still accepted, and lands.
  Study study = shipped();
  apply_override(study, "gamma1=1.3 # a comment");
  CHECK(study.controller.surfaces.gamma1 == 1.3);
  apply_override(study, "zdot=exact");
  CHECK(study.controller.zdot == ZdotMode::exact);
}
