#include "cli/tuned_controller.hpp"

#include <sstream>
#include <vector>

#include "analysis/run_file_reading.hpp"
#include "analysis/run_folder.hpp"
#include "sim/controller_parameters.hpp"
#include "util/study_error.hpp"

namespace smctune::cli {

namespace fs = std::filesystem;

ControllerSpec tuned_gains(const Study& study, const fs::path& tuned_json, const std::vector<std::string>& then) {
  const nlohmann::json t = read_run_json(tuned_json);
  if (!t.contains("gains") || !t["gains"].is_object())
    throw StudyError(tuned_json.string() + ": key 'gains': rule an object of gains, got none");
  Study with = study;
  std::vector<std::string> assignments;
  for (const auto& [name, value] : t["gains"].items()) {
    if (!value.is_number()) throw StudyError(tuned_json.string() + ": key 'gains." + name + "': rule a number, got " + value.dump());
    if (!is_tunable_controller_parameter(name))
      throw StudyError(tuned_json.string() + ": key 'gains." + name + "': rule a controller parameter, got " + name);
    std::ostringstream os;
    os.precision(17);
    os << name << "=" << value.get<double>();
    assignments.push_back(os.str());
  }
  assignments.insert(assignments.end(), then.begin(), then.end());
  try {
    apply_overrides(with, assignments);
  } catch (const StudyError& e) {
    throw StudyError(tuned_json.string() + ": " + e.what());
  }
  return with.controller;
}

SelectedController select_controller(const CommonOptions& options, const std::string& law) {
  const fs::path path = options.study_path;
  fs::path tuned_json;
  if (fs::is_directory(path)) tuned_json = path / "tuned.json";
  else if (path.extension() == ".json") tuned_json = path;
  SelectedController s;
  std::optional<LawKind> tuned_law;
  if (!tuned_json.empty()) {
    if (!fs::exists(tuned_json)) throw StudyError(tuned_json.string() + ": rule a tuned.json written by `smctune tune`, got no such file");
    s.folder = tuned_json.parent_path().empty() ? fs::path(".") : tuned_json.parent_path();
    s.study = load_run_record(s.folder).study;
    apply_overrides(s.study, options.overrides);
    const nlohmann::json t = read_run_json(tuned_json);
    if (t.contains("law") && t["law"].is_string()) tuned_law = parse_law_kind(t["law"].get<std::string>());
    if (!tuned_law) throw StudyError(tuned_json.string() + ": key 'law': rule one of {fprl, dprl, pdprl}, got none");
    s.controller = tuned_gains(s.study, tuned_json, options.overrides);  // a --set of a gain wins
    s.gains_from = tuned_json.string();
  } else {
    s.study = load_study_with_overrides(options);
    s.folder = output_directory(options, s.study);
    s.controller = s.study.controller;
    s.gains_from = "the study " + options.study_path;
  }
  LawKind chosen = tuned_law.value_or(s.study.laws.empty() ? LawKind::pdprl : s.study.laws.front());
  if (!law.empty()) {
    const LawKind asked = *parse_law_kind(law);
    if (tuned_law && asked != *tuned_law)
      throw StudyError("--law: rule the law " + tuned_json.string() + " was tuned for (" + std::string(to_string(*tuned_law)) +
                       "), got " + law);
    chosen = asked;
  }
  s.controller.law = chosen;
  return s;
}

}  // namespace smctune::cli
