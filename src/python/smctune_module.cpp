// The Python module `smctune` (docs/python.md): `import smctune`, then
//
//   study = smctune.Study("studies/paper-pendulum.toml", set=["gamma1=1.2"])
//   run = study.simulate("pdprl")            # dict; run["trajectory"]["x1"]: numpy array
//   ev = study.evaluate()                    # the numbers of `smctune evaluate --json`
//   f = study.cost()                         # f(y) -> J, as `smctune cost` answers
//   smctune.tune("studies/tune-pendulum.toml", out="/tmp/t")  # `smctune tune`, tuned.json as a dict
//
// Refused input raises smctune.StudyError (a ValueError) with the command line's message
// (file:line:col, key, rule, value); the GIL is released while anything simulates.
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "objectives/objective_catalog.hpp"
#include "python_bindings.hpp"
#include "sim/plant_registry.hpp"
#include "util/study_error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(smctune, m) {
  m.doc() = "smctune: tuning of decoupled terminal sliding-mode controllers (docs/python.md)";
  m.attr("__version__") = SMCTUNE_VERSION;
  // A refused study, override or argument: the message names file:line:column (or the
  // --set), the key, the rule and the value, as the command line prints it.
  py::register_exception<smctune::StudyError>(m, "StudyError", PyExc_ValueError);

  m.def("laws", &smctune::law_kind_names, "the reaching laws by name (fprl, dprl, pdprl)");
  m.def("plant_types", &smctune::plant_type_names, "the registered plant types ([plant] type)");
  m.def("overridable_parameters", &smctune::overridable_parameters,
        "the names `set=[\"name=value\"]` accepts (docs/parameters.md), in documentation order");
  m.def(
      "objectives",
      [] {
        py::list out;
        for (const smctune::ObjectiveInfo& o : smctune::objective_catalog()) {
          py::dict entry;
          entry["name"] = std::string(o.name);
          entry["unit"] = std::string(o.unit);
          entry["better"] = std::string(to_string(o.direction));
          entry["depends_on_Ts"] = o.depends_on_Ts;
          out.append(entry);
        }
        return out;
      },
      "the objective catalogue (docs/outputs.md): name, unit, better (lower | higher), depends_on_Ts");

  smctune::python::StudyClass study = smctune::python::bind_study(m);
  smctune::python::bind_cost(m, study);
  smctune::python::bind_cli_verbs(m);
}
