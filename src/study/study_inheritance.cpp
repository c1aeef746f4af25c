#include "study/study_inheritance.hpp"

#include <array>
#include <sstream>
#include <utility>

#include "study/section_input.hpp"
#include "study/study_bounds.hpp"
#include "util/study_error.hpp"
#include "util/bounded_file.hpp"

namespace smctune {
namespace {

using section_input::node_text;
using section_input::refuse;
using section_input::where;

// Keys of one section that say the same thing in two ways: a derived file that gives
// one of them replaces whichever the base gave.
struct ExclusiveKeys {
  std::string_view section;
  std::array<std::string_view, 2> keys;
};
constexpr std::array<ExclusiveKeys, 2> kExclusive = {{
    {"initial", {"x1", "x1_deg"}},
    {"controller", {"law", "laws"}},
}};

// [study] keys that describe one file and are not inherited.
constexpr std::array<std::string_view, 3> kPerFileStudyKeys = {"name", "description", "extends"};

bool is_standard_table(const toml::node* node) {
  const auto* t = node ? node->as_table() : nullptr;
  return t && !t->is_inline();
}

// `path`: the dotted path of the tables being merged ("" at the top, "initial", ...).
void merge_tables(toml::table& base, toml::table&& derived, const std::string& path) {
  // [plant]: a derived file that changes the type starts from that type's defaults, not
  // from the base's parameters (another type's, or names the new type does not have).
  if (path == "plant" && derived.contains("type")) {
    const auto type_of = [](const toml::table& t) {
      const auto* v = t.get("type");
      return v && v->value<std::string>() ? *v->value<std::string>() : std::string("cart_pendulum");
    };
    if (type_of(base) != type_of(derived)) base.clear();
  }
  for (const auto& group : kExclusive) {
    if (group.section != path) continue;
    const bool derived_gives = derived.contains(group.keys[0]) || derived.contains(group.keys[1]);
    if (derived_gives)
      for (const auto key : group.keys) base.erase(key);
  }
  for (auto&& [key, node] : derived) {
    toml::node* mine = base.get(key.str());
    if (is_standard_table(mine) && is_standard_table(&node)) {
      const std::string inner = path.empty() ? std::string(key.str()) : path + "." + std::string(key.str());
      merge_tables(*mine->as_table(), std::move(*node.as_table()), inner);
    } else {
      base.insert_or_assign(key, std::move(node));  // moves: the node keeps its source region
    }
  }
}

toml::table parse_file_text(std::string_view text, const std::string& origin) {
  check_study_text_bounds(text, origin);  // before the parser: its recursion is bounded by nothing else
  try {
    return toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << origin << ':' << e.source().begin.line << ':' << e.source().begin.column << ": TOML syntax: "
       << e.description();
    throw StudyError(os.str());
  }
}

std::filesystem::path identity_of(const std::filesystem::path& path) {
  std::error_code ec;
  auto canonical = std::filesystem::weakly_canonical(path, ec);
  return ec ? std::filesystem::absolute(path).lexically_normal() : canonical;
}

struct ChainLink {
  std::filesystem::path identity;  // canonical path: what a cycle compares
  std::string shown;               // the path as the messages print it
};

ResolvedStudyDocument resolve(std::string_view text, const std::string& origin, std::vector<ChainLink>& chain) {
  ResolvedStudyDocument out;
  out.document = parse_file_text(text, origin);
  out.files.push_back({origin, std::string(text)});
  toml::table* study = out.document["study"].as_table();
  const toml::node* extends = study ? study->get("extends") : nullptr;
  if (!extends) return out;

  const std::string at = where(origin, *extends);
  const auto value = extends->value_exact<std::string>();
  if (!value || value->empty())
    refuse(at, "study.extends", "a non-empty string: the base study's path, relative to this file", node_text(*extends));
  const std::filesystem::path base_path = (std::filesystem::path(origin).parent_path() / *value).lexically_normal();
  const std::filesystem::path identity = identity_of(base_path);
  for (std::size_t i = 0; i < chain.size(); ++i) {
    if (chain[i].identity != identity) continue;
    std::string cycle;
    for (std::size_t j = i; j < chain.size(); ++j) cycle += chain[j].shown + " -> ";
    refuse(at, "study.extends", "no cycle of extends (" + cycle + base_path.string() + ")", node_text(*extends));
  }
  if (chain.size() >= max_extends_chain)
    refuse(at, "study.extends",
           "a chain of at most " + std::to_string(max_extends_chain) + " study files (the study and the bases it extends)",
           node_text(*extends) + " (file " + std::to_string(chain.size() + 1) + " of the chain)");
  std::string bytes;
  try {
    bytes = read_regular_file(base_path, max_study_file_bytes);
  } catch (const FileReadError& e) {
    // Every failure is a refusal, never an empty base: missing, not a regular file (a
    // directory, a device, a FIFO), too large, a read error.
    refuse(at, "study.extends",
           "a readable study file (resolved relative to this file: " + echoed_text(base_path.string(), 256) + "; " +
               e.rule() + ", got " + e.found() + ")",
           node_text(*extends));
  }

  chain.push_back({identity, base_path.string()});
  ResolvedStudyDocument base = resolve(bytes, base_path.string(), chain);
  chain.pop_back();

  if (toml::table* base_study = base.document["study"].as_table())
    for (const auto key : kPerFileStudyKeys) base_study->erase(key);
  study->erase("extends");
  merge_study_tables(base.document, std::move(out.document));
  out.document = std::move(base.document);
  for (auto& f : base.files) out.files.push_back(std::move(f));
  return out;
}

}  // namespace

void merge_study_tables(toml::table& base, toml::table&& derived) { merge_tables(base, std::move(derived), ""); }

ResolvedStudyDocument resolve_study_document(std::string_view text, const std::string& origin) {
  std::vector<ChainLink> chain{{identity_of(origin), origin}};
  return resolve(text, origin, chain);
}

}  // namespace smctune
