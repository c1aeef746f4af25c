#pragma once
// The library's misuse error for numeric arguments: throws
// std::invalid_argument with "key: expected <rule>, got <value>" (17 significant digits).
#include <string>

#include "util/rule_violation.hpp"

namespace smctune {

[[noreturn]] void throw_invalid_argument(const std::string& key, const std::string& expected, double got);

/// The same for a struct's broken rule (its Validate()): "key: expected <rule>, got <value>".
[[noreturn]] void throw_invalid_argument(const RuleViolation& broken);

}  // namespace smctune
