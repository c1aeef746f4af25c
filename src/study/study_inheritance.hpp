#pragma once
// Study inheritance (docs/study-inheritance.md): a study file may say
//
//   [study]
//   extends = "paper-pendulum.toml"   # a path relative to the file that says it
//
// and then holds every section of that base study, with its own keys on top:
//
//   - two standard tables ([section], [section.sub], dotted keys) merge key by key,
//     recursively: a key of the derived file replaces the base's, other keys stay;
//   - anything else is a value and replaces the base's whole: numbers, strings, arrays
//     (also arrays of tables such as [[disturbance]], [[tune.stage]],
//     [[scenarios.sets.<name>]]) and inline tables { ... };
//   - keys that exclude each other replace each other: [initial] x1 / x1_deg and
//     [controller] law / laws (a derived `x1 = 0.5` drops the base's `x1_deg`);
//   - [study] name, description and extends describe one file and are never inherited
//     (a study without `name` is named after its own file); seed is inherited.
//
// Chains are allowed (a extends b extends c). Refused, with file:line:column, the key
// 'study.extends', the rule and the value: a value that is not a string, a base that
// cannot be read, a cycle. Every file is parsed with its own path, so every node of
// the merged table keeps source().path of the file it was written in and a refusal of
// a key names that file.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "study/study_source_file.hpp"

namespace smctune {

struct ResolvedStudyDocument {
  toml::table document;                // merged; `[study] extends` removed
  std::vector<StudySourceFile> files;  // the study first, then its base, the base's base ...
};

/// Parses `text` (read from `origin`) and every study it extends, and merges them as
/// the header says. Throws StudyError.
ResolvedStudyDocument resolve_study_document(std::string_view text, const std::string& origin);

/// Merges `derived` into `base` by the rules of the header, moving the derived nodes
/// (their source regions survive the move; a copy would drop them).
void merge_study_tables(toml::table& base, toml::table&& derived);

}  // namespace smctune
