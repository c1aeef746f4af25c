// libFuzzer target: the study-file parser, as `smctune <verb> STUDY` runs it.
//
// The input is a study file, study.toml, that may `extends = "paper-pendulum.toml"`
// (as the shipped studies do). Without a NUL byte the input is study.toml and the base
// beside it is the shipped studies/paper-pendulum.toml; with a NUL byte, the part before
// the first NUL is the base and the rest is study.toml (both fuzzed; a base may extend
// study.toml or itself: a cycle). Both are written into the scratch directory and
// study.toml is loaded with load_study() (TOML syntax, extends, every core and module
// section's rules, the cross-key rules), then every scenario set it defines is resolved
// (the sampling the evaluator does up front).
// Expected: a Study or a StudyError. Anything else is a finding (fuzz_support.hpp);
// so is an accepted study that validate_study() then refuses.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "study_property.hpp"
#include "scenario/scenario_set.hpp"
#include "study/study.hpp"
#include "study/study_error.hpp"

namespace {

const std::string& default_base() {
  static const std::string text = smctune::fuzz::source_file("studies/paper-pendulum.toml");
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string_view base = nul == std::string_view::npos ? std::string_view(default_base()) : input.substr(0, nul);
  const std::string_view derived = nul == std::string_view::npos ? input : input.substr(nul + 1);
  const auto& dir = smctune::fuzz::scratch_directory();
  smctune::fuzz::write_whole_file(dir / "paper-pendulum.toml", base);
  smctune::fuzz::write_whole_file(dir / "study.toml", derived);
  std::optional<smctune::Study> study;
  try {
    study = smctune::load_study(dir / "study.toml");
    for (const std::string& name : smctune::scenario_set_names(*study))
      (void)smctune::resolve_scenario_set(*study, name);
  } catch (const smctune::StudyError&) {
    return 0;  // the documented refusal of a bad study
  }
  smctune::fuzz::expect_valid(*study, "an accepted study");
  return 0;
}
