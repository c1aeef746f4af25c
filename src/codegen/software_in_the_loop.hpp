#pragma once
// Software in the loop (docs/export.md): an externally built controller (the C code of
// `smctune export`, compiled by the user's compiler) run in the library's closed loop in
// place of the library's discrete controller, scenario by scenario, and compared with it
// sample by sample. Scalar backend, serial: the external controller is one instance.
#include <string>
#include <vector>

#include "scenario/scenario_set.hpp"
#include "sim/external_controller.hpp"

namespace smctune {

/// The exported C API (smctune_controller.h) as function pointers, with a state buffer
/// of state_bytes(): an ExternalController. measured: SMCTUNE_MEASURED (4: y = seen; 2:
/// y = (seen[0], seen[2]) the positions).
struct CControllerApi {
  void (*reset)(void* state, const double y0[4]) = nullptr;
  double (*step)(void* state, const double y[4]) = nullptr;
  unsigned (*state_bytes)() = nullptr;
  int measured = 4;
};

class CApiController final : public ExternalController {
 public:
  explicit CApiController(const CControllerApi& api);
  double command(long n, const PlantState<double>& seen) override;

 private:
  CControllerApi api_;
  std::vector<unsigned char> state_;  // the caller-owned state, sized by state_bytes()
};

/// One scenario: the library's discrete controller against the external one.
struct LoopComparison {
  std::size_t scenario = 0;
  bool identical = false;          // same status, every recorded sample's x and u bit for bit
  std::string library_status, external_status;
  long samples = 0;                // samples compared (both runs' common length; a sample where the
                                   // library's controller is singular stops the run unrecorded)
  double max_abs_du = 0.0;         // max_n |u_ext - u_lib| (units of u)
  double settling_library = 0.0, settling_external = 0.0;          // settling time of x1 (s)
  double chattering_library = 0.0, chattering_external = 0.0;      // chattering energy (u^2/s)
};

struct SoftwareInTheLoop {
  std::vector<LoopComparison> scenarios;
  std::size_t skipped_other_Ts = 0;  // scenarios whose Ts is not the controller's
  /// Every compared scenario identical, and at least one sample compared in all.
  bool all_identical() const;
  long samples() const;                       // samples compared, all scenarios
  std::size_t scenarios_without_samples() const;  // stopped (e.g. singular) before sample 0 was recorded
  double max_abs_du() const;
  double max_abs_settling_difference() const;     // s
  double max_relative_chattering_difference() const;  // |E_ext - E_lib| / E_lib
};

/// Runs every scenario of `set` whose Ts equals `Ts` twice around `base` (the study's
/// closed loop; its controller forced to the discrete implementation): with the library's
/// controller, and with a fresh CApiController(api) in its place.
SoftwareInTheLoop run_software_in_the_loop(const ClosedLoopSpec& base, const ScenarioSet& set, double Ts,
                                           const CControllerApi& api);

}  // namespace smctune
