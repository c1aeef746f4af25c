#pragma once
// studies/tune-pendulum.toml made small enough for end-to-end tests of the verbs that
// read a tune (cost, validate): the shipped study's requirements, rig and search space,
// on a 1 s horizon, a 2-scenario tuning and held-out set and 8 COBYLA evaluations.
// `extra`: TOML appended to the study (e.g. a [validate] section).
#include <string>

namespace smctune::test {

inline std::string short_tune_pendulum_study(const std::string& name, const std::string& extra = "") {
  return "[study]\nextends = \"" + std::string(SMCTUNE_SOURCE_DIR) + "/studies/tune-pendulum.toml\"\nname = \"" + name +
         "\"\n"
         "[simulation]\nhorizon = 1.0\n"
         "[tune]\nscenario_set = \"tiny\"\nheldout_set = \"tiny\"\n"
         "[[scenarios.sets.tiny]]\nx1_deg = [-45.0, 30.0]\ndisturbance = [\"none\", \"sine\"]\n"
         "[[tune.stage]]\nalgorithm = \"LN_COBYLA\"\nmax_evaluations = 8\ninitial_step = 0.1\n" +
         extra;
}

/// The same 1 s study with a held-out set apart from the tuning set ("tiny": -45 deg
/// undisturbed, 30 deg with the sine; "other": 20 deg with the sine, -35 deg undisturbed)
/// and the search `stage` (TOML of one or more [[tune.stage]]), then `extra`.
inline std::string two_set_tune_pendulum_study(const std::string& name, const std::string& stage,
                                               const std::string& extra = "") {
  return "[study]\nextends = \"" + std::string(SMCTUNE_SOURCE_DIR) + "/studies/tune-pendulum.toml\"\nname = \"" + name +
         "\"\n[simulation]\nhorizon = 1.0\n[tune]\nscenario_set = \"tiny\"\nheldout_set = \"other\"\n"
         "[[scenarios.sets.tiny]]\nx1_deg = [-45.0, 30.0]\ndisturbance = [\"none\", \"sine\"]\n"
         "[[scenarios.sets.other]]\nx1_deg = [20.0, -35.0]\ndisturbance = [\"sine\", \"none\"]\n" +
         stage + extra;
}

}  // namespace smctune::test
