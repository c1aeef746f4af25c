#include "cli/commands.hpp"

#include <charconv>
#include <cstdint>
#include <sstream>

#include "study/study_bounds.hpp"
#include "util/study_error.hpp"

namespace smctune::cli {

CLI::Validator non_empty_out_dir() {
  return CLI::Validator(
      [](std::string& dir) { return dir.empty() ? std::string("rule a non-empty directory path, got ''") : std::string(); },
      "DIR");
}

void add_common_options(CLI::App& command, CommonOptions& o, bool study_required) {
  auto* study = command.add_option("study", o.study_path, "study file (studies/*.toml)");
  if (study_required) study->required();
  command.add_option("--set", o.overrides, "override a study value by its name (docs/parameters.md), e.g. --set gamma1=1.2")
      ->type_name("NAME=VALUE")
      ->take_all();
  command.add_flag("--json", o.json, "print exactly one JSON document on stdout");
  // --out '' is refused (exit 2), not taken as "no --out": the results go exactly where
  // --out says, or under results/ when it is not given.
  command.add_option("--out", o.out_dir, "output directory (default results/<study name>)")
      ->check(non_empty_out_dir());
  command.add_option("--threads", o.threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  // The rule of --seed, --scenario-seed, `--set seed=` and of [study], [scenarios] and
  // [tune] seed: a decimal integer 0 <= S <= 2^63 - 1 (TOML's integers), read as signed
  // so that -1 is refused, not wrapped to 2^64 - 1, and an out-of-range value refused,
  // not saturated.
  const auto seed_option = [&command](const char* name, const char* key, std::uint64_t& seed, bool& given,
                                      const char* help) {
    command
        .add_option_function<std::string>(
            name,
            [name, key, &seed, &given](const std::string& text) {
              std::int64_t s = 0;
              const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), s);
              if (text.empty() || error != std::errc() || end != text.data() + text.size() || s < 0)
                throw CLI::ValidationError(name, std::string("key '") + key +
                                                     "': rule an integer 0 <= seed <= 9223372036854775807, got '" +
                                                     text + "'");
              seed = static_cast<std::uint64_t>(s);
              given = true;
            },
            help)
        ->type_name("S");
  };
  seed_option("--seed", "tune.seed", o.seed, o.seed_given,
              "the search seed: optimisers and gain samples only; the scenarios, noise streams and the baseline's "
              "numbers stay (0 <= S <= 2^63 - 1)");
  seed_option("--scenario-seed", "scenarios.seed", o.scenario_seed, o.scenario_seed_given,
              "the problem seed: random scenario draws and every noise stream (0 <= S <= 2^63 - 1)");
  command.add_flag("--quiet", o.quiet, "no progress output");
}

Study load_study_with_overrides(const CommonOptions& o) {
  Study study = load_study(o.study_path);
  apply_overrides(study, o.overrides);  // all of them, then one validation
  if (o.scenario_seed_given) set_scenario_seed(study, o.scenario_seed);
  if (o.seed_given) set_search_seed(study, o.seed);
  return study;
}

// What makes two runs "the same run" for --resume: the study text (and its bases'), the overrides, the
// seed and the program version (not --threads, which never changes a result).
std::string run_fingerprint(const CommonOptions& o, const Study& study) {
  std::ostringstream text;
  // The study's bytes as read at load, then every base it extends.
  for (std::size_t i = 0; i < study.files.size(); ++i) {
    if (i > 0) text << "\n--extends " << study.files[i].path.string() << "\n";
    text << study.files[i].bytes;
  }
  text << "\n--\n";
  for (const auto& s : o.overrides) text << "--set " << s << "\n";
  // "seed" is the search seed; the problem seed only when it differs (so that a folder
  // of a study with one seed resumes across this split).
  text << "seed " << study.search_seed << "\n";
  if (study.seed != study.search_seed) text << "scenario_seed " << study.seed << "\n";
  text << "smctune " << SMCTUNE_VERSION << "\n";
  return text.str();
}

std::string run_fingerprint(const CommonOptions& o, const Study& study, const BackendChoice& backend) {
  return run_fingerprint(o, study) + "backend " + backend.name + " width " + std::to_string(backend.width) + "\n";
}

std::string output_directory(const CommonOptions& o, const Study& study) {
  if (!o.out_dir.empty()) return o.out_dir;
  // Study names are checked when the study is read (study/study_bounds.hpp); a Study
  // built in code is checked here, so results/<name> is always one folder of results/.
  if (auto broken = study_name_violation(study.name))
    throw StudyError(study.origin() + ": key 'study.name': rule " + *broken + ", got \"" + study.name + "\"");
  return "results/" + study.name;
}

void add_backend_option(CLI::App& command, BackendChoice& backend) {
  command
      .add_option("--backend", backend.name,
                  "simulator: batch (SIMD lanes, default; scalar where unavailable) or scalar")
      ->check(CLI::IsMember({"scalar", "batch"}))
      ->default_val("batch");
  command
      .add_option("--batch-width", backend.width,
                  "lanes per batch: 0 (default) the widest this CPU runs (on AVX-512 16 for a set of at least "
                  "32 scenarios per core, else 8), or 16 (two AVX-512 registers), 8 (AVX-512), 4 (AVX2), "
                  "2 (SSE2); 16 and 8 give the same bits, and 4 too for the built-in plants")
      ->check(CLI::IsMember({0, 2, 4, 8, 16}))
      ->default_val(0);
}

BackendOptions backend_options(const BackendChoice& backend) {
  BackendOptions o;
  o.backend = backend.name == "scalar" ? EvaluatorBackend::scalar : EvaluatorBackend::batch;
  o.batch_width = o.backend == EvaluatorBackend::batch ? backend.width : 0;
  return o;
}

}  // namespace smctune::cli
