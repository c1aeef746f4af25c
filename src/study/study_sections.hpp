#pragma once
// Registry of the study-file sections owned by modules other than the core parser
// ([reach], [fit], [scenarios], [objective], [tune], ...). load_study() calls the
// section's validate() so a bad key anywhere refuses the file before anything runs;
// the module reads its own typed view from Study::document when it needs it.
// To add a section: write `void validate_<name>_section(const toml::table&, const
// std::string& origin)` beside its module and list it in study_sections.cpp.
#include <span>
#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace smctune {

struct StudySectionParser {
  std::string_view name;
  void (*validate)(const toml::table& section, const std::string& origin);
};

std::span<const StudySectionParser> study_sections();
const StudySectionParser* find_study_section(std::string_view name);

}  // namespace smctune
