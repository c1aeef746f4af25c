#pragma once
// Where a piece of text is in a fixture: the 1-based line of the first occurrence of
// `needle` (what a refusal's file:line must name). Fails the test when it is absent.
#include <algorithm>
#include <string>

#include <catch2/catch.hpp>

namespace smctune::test {

inline int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  REQUIRE(pos != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

}  // namespace smctune::test
