// smctune.Study (docs/python.md): a study file loaded as `smctune <verb> STUDY --set ...`
// loads it, its settings as properties, and the two verbs that return numbers rather than
// folders: simulate (one closed-loop run per law; trajectories as numpy arrays) and
// evaluate (every objective over a scenario set; the numbers of `smctune evaluate
// --json`, bit for bit, at the same backend). Both run with the GIL released.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11_json/pybind11_json.hpp>
#include <tbb/task_arena.h>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "objectives/objective_catalog.hpp"
#include "python_bindings.hpp"
#include "report/evaluation_report.hpp"
#include "report/simulation_report.hpp"
#include "report/tune_report.hpp"
#include "sim/plant_registry.hpp"
#include "util/study_error.hpp"

namespace py = pybind11;

namespace smctune::python {

py::object to_python(const nlohmann::json& value) { return pyjson::from_json(value); }

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

namespace {

// The rule of --seed and --scenario-seed (cli/common_options.cpp), for the same refusal.
std::uint64_t checked_seed(std::int64_t seed, const char* key) {
  if (seed < 0)
    throw StudyError(std::string("key '") + key + "': rule an integer 0 <= seed <= 9223372036854775807, got '" +
                     std::to_string(seed) + "'");
  return static_cast<std::uint64_t>(seed);
}

LawKind checked_law(const std::string& name) {
  const std::optional<LawKind> law = parse_law_kind(name);
  if (!law) {
    std::string names;
    for (const std::string& n : law_kind_names()) names += (names.empty() ? "" : ", ") + n;
    throw StudyError("law '" + name + "': rule one of " + names);
  }
  return *law;
}

// The study's laws, or `laws` (validated as `--law` is: the continuity rule is then
// checked for that list).
Study with_laws(Study study, const std::optional<std::vector<std::string>>& laws) {
  if (!laws) return study;
  study.laws.clear();
  for (const std::string& l : *laws) study.laws.push_back(checked_law(l));
  validate_study(study);
  return study;
}

// A trajectory sample kept every `record_every` samples: None takes the study's
// trajectory_every, else every 10 ms as `smctune simulate --trajectory`; 0 keeps none.
int record_interval(const std::optional<int>& record_every, const Study& study, double Ts) {
  if (record_every) {
    if (*record_every < 0) throw py::value_error("record_every: rule an integer >= 0, got " + std::to_string(*record_every));
    return *record_every;
  }
  if (study.simulation.record_every > 0) return study.simulation.record_every;
  return std::max(1, static_cast<int>(std::lround(0.01 / Ts)));
}

// One numpy column per trajectory_csv column (and u_applied), units of docs/outputs.md.
py::dict trajectory_arrays(const std::vector<Sample>& trajectory) {
  const char* names[] = {"t", "x1", "x2", "x3", "x4", "u", "s1", "s2", "z", "d", "d_hat", "u_applied"};
  std::vector<std::vector<double>> columns(std::size(names), std::vector<double>(trajectory.size()));
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const Sample& s = trajectory[i];
    const double row[] = {s.t, s.x[0], s.x[1], s.x[2], s.x[3], s.u, s.s1, s.s2, s.z, s.d, s.d_hat, s.u_applied};
    for (std::size_t c = 0; c < std::size(names); ++c) columns[c][i] = row[c];
  }
  py::dict out;
  for (std::size_t c = 0; c < std::size(names); ++c) out[names[c]] = number_column(columns[c]);
  return out;
}

// Per scenario of an evaluation: status (str), failed (bool), t_end (s) and every
// objective (catalogue order, penalised when failed), as metrics.csv holds them.
py::dict per_scenario_arrays(const Evaluation& e) {
  const std::size_t n = e.scenarios.size();
  py::list status;
  std::vector<bool> failed(n);
  std::vector<double> t_end(n);
  std::vector<std::vector<double>> values(objective_count, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const ScenarioOutcome& s = e.scenarios[i];
    status.append(std::string(to_string(s.status)));
    failed[i] = s.failed;
    t_end[i] = s.t_end;
    for (std::size_t k = 0; k < objective_count; ++k) values[k][i] = s.values[k];
  }
  py::dict out;
  out["status"] = status;
  out["failed"] = flag_column(failed);
  out["t_end"] = number_column(t_end);
  const auto catalog = objective_catalog();
  for (std::size_t k = 0; k < objective_count; ++k) out[py::str(std::string(catalog[k].name))] = number_column(values[k]);
  return out;
}

// Runs `work` with the GIL released, inside an arena of `threads` TBB threads (0: every
// core), as `--threads` limits a command (never a change of the result).
template <class Work>
auto without_gil(int threads, Work&& work) {
  if (threads < 0) throw py::value_error("threads: rule an integer >= 0 (0: every core), got " + std::to_string(threads));
  py::gil_scoped_release release;
  if (threads == 0) return work();
  tbb::task_arena arena(threads);
  return arena.execute(work);
}

py::object simulate_study(const LoadedStudy& s, const std::optional<std::string>& law,
                          const std::optional<std::size_t>& scenario, const std::string& scenario_set,
                          const std::optional<int>& record_every) {
  const Study study = with_laws(s.study, law ? std::optional(std::vector{*law}) : std::nullopt);
  std::vector<ClosedLoopSpec> specs;
  std::optional<ScenarioSet> set;
  if (scenario) {
    // The run the evaluator makes of that scenario (evaluate/evaluator.cpp): its true
    // plant, x0, Ts, rig and disturbance, the controller on the study's nominal plant,
    // the [objective.metrics] settings.
    set = resolve_scenario_set(study, scenario_set);
    if (*scenario >= set->scenarios.size())
      throw py::index_error("scenario " + std::to_string(*scenario) + ": set '" + set->name + "' has " +
                            std::to_string(set->scenarios.size()) + " scenarios");
  } else if (!scenario_set.empty()) {
    throw py::value_error("scenario_set '" + scenario_set + "' without scenario=: name the scenario's index");
  }
  for (LawKind l : study.laws) {
    ClosedLoopSpec spec = study.closed_loop(l);
    if (set) {
      spec = scenario_closed_loop(spec, set->scenarios[*scenario]);
      spec.model = study.plant;
      spec.options.metrics = study.objective.metrics;
    }
    spec.options.record_every = record_interval(record_every, study, spec.options.Ts);
    specs.push_back(std::move(spec));
  }
  const std::vector<SimulationResult> results = without_gil(0, [&] {
    std::vector<SimulationResult> r;
    for (const ClosedLoopSpec& spec : specs) r.push_back(simulate(spec));
    return r;
  });
  py::list runs;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    py::dict run = to_python(simulation_to_json(specs[i], results[i]));
    if (set) {
      run["scenario_set"] = set->name;
      run["scenario"] = *scenario;
    }
    run["steps"] = results[i].steps;
    run["trajectory"] = trajectory_arrays(results[i].trajectory);
    runs.append(run);
  }
  if (law) return runs[0];
  return runs;
}

