// Study.cost() -> smctune.CostFunction (docs/python.md): the study's tuning problem as a
// Python callable for an external optimiser (scipy.optimize, Optuna, ...), answered by the
// function `smctune cost` answers with (tune/cost_point.hpp), so a point gets the same
// numbers as on `smctune cost`'s stdin. A call runs the [tune] law over the
// [tune].scenario_set with the GIL released; calls from several Python threads take turns
// (the tuning cost is called from one thread at a time, tune/tuning_cost.hpp).
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <tbb/task_arena.h>

#include "cli/commands.hpp"
#include "python_bindings.hpp"
#include "report/cost_output.hpp"
#include "report/tune_report.hpp"
#include "sim/controller_parameters.hpp"
#include "study/study_problems.hpp"
#include "tune/cost_point.hpp"
#include "util/study_error.hpp"

namespace py = pybind11;

namespace smctune::python {
namespace {

// Built in place and never moved: `cost` refers to `problem` and `limits`.
struct CostFunction {
  TuneProblem problem;
  std::vector<ResolvedLimit> limits;
  TuningCost cost;
  nlohmann::json header;                 // `smctune cost`'s stdout line 1
  bool return_phi = false;               // __call__ returns phi instead of J
  std::optional<tbb::task_arena> arena;  // threads > 0
  std::mutex turn;                       // one evaluation at a time

  CostFunction() = default;
  CostFunction(const CostFunction&) = delete;
  CostFunction& operator=(const CostFunction&) = delete;

  template <class Work>
  auto run(Work&& work) {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(turn);
    if (arena) return arena->execute(work);
    return work();
  }

  // A point of the unit box: a 1-D sequence of dimension() numbers in [0, 1], checked by
  // `smctune cost`'s rules (report/cost_input.hpp), or a dict of gains by name (see
  // decision_of_gains).
  std::vector<double> decision(const py::handle& point) const {
    if (py::isinstance<py::dict>(point)) return decision_of_gains(point.cast<py::dict>());
    std::optional<std::vector<double>> numbers = numbers_of(point);
    if (!numbers)
      throw StudyError("y: rule a 1-D sequence of " + std::to_string(problem.space.dimension()) +
                       " numbers in [0, 1] or a dict of gains");
    std::vector<double> y = std::move(*numbers);
    if (y.size() != problem.space.dimension())
      throw StudyError("y: " + std::to_string(y.size()) + " numbers, expected " +
                       std::to_string(problem.space.dimension()) + " (the dimension of the search space)");
    for (std::size_t i = 0; i < y.size(); ++i)
      if (!(std::isfinite(y[i]) && y[i] >= 0.0 && y[i] <= 1.0))
        throw StudyError("y[" + std::to_string(i) + "]: " + py::repr(py::float_(y[i])).cast<std::string>() +
                         " is outside the unit box [0, 1] of the search space");
    return y;
  }

  // Gains by name in natural units: applied onto the study's gains (the search's start),
  // then mapped into the unit box as `tune` maps its start point (ParameterSpace::decision:
  // each coordinate clamped into its bounds, eps1_share read as eps1 / (k + k1 + k2)); a
  // name that is a coordinate of the space (eps1_share too) then sets that coordinate
  // directly. Gains the space does not search are the [tune.fixed] or study values
  // whatever the dict says. A name that is neither is refused.
  std::vector<double> decision_of_gains(const py::dict& gains) const {
    ControllerSpec spec = problem.space.baseline();
    for (const auto& [key, value] : gains) {
      const std::string name = py::str(key);
      if (is_tunable_controller_parameter(name)) controller_parameter(spec, name) = value.cast<double>();
    }
    std::vector<double> y = problem.space.decision(spec);
    const auto& coordinates = problem.space.coordinates();
    for (const auto& [key, value] : gains) {
      const std::string name = py::str(key);
      bool known = is_tunable_controller_parameter(name);
      for (std::size_t i = 0; i < coordinates.size(); ++i)
        if (coordinates[i].name == name) {
          y[i] = coordinates[i].decision(value.cast<double>());
          known = true;
        }
      if (!known) throw StudyError("gain '" + name + "': rule a controller parameter or a coordinate of [tune.free]");
    }
    return y;
  }

