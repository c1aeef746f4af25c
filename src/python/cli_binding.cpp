// The command line's verbs that write a run folder, called from Python (docs/python.md):
// smctune.tune, smctune.pareto and smctune.export run `smctune <verb> ...` in this
// process through run_cli (cli/run_cli.hpp), so they are the command line itself (same
// files, same bytes, same exit codes), and return the folder with its JSON document as a
// dict (export: its files); smctune.cli(args) runs any verb and returns its exit code.
//
// While a verb runs: the GIL is released; one verb at a time (run_cli keeps the command
// line for the provenance, and `tune` sets the SIGINT handler while it runs and puts
// Python's back after); stdout is the process's (what the verb prints appears there,
// flushed before returning); stderr is the process's too and is also kept, so that a
// refusal becomes a Python exception with the command line's message: exit code 2 raises
// smctune.StudyError, 1 RuntimeError, 130 (interrupted, partial result written)
// KeyboardInterrupt; 3 (`tune` met not every requirement, result written) returns.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <boost/iostreams/stream_buffer.hpp>
#include <boost/iostreams/tee.hpp>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "cli/commands.hpp"
#include "cli/run_cli.hpp"
#include "cli/tuned_controller.hpp"
#include "python_bindings.hpp"
#include "util/study_error.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace smctune::python {
namespace {

struct CliOutcome {
  int exit_code = 0;
  std::string errors;  // what the verb wrote to std::cerr
};

// std::cerr written to its own buffer and to `kept` while it lives.
class CerrTee {
 public:
  explicit CerrTee(std::ostringstream& kept)
      : original_(std::cerr.rdbuf()), device_(original_, kept), buffer_(device_, 0),
        previous_(std::cerr.rdbuf(&buffer_)) {}
  ~CerrTee() {
    std::cerr.flush();
    std::cerr.rdbuf(previous_);
  }
  CerrTee(const CerrTee&) = delete;
  CerrTee& operator=(const CerrTee&) = delete;