py::dict evaluate_study(const LoadedStudy& s, const std::string& scenario_set,
                        const std::optional<std::vector<std::string>>& laws, const std::string& backend, int batch_width,
                        int threads) {
  const Study study = with_laws(s.study, laws);
  if (backend != "batch" && backend != "scalar")
    throw py::value_error("backend: rule batch or scalar, got '" + backend + "'");
  if (batch_width != 0 && batch_width != 2 && batch_width != 4 && batch_width != 8 && batch_width != 16)
    throw py::value_error("batch_width: rule 0, 2, 4, 8 or 16, got " + std::to_string(batch_width));
  EvaluationInputs inputs = evaluation_inputs(study, scenario_set);
  inputs.backend = cli::backend_options(cli::BackendChoice{backend, batch_width});
  // As `smctune evaluate` (cli/evaluate_command.cpp): one Evaluator, each law's baseline.
  struct Run {
    std::unique_ptr<Evaluator> evaluator;
    std::vector<Evaluation> evaluations;
  };
  const Run run = without_gil(threads, [&] {
    Run r{std::make_unique<Evaluator>(inputs), {}};
    for (LawKind law : study.laws) r.evaluations.push_back(r.evaluator->evaluate_baseline(law));
    return r;
  });
  const Evaluator& evaluator = *run.evaluator;
  nlohmann::json document = {{"study", study.name},
                             {"seed", study.seed},
                             {"scenario_set", evaluator.scenario_set().name},
                             {"scenarios", evaluator.scenario_set().scenarios.size()},
                             {"simulator", cli::simulator_json(evaluator)}};
  py::dict out = to_python(document);
  py::list evaluations;
  for (const Evaluation& e : run.evaluations) {
    py::dict entry = to_python(evaluation_to_json(e, evaluator.cost(), evaluator.scenario_set()));
    entry["per_scenario"] = per_scenario_arrays(e);
    evaluations.append(entry);
  }
  out["evaluations"] = evaluations;
  return out;
}

