#pragma once
// The parts of the Python module `smctune` (docs/python.md). Each bind_* adds its classes
// and functions to the module; smctune_module.cpp calls them in this order. Shared here:
// the conversions every part uses.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "study/study.hpp"

namespace smctune::python {

/// A study as `smctune <verb> STUDY --set ... [--scenario-seed P] [--seed S]` loads it,
/// with the overrides it was loaded with (their order kept).
struct LoadedStudy {
  Study study;
  std::vector<std::string> overrides;
};

/// The Python class smctune.Study.
using StudyClass = pybind11::class_<LoadedStudy, std::shared_ptr<LoadedStudy>>;

StudyClass bind_study(pybind11::module_& m);                 // Study: load, overrides, properties, simulate, evaluate
void bind_cost(pybind11::module_& m, StudyClass& study);     // Study.cost -> CostFunction (a callable for optimisers)
void bind_cli_verbs(pybind11::module_& m);                   // tune, pareto, export, cli: the command line's verbs

/// cli::load_study_with_overrides of these arguments. `seed` and `scenario_seed` follow
/// the rule of --seed and --scenario-seed (an integer 0 <= S <= 2^63 - 1). Throws
/// StudyError (file:line:col, key, rule, value).
LoadedStudy load_study_as_cli(const std::string& path, const std::vector<std::string>& overrides,
                              std::optional<std::int64_t> seed, std::optional<std::int64_t> scenario_seed);

/// Whether numpy imports in this interpreter (asked once).
bool numpy_available();
/// A column of numbers: a 1-D numpy array of float64 (of bool) where numpy imports, else a
/// list of float (of bool). The same values either way.
pybind11::object number_column(const std::vector<double>& values);
pybind11::object flag_column(const std::vector<bool>& values);
/// The numbers of a 1-D sequence (a numpy array, list or tuple of numbers);
/// nothing for anything else.
std::optional<std::vector<double>> numbers_of(const pybind11::handle& sequence);

/// The Python value of a JSON document: dict, list, str, int, float, bool, None (every
/// double the same bits).
pybind11::object to_python(const nlohmann::json& value);

/// The document of a JSON file a verb wrote. Throws std::runtime_error when it cannot be
/// read or parsed.
nlohmann::json read_json_file(const std::string& path);

}  // namespace smctune::python
