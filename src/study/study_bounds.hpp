#pragma once
// Bounded input (docs/study-inheritance.md "Bounded input"): the limits a study file,
// the chain of bases it extends and a --set value must keep, each checked BEFORE the
// text reaches the TOML parser, whose recursion (and that of the tables it builds) a
// deep enough key would overflow. A refusal is a StudyError naming file:line:column,
// the key (as far as it was read), the rule and the value; exit code 2, nothing written.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace smctune {

/// Largest study file (the study and each base it extends), in bytes: 1 MiB, some 200
/// times the largest shipped study.
inline constexpr std::size_t max_study_file_bytes = std::size_t{1} << 20;

/// Deepest key path of a study: the parts of a table header ([a.b] has 2; [[a.b]] 3,
/// the array counts), plus the parts of a dotted key under it (x.y = 1 has 2), plus
/// those of the keys of every enclosing inline table, plus one per enclosing array. The
/// shipped studies reach 5 (`[scenarios.sets.robust]` `x1_deg = [...]`).
inline constexpr std::size_t max_study_nesting = 64;

/// Longest chain of study files: the study and the bases it extends, directly and
/// through each other (a extends b extends c is 3).
inline constexpr std::size_t max_extends_chain = 32;

/// Refuses (StudyError "<origin>:<line>:<col>: key '<key>': rule ..., got ...") a text
/// of more than max_study_file_bytes bytes or with a key path deeper than
/// max_study_nesting. Lexical: strings and comments are skipped, nothing is built, no
/// recursion. Text that is not valid TOML is left to the TOML parser's message unless it
/// is too deep.
void check_study_text_bounds(std::string_view text, const std::string& origin);

/// The same for the value of a `--set name=value` (`value_text` is "v = <value>"): a
/// refusal names `at` (the --set) instead of a line.
void check_override_value_bounds(std::string_view value_text, const std::string& at);

/// The study file `path` as read, refused by the rules of util/bounded_file.hpp with
/// max_study_file_bytes (StudyError "<path>: study file: rule <rule>, got <found>").
std::string read_study_file(const std::filesystem::path& path);

/// `text` as a refusal echoes it: whole up to `shown` characters, else its first `shown`,
/// "..." and its length ("... (100002 characters)"), so that no message repeats a huge
/// input.
std::string echoed_text(std::string_view text, std::size_t shown = 64);

/// Why `name` is not a study name, or nothing. A study name is one folder under
/// results/: 1 to 128 characters of [A-Za-z0-9_.-], not starting with '.' (so never
/// "." or "..", never hidden); hence no '/', no '\\', no space.
std::optional<std::string> study_name_violation(std::string_view name);

/// The rule study_name_violation() checks, as refusals print it.
inline constexpr const char* study_name_rule =
    "a study name: 1 to 128 characters of A-Z a-z 0-9 _ . -, not starting with '.'";

}  // namespace smctune
