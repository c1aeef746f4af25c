#pragma once
// A broken input rule as a settings struct's Validate() reports it: the key (dotted path
// inside its section, e.g. "free.k.lower"), the rule in words ("lower < upper") and the
// offending value as written. study/ adds file:line:column (or names the --set) when it
// turns this into a StudyError.
#include <optional>
#include <string>

namespace smctune {

struct RuleViolation {
  std::string key;
  std::string rule;
  std::string value;
};

using Validation = std::optional<RuleViolation>;

}  // namespace smctune
