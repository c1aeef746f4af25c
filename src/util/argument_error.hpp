#pragma once
// The library's misuse error for numeric arguments: throws
// std::invalid_argument with "key: expected <rule>, got <value>" (17 significant digits).
#include <string>

namespace smctune {

[[noreturn]] void throw_invalid_argument(const std::string& key, const std::string& expected, double got);

}  // namespace smctune
