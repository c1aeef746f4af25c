#pragma once
// Helpers shared by the tests of study files and outputs: where a line is in a study
// text, the refusal check every parser test uses, and reading a file whole.
#include <string>

namespace smctune::test {

/// 1-based line of the first occurrence of `needle` in `text` (REQUIREs that it occurs).
int line_of(const std::string& text, const std::string& needle);

/// parse_study(text, "x.toml") must throw StudyError naming x.toml:<line of needle>:,
/// the key in quotes ('key') and the rule.
void expect_refused(const std::string& text, const std::string& key, const std::string& rule,
                    const std::string& needle);

/// The bytes of the file at `path` (empty when it cannot be read).
std::string slurp(const std::string& path);

}  // namespace smctune::test
