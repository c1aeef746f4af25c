#include "support/study_text.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "study/study.hpp"
#include "util/study_error.hpp"

namespace smctune::test {

using Catch::Matchers::Contains;

int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  REQUIRE(pos != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

void expect_refused(const std::string& text, const std::string& key, const std::string& rule,
                    const std::string& needle) {
  try {
    parse_study(text, "x.toml");
    FAIL("accepted: " << text);
  } catch (const StudyError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK_THAT(message, Contains("x.toml:" + std::to_string(line_of(text, needle)) + ":"));
    CHECK_THAT(message, Contains("'" + key + "'"));
    CHECK_THAT(message, Contains(rule));
  }
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace smctune::test
