// libFuzzer target: `--set name=value` assignments applied to a valid study, as
// `smctune <verb> STUDY --set ... --set ...` applies them.
//
// The input is a list of assignments separated by NUL bytes, as argv carries them (an
// argument cannot hold a NUL but can hold a newline). They are applied in order to a copy of
// studies/tune-pendulum.toml (which has [scenarios], [objective] and [tune] sections,
// so overrides meet every cross-key rule), then the study's scenario sets are resolved.
// Expected: the overridden study or a StudyError naming the --set. Anything else is a
// finding (fuzz_support.hpp); so is an accepted override that leaves a study
// validate_study() refuses.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "study_property.hpp"
#include "scenario/scenario_set.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"

namespace {

const smctune::Study& base_study() {
  static const smctune::Study study =
      smctune::load_study(std::string(SMCTUNE_SOURCE_DIR) + "/studies/tune-pendulum.toml");
  return study;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)base_study();  // a broken shipped study is a harness failure, not a finding
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> assignments;
  for (std::size_t pos = 0; pos <= input.size();) {
    const std::size_t end = std::min(input.find('\0', pos), input.size());
    assignments.emplace_back(input.substr(pos, end - pos));
    pos = end + 1;
  }
  if (!assignments.empty() && assignments.back().empty()) assignments.pop_back();
  smctune::Study study = base_study();
  try {
    smctune::apply_overrides(study, assignments);  // what the CLI does: all applied, then validated once
    for (const std::string& name : smctune::scenario_set_names(study)) (void)smctune::resolve_scenario_set(study, name);
  } catch (const smctune::StudyError&) {
    return 0;  // the documented refusal of a bad --set
  }
  smctune::fuzz::expect_valid(study, "a study with accepted overrides");
  return 0;
}