  CostPoint point(const py::handle& y) {
    const std::vector<double> decision_vector = decision(y);
    return run([&] { return evaluate_cost_point(problem, limits, cost, decision_vector); });
  }
};

std::shared_ptr<CostFunction> make_cost(const LoadedStudy& s, const std::string& backend, int batch_width,
                                        int threads, const std::string& value) {
  if (backend != "batch" && backend != "scalar")
    throw py::value_error("backend: rule batch or scalar, got '" + backend + "'");
  if (batch_width != 0 && batch_width != 2 && batch_width != 4 && batch_width != 8 && batch_width != 16)
    throw py::value_error("batch_width: rule 0, 2, 4, 8 or 16, got " + std::to_string(batch_width));
  if (threads < 0) throw py::value_error("threads: rule an integer >= 0 (0: every core), got " + std::to_string(threads));
  if (value != "cost" && value != "phi") throw py::value_error("value: rule cost or phi, got '" + value + "'");
  auto f = std::make_shared<CostFunction>();
  f->return_phi = value == "phi";
  if (threads > 0) f->arena.emplace(threads);
  // As `smctune cost` (cli/cost_command.cpp): the problem (its evaluators run the
  // baseline here), its limits against the baseline, the cost; refusals before any point.
  f->run([&] {
    f->problem = tune_problem(s.study, cli::backend_options(cli::BackendChoice{backend, batch_width}));
    check_black_box_problem(f->problem, "smctune.Study.cost");
    f->limits = tuning_limits(f->problem);
    f->cost = tuning_cost(f->problem, f->limits);
    f->header = cost_problem_json(f->problem, f->cost);
    return 0;
  });
  return f;
}

}  // namespace

void bind_cost(py::module_& m, StudyClass& study) {
  py::class_<CostFunction, std::shared_ptr<CostFunction>>(m, "CostFunction", R"(The study's tuning problem as a callable
(Study.cost()), evaluated exactly as `tune` and `smctune cost` evaluate it.

f(y) -> float: J (or phi, with Study.cost(value="phi")) at y, a point of the unit box
[0, 1]^dimension (a sequence or numpy array) or a dict of gains by name.
f.evaluate(y) -> dict: cost, violation, feasible, phi, constraints (one `smctune cost`
answer). Properties: dimension, coordinates, baseline (the study's gains in the unit
box), law, scenario_set, scenarios, constraints, header (`smctune cost`'s first line).)")
      .def(
          "__call__",
          [](CostFunction& f, const py::handle& y) {
            const CostPoint p = f.point(y);
            return f.return_phi ? p.phi : p.cost;
          },
          py::arg("y"))
      .def(
          "evaluate", [](CostFunction& f, const py::handle& y) { return to_python(cost_point_json(f.point(y))); },
          py::arg("y"))
      .def(
          "decision",
          [](const CostFunction& f, const py::dict& gains) {
            return number_column(f.decision_of_gains(gains));
          },
          py::arg("gains"), "the unit-box point of a dict of gains (as f(gains) reads it)")
      .def(
          "values",
          [](const CostFunction& f, const py::handle& y) {
            const std::vector<double> values = f.problem.space.values(f.decision(y));
            py::dict out;
            for (std::size_t i = 0; i < values.size(); ++i) out[py::str(f.problem.space.coordinates()[i].name)] = values[i];
            return out;
          },
          py::arg("y"), "the searched values at y by coordinate name (natural units)")
      .def(
          "controller_gains",
          [](const CostFunction& f, const py::handle& y) {
            return to_python(controller_gains_json(f.problem.space.controller(f.decision(y))));
          },
          py::arg("y"), "every gain of the controller at y, as tuned.json's gains")
      .def_property_readonly("dimension", [](const CostFunction& f) { return f.problem.space.dimension(); })
      .def_property_readonly("coordinates", [](const CostFunction& f) { return to_python(f.header["coordinates"]); })
      .def_property_readonly("baseline",
                             [](const CostFunction& f) {
                               return number_column(f.header["baseline"].get<std::vector<double>>());
                             })
      .def_property_readonly("law", [](const CostFunction& f) { return f.header["law"].get<std::string>(); })
      .def_property_readonly("scenario_set",
                             [](const CostFunction& f) { return f.header["scenario_set"].get<std::string>(); })
      .def_property_readonly("scenarios", [](const CostFunction& f) { return f.header["scenarios"].get<std::size_t>(); })
      .def_property_readonly("constraints", [](const CostFunction& f) { return f.cost.constraint_names; })
      .def_property_readonly("header", [](const CostFunction& f) { return to_python(f.header); })
      .def("__repr__", [](const CostFunction& f) {
        return "<smctune.CostFunction " + f.header["law"].get<std::string>() + " over '" +
               f.header["scenario_set"].get<std::string>() + "' (" + std::to_string(f.problem.space.dimension()) +
               " dimensions)>";
      });

  // Study.cost, added to the class bind_study made.
  study.def("cost", &make_cost, py::arg("backend") = "batch", py::arg("batch_width") = 0, py::arg("threads") = 0,
            py::arg("value") = "cost",
            R"(The tuning problem ([tune] law, [tune].scenario_set, weighted cost, [requirements]
limits) as a smctune.CostFunction, as `smctune cost` builds it (the baseline runs here,
with the GIL released). value: what f(y) returns, "cost" (J) or "phi" (the
feasibility-first scalar tune minimises under requirements).)");
}

}  // namespace smctune::python