py::dict scenario_set_summary(const LoadedStudy& s, const std::string& name) {
  const ScenarioSet set = resolve_scenario_set(s.study, name);
  py::dict out;
  out["name"] = set.name;
  out["factors"] = set.factors;
  out["scenarios"] = set.scenarios.size();
  return out;
}

}  // namespace

LoadedStudy load_study_as_cli(const std::string& path, const std::vector<std::string>& overrides,
                              std::optional<std::int64_t> seed, std::optional<std::int64_t> scenario_seed) {
  cli::CommonOptions options;
  options.study_path = path;
  options.overrides = overrides;
  if (seed) {
    options.seed = checked_seed(*seed, "tune.seed");
    options.seed_given = true;
  }
  if (scenario_seed) {
    options.scenario_seed = checked_seed(*scenario_seed, "scenarios.seed");
    options.scenario_seed_given = true;
  }
  return {cli::load_study_with_overrides(options), overrides};
}

namespace {

// The study's settings as read-only properties (docs/python.md "Study").
void bind_study_settings(StudyClass& study) {
  study.def_property_readonly("name", [](const LoadedStudy& s) { return s.study.name; })
      .def_property_readonly("description", [](const LoadedStudy& s) { return s.study.description; })
      .def_property_readonly("source", [](const LoadedStudy& s) { return s.study.source.string(); },
                             "the file it was read from")
      .def_property_readonly(
          "files",
          [](const LoadedStudy& s) {
            std::vector<std::string> files;
            for (const StudySourceFile& f : s.study.files) files.push_back(f.path.string());
            return files;
          },
          "the study file, then every study it extends")
      .def_property_readonly("overrides", [](const LoadedStudy& s) { return s.overrides; })
      .def_property_readonly("seed", [](const LoadedStudy& s) { return s.study.seed; }, "the problem seed")
      .def_property_readonly("search_seed", [](const LoadedStudy& s) { return s.study.search_seed; },
                             "the optimisers' seed")
      .def_property_readonly(
          "laws",
          [](const LoadedStudy& s) {
            std::vector<std::string> laws;
            for (LawKind l : s.study.laws) laws.emplace_back(to_string(l));
            return laws;
          })
      .def_property_readonly("plant_type", [](const LoadedStudy& s) { return registered_plant(s.study.plant.type).name; })
      .def_property_readonly(
          "plant",
          [](const LoadedStudy& s) {
            py::dict out;
            const RegisteredPlant& plant = registered_plant(s.study.plant.type);
            for (std::size_t i = 0; i < plant.parameters.size(); ++i)
              out[py::str(std::string(plant.parameters[i].name))] = s.study.plant.values[i];
            return out;
          },
          "the nominal plant's parameters by name (units of docs/parameters.md)")
      .def_property_readonly(
          "x0", [](const LoadedStudy& s) { return std::vector<double>(s.study.x0.begin(), s.study.x0.end()); },
          "x(0): rad, rad/s, m, m/s (the plant type's units)")
      .def_property_readonly("Ts", [](const LoadedStudy& s) { return s.study.simulation.Ts; }, "sample period (s)")
      .def_property_readonly("substeps", [](const LoadedStudy& s) { return s.study.simulation.substeps; })
      .def_property_readonly("horizon", [](const LoadedStudy& s) { return s.study.simulation.horizon; }, "s")
      .def_property_readonly(
          "gains", [](const LoadedStudy& s) { return to_python(controller_gains_json(s.study.controller)); },
          "the controller's gains by name, as tuned.json lists them")
      .def_property_readonly("scenario_sets", [](const LoadedStudy& s) { return scenario_set_names(s.study); })
      .def_property_readonly("default_scenario_set",
                             [](const LoadedStudy& s) { return s.study.scenarios.default_name; })
      .def_property_readonly("has_tune", [](const LoadedStudy& s) { return s.study.tune.has_value(); })
      .def_property_readonly("has_pareto", [](const LoadedStudy& s) { return s.study.pareto.has_value(); });
}

// The study's runs: a scenario set's summary, simulate, evaluate, and its repr.
void bind_study_runs(StudyClass& study) {
  study.def("scenario_set", &scenario_set_summary, py::arg("name") = "",
           "{name, factors, scenarios (count)} of a set of [scenarios.sets] ('' : the default)")
      .def("simulate", &simulate_study, py::arg("law") = py::none(), py::arg("scenario") = py::none(),
           py::arg("scenario_set") = "", py::arg("record_every") = py::none(),
           R"(One closed-loop run per law, as `smctune simulate` (the GIL released).

law: one of the laws (then one dict), or None: every law of the study (a list, the
  order and content of `smctune simulate --json`).
scenario, scenario_set: run scenario `scenario` of that set (default set: '') as the
  evaluator runs it (its plant, x0, Ts, rig, disturbance; the controller on the nominal
  plant; [objective.metrics]) instead of the study's own run.
record_every: keep every n-th sample in "trajectory"; None: the study's
  trajectory_every, else every 10 ms; 0: none.
Each run: law, observer, zdot, status, t_end, final_state, metrics (dict), steps, and
trajectory: numpy arrays t, x1..x4, u, s1, s2, z, d, d_hat, u_applied.)")
      .def("evaluate", &evaluate_study, py::arg("scenario_set") = "", py::arg("laws") = py::none(),
           py::arg("backend") = "batch", py::arg("batch_width") = 0, py::arg("threads") = 0,
           R"(Every objective over a scenario set, as `smctune evaluate` (the GIL released).

Returns {study, seed, scenario_set, scenarios, simulator, evaluations}: evaluations[i] is
the dict of `smctune evaluate --json`'s evaluations[i] (the same numbers at the same
backend) plus per_scenario: status (list), failed, t_end and every objective as numpy
arrays in scenario order (metrics.csv's rows). laws: restrict to these; backend
"batch" | "scalar"; batch_width 0 | 2 | 4 | 8; threads 0: every core (never changes a
number).)")
      .def("__repr__", [](const LoadedStudy& s) {
        return "<smctune.Study '" + s.study.name + "' from '" + s.study.source.string() + "'>";
      });
}

}  // namespace

