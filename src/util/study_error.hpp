#pragma once
// A refused study file or --set flag: the message names where (file:line:column or
// "--set name=value"), the key, the rule broken and the value found, e.g.
//   studies/x.toml:14:1: key 'alpha1': rule 0 < alpha1 < 1, got 1.3
// Thrown by study/ while reading, and by the library modules for input they can only
// check once resolved (a scenario's Ts against the horizon, ...), with the location
// study/ recorded in the settings.
#include <stdexcept>
#include <string>

namespace smctune {

class StudyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace smctune