 private:
  std::ostream original_;
  boost::iostreams::tee_device<std::ostream, std::ostringstream> device_;
  boost::iostreams::stream_buffer<boost::iostreams::tee_device<std::ostream, std::ostringstream>> buffer_;
  std::streambuf* previous_;
};

// `smctune <args...>` in this process.
CliOutcome run_verb(const std::vector<std::string>& args) {
  static std::mutex one_at_a_time;
  py::module_ sys = py::module_::import("sys");
  for (const char* stream : {"stdout", "stderr"})  // Python's own output first
    if (!sys.attr(stream).is_none()) sys.attr(stream).attr("flush")();
  std::vector<std::string> words{"smctune"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  CliOutcome outcome;
  {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(one_at_a_time);
    std::ostringstream kept;
    {
      const CerrTee tee(kept);
      outcome.exit_code = run_cli(static_cast<int>(words.size()), argv.data());
    }
    std::cout.flush();
    std::fflush(stdout);
    outcome.errors = kept.str();
  }
  return outcome;
}

// The verb's message: its last "smctune: <kind>: " line without that prefix, else
// everything it wrote (CLI11's refusals of an argument).
std::string message_of(const CliOutcome& outcome) {
  const std::string& text = outcome.errors;
  std::size_t start = text.rfind("\nsmctune: ");
  start = start == std::string::npos ? (text.rfind("smctune: ", 0) == 0 ? 0 : std::string::npos) : start + 1;
  std::string message = start == std::string::npos ? text : text.substr(start);
  for (const char* prefix : {"smctune: refused: ", "smctune: error: ", "smctune: interrupted: ", "smctune: infeasible: "})
    if (message.rfind(prefix, 0) == 0) message.erase(0, std::string(prefix).size());
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  return message.empty() ? "exit code " + std::to_string(outcome.exit_code) : message;
}

// Exit codes 0 and 3 return; the others raise (see the top of this file).
void raise_on_failure(const CliOutcome& outcome) {
  switch (outcome.exit_code) {
    case 0:
    case 3:
      return;
    case 2:
      throw StudyError(message_of(outcome));
    case 130:
      PyErr_SetString(PyExc_KeyboardInterrupt, message_of(outcome).c_str());
      throw py::error_already_set();
    default:
      throw std::runtime_error(message_of(outcome));
  }
}

// The options of a verb that reads a study (cli.md "Options shared by the verbs").
struct StudyVerbArguments {
  std::vector<std::string> args;  // after the verb
  std::string out;                // the run folder (--out, else results/<study name>)
};

StudyVerbArguments study_verb_arguments(const std::string& study, const std::optional<std::string>& out,
                                        const std::vector<std::string>& set, std::optional<std::int64_t> seed,
                                        std::optional<std::int64_t> scenario_seed, int threads,
                                        const std::string& backend, int batch_width, bool resume,
                                        std::optional<int> repeats, bool report, bool quiet) {
  // Loaded here first: a refused study raises with its message before the verb runs,
  // and the default folder is the verb's (cli::output_directory).
  const LoadedStudy loaded = load_study_as_cli(study, set, seed, scenario_seed);
  cli::CommonOptions common;
  if (out) common.out_dir = *out;
  StudyVerbArguments a;
  a.out = cli::output_directory(common, loaded.study);
  a.args = {study, "--out", a.out, "--threads", std::to_string(threads), "--backend", backend, "--batch-width",
            std::to_string(batch_width)};
  for (const std::string& s : set) a.args.insert(a.args.end(), {"--set", s});
  if (seed) a.args.insert(a.args.end(), {"--seed", std::to_string(*seed)});
  if (scenario_seed) a.args.insert(a.args.end(), {"--scenario-seed", std::to_string(*scenario_seed)});
  if (repeats) a.args.insert(a.args.end(), {"--repeats", std::to_string(*repeats)});
  if (resume) a.args.push_back("--resume");
  if (!report) a.args.push_back("--no-report");
  if (quiet) a.args.push_back("--quiet");
  return a;
}

py::dict folder_result(const CliOutcome& outcome, const std::string& out) {
  py::dict result;
  result["exit_code"] = outcome.exit_code;
  result["out"] = fs::absolute(out).lexically_normal().string();
  const fs::path report = fs::path(out) / "report.md";
  result["report"] = fs::exists(report) ? py::object(py::str(fs::absolute(report).lexically_normal().string())) : py::none();
  return result;
}

py::dict tune(const std::string& study, const std::optional<std::string>& out, const std::vector<std::string>& set,
              std::optional<std::int64_t> seed, std::optional<std::int64_t> scenario_seed, int threads,
              const std::string& backend, int batch_width, bool resume, std::optional<int> repeats, bool report,
              bool quiet) {
  const StudyVerbArguments a = study_verb_arguments(study, out, set, seed, scenario_seed, threads, backend, batch_width,
                                                    resume, repeats, report, quiet);
  std::vector<std::string> args{"tune"};
  args.insert(args.end(), a.args.begin(), a.args.end());
  const CliOutcome outcome = run_verb(args);
  raise_on_failure(outcome);
  py::dict result = folder_result(outcome, a.out);
  result["tuned"] = to_python(read_json_file((fs::path(a.out) / "tuned.json").string()));
  return result;
}

py::dict pareto(const std::string& study, const std::optional<std::string>& out, const std::vector<std::string>& set,
                std::optional<std::int64_t> seed, std::optional<std::int64_t> scenario_seed, int threads,
                const std::string& backend, int batch_width, bool resume, std::optional<int> repeats, bool report,
                bool quiet) {
  const StudyVerbArguments a = study_verb_arguments(study, out, set, seed, scenario_seed, threads, backend, batch_width,
                                                    resume, repeats, report, quiet);
  std::vector<std::string> args{"pareto"};
  args.insert(args.end(), a.args.begin(), a.args.end());
  const CliOutcome outcome = run_verb(args);
  raise_on_failure(outcome);
  py::dict result = folder_result(outcome, a.out);
  result["pareto"] = to_python(read_json_file((fs::path(a.out) / "pareto.json").string()));
  result["front_csv"] = fs::absolute(fs::path(a.out) / "pareto.csv").lexically_normal().string();
  return result;
}

py::dict export_gains(const std::string& source, const std::optional<std::string>& out,
                      const std::optional<std::string>& law, const std::string& precision,
                      const std::vector<std::string>& set) {
  // Selected here first, as the verb selects it (cli/tuned_controller.hpp): a refused
  // input raises with its message before the verb runs, and the default folder is the
  // verb's (<run folder>/export).
  cli::CommonOptions common;
  common.study_path = source;
  common.overrides = set;
  const cli::SelectedController selected = cli::select_controller(common, law.value_or(""));
  const std::string folder = out ? *out : (selected.folder / "export").string();
  std::vector<std::string> args{"export", source, "--precision", precision, "--out", folder, "--quiet"};
  if (law) args.insert(args.end(), {"--law", *law});
  for (const std::string& s : set) args.insert(args.end(), {"--set", s});
  const CliOutcome outcome = run_verb(args);
  raise_on_failure(outcome);
  py::dict result;
  result["exit_code"] = outcome.exit_code;
  result["out"] = fs::absolute(folder).lexically_normal().string();
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), folder).string());
  std::sort(files.begin(), files.end());
  result["files"] = files;
  return result;
}

}  // namespace