StudyClass bind_study(py::module_& m) {
  StudyClass study(m, "Study", R"(A study file (docs/study-files.md), loaded and validated as
`smctune <verb> PATH --set ... --seed S --scenario-seed P` loads it.

Study(path, set=[], seed=None, scenario_seed=None): `set` holds "name=value" overrides
(docs/parameters.md), every one applied, then the study validated once; `seed` is the
search seed (--seed), `scenario_seed` the problem seed (--scenario-seed). Raises
smctune.StudyError (file:line:col, key, rule, value) for refused input.)");
  study.def(py::init([](const std::string& path, const std::vector<std::string>& set, std::optional<std::int64_t> seed,
                       std::optional<std::int64_t> scenario_seed) {
             return std::make_shared<LoadedStudy>(load_study_as_cli(path, set, seed, scenario_seed));
           }),
           py::arg("path"), py::arg("set") = std::vector<std::string>{}, py::arg("seed") = py::none(),
           py::arg("scenario_seed") = py::none())
      .def(
          "with_overrides",
          [](const LoadedStudy& s, const std::vector<std::string>& set) {
            auto copy = std::make_shared<LoadedStudy>(s);
            apply_overrides(copy->study, set);
            copy->overrides.insert(copy->overrides.end(), set.begin(), set.end());
            return copy;
          },
          py::arg("set"),
          "a copy with these further overrides applied (then validated once); e.g. tuned gains: "
          "[f\"{k}={v!r}\" for k, v in tuned[\"gains\"].items()] (repr keeps every bit)");
  bind_study_settings(study);
  bind_study_runs(study);
  return study;
}

}  // namespace smctune::python
