#include "control/controller_implementation.hpp"
#include "control/observer.hpp"
#include "control/zdot_mode.hpp"

namespace smctune {

std::string_view to_string(ZdotMode mode) { return mode == ZdotMode::exact ? "exact" : "neglect"; }

std::string_view to_string(ControllerImplementation implementation) {
  return implementation == ControllerImplementation::discrete ? "discrete" : "continuous";
}

std::string_view to_string(ObserverKind kind) {
  switch (kind) {
    case ObserverKind::none: return "none";
    case ObserverKind::standard: return "standard";
    case ObserverKind::printed: return "printed";
  }
  return "?";
}

}  // namespace smctune
