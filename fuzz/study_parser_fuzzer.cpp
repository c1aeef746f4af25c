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
// so is an accepted study that validate_study() then refuses, and so is a study.toml
// that the nesting pre-scan (study/study_bounds.hpp) lets through while the TOML parser
// builds a document deeper than 2 * max_study_nesting + 1 levels of tables and arrays
// (each key part counts one level for the scan, an array of tables two in the document):
// the pre-scan must bound what the parser recurses over.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "fuzz_support.hpp"
#include "study_property.hpp"
#include "scenario/scenario_set.hpp"
#include "study/study.hpp"
#include "study/study_bounds.hpp"
#include "util/study_error.hpp"

namespace {

const std::string& default_base() {
  static const std::string text = smctune::fuzz::source_file("studies/paper-pendulum.toml");
  return text;
}

// Levels of tables and arrays below `node` (recursion bounded by the parser's result,
// which the property bounds).
std::size_t depth_of(const toml::node& node) {
  std::size_t deepest = 0;
  if (const auto* t = node.as_table())
    for (auto&& [key, value] : *t) deepest = std::max(deepest, 1 + depth_of(value));
  if (const auto* a = node.as_array())
    for (auto&& value : *a) deepest = std::max(deepest, 1 + depth_of(value));
  return deepest;
}

void check_prescan_bounds_parser(std::string_view text) {
  try {
    smctune::check_study_text_bounds(text, "study.toml");
  } catch (const smctune::StudyError&) {
    return;  // refused before the parser
  }
  try {
    const toml::table document = toml::parse(text, std::string_view("study.toml"));
    if (depth_of(document) > 2 * smctune::max_study_nesting + 1) {
      std::fprintf(stderr, "study_parser fuzzer: property broken: the pre-scan let through a document %zu deep\n",
                   depth_of(document));
      std::abort();
    }
  } catch (const toml::parse_error&) {
  }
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
  check_prescan_bounds_parser(derived);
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