void bind_cli_verbs(py::module_& m) {
  const char* folder_doc = R"(

study: the study file; out: the run folder (default results/<study name>, relative to the
working directory, as the command line); set: "name=value" overrides; seed: --seed;
scenario_seed: --scenario-seed; threads: 0 = every core; backend "batch" | "scalar";
batch_width 0 | 2 | 4 | 8 | 16; resume: --resume; repeats: --repeats R; report=False:
--no-report; quiet=False: progress on stderr. The verb's own printout goes to stdout.
Raises smctune.StudyError (exit code 2, the command line's message), RuntimeError (1),
KeyboardInterrupt (130, the partial result written).)";
  m.def("tune", &tune, py::arg("study"), py::arg("out") = py::none(), py::arg("set") = std::vector<std::string>{},
        py::arg("seed") = py::none(), py::arg("scenario_seed") = py::none(), py::arg("threads") = 0,
        py::arg("backend") = "batch", py::arg("batch_width") = 0, py::arg("resume") = false,
        py::arg("repeats") = py::none(), py::arg("report") = true, py::arg("quiet") = true,
        (std::string(R"(`smctune tune STUDY ...` (docs/cli.md): returns {exit_code (0, or 3: not every
requirement met), out (the folder), report (its report.md, or None), tuned (tuned.json as
a dict: gains, requirements, comparison, ...)}.)") + folder_doc).c_str());
  m.def("pareto", &pareto, py::arg("study"), py::arg("out") = py::none(), py::arg("set") = std::vector<std::string>{},
        py::arg("seed") = py::none(), py::arg("scenario_seed") = py::none(), py::arg("threads") = 0,
        py::arg("backend") = "batch", py::arg("batch_width") = 0, py::arg("resume") = false,
        py::arg("repeats") = py::none(), py::arg("report") = true, py::arg("quiet") = true,
        (std::string(R"(`smctune pareto STUDY ...` (docs/pareto.md): returns {exit_code, out, report,
pareto (pareto.json as a dict: laws[i].front, hypervolumes, verdict, ...), front_csv
(pareto.csv's path)}.)") + folder_doc).c_str());
  m.def("export", &export_gains, py::arg("source"), py::arg("out") = py::none(), py::arg("law") = py::none(),
        py::arg("precision") = "double", py::arg("set") = std::vector<std::string>{},
        R"(`smctune export SOURCE [--law L] [--out DIR] [--precision double|float] [--set ...]`
(docs/export.md): the discrete controller with the tuned gains of SOURCE (a tuned.json, a
tune run folder, or a study file: its own gains) as C99, smctune_controller.h and .c.
Returns {exit_code, out (default <run folder>/export), files (relative, sorted)}. Raises
as smctune.tune does.)");
  m.def(
      "cli",
      [](const std::vector<std::string>& args) { return run_verb(args).exit_code; }, py::arg("args"),
      R"(`smctune ARGS...` in this process (e.g. smctune.cli(["evaluate", "studies/paper-pendulum.toml"]));
returns the exit code (docs/outputs.md), raises nothing.)");
}

}  // namespace smctune::python
