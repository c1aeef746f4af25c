#include "scenario/scenario_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>

#include "study/section_input.hpp"
#include "study/study.hpp"

namespace smctune {
namespace {

using namespace section_input;

constexpr std::size_t max_scenarios = 1'000'000;

// --- deterministic random streams -------------------------------------------------

std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// A seed from three integers (order matters); SplitMix64 finalisers between them.
std::uint64_t stream_seed(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return splitmix64(splitmix64(splitmix64(a) ^ b) ^ c);
}

std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : s) h = (h ^ ch) * 0x100000001b3ULL;
  return h;
}

struct Stream {
  std::uint64_t state;
  double uniform() {  // [0, 1)
    state += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
};

// --- the typed view of [scenarios] -------------------------------------------------

enum class FactorKey { x1_deg, x1, x2, x3, x4, g, L, m1, m2, Ts, disturbance, disturbance_scale };

struct FactorInfo {
  std::string_view name;
  FactorKey key;
  bool relative_allowed;
};

constexpr FactorInfo kFactors[] = {
    {"x1_deg", FactorKey::x1_deg, false}, {"x1", FactorKey::x1, false},
    {"x2", FactorKey::x2, false},         {"x3", FactorKey::x3, false},
    {"x4", FactorKey::x4, false},         {"g", FactorKey::g, true},
    {"L", FactorKey::L, true},            {"m1", FactorKey::m1, true},
    {"m2", FactorKey::m2, true},          {"Ts", FactorKey::Ts, true},
    {"disturbance", FactorKey::disturbance, false}, {"disturbance_scale", FactorKey::disturbance_scale, false},
};

std::string known_factors() {
  std::string s = "one of {";
  for (std::size_t i = 0; i < std::size(kFactors); ++i) s += (i ? ", " : "") + std::string(kFactors[i].name);
  return s + ", samples, seed}";
}

const FactorInfo* find_factor(std::string_view name) {
  for (const auto& f : kFactors)
    if (f.name == name) return &f;
  return nullptr;
}

// Domain of each numeric factor: returns the rule text when v breaks it.
std::optional<std::string> domain_problem(FactorKey key, double v) {
  switch (key) {
    case FactorKey::x1_deg:
      if (!(v > -90.0 && v < 90.0)) return "-90 < x1_deg < 90";
      break;
    case FactorKey::x1:
      if (!(v > -std::numbers::pi / 2 && v < std::numbers::pi / 2)) return "-pi/2 < x1 < pi/2";
      break;
    case FactorKey::x2:
    case FactorKey::x3:
    case FactorKey::x4:
      if (!std::isfinite(v)) return "finite";
      break;
    case FactorKey::g:
    case FactorKey::L:
    case FactorKey::m1:
    case FactorKey::m2:
    case FactorKey::Ts:
      if (!(v > 0.0) || !std::isfinite(v)) return "> 0";
      break;
    case FactorKey::disturbance_scale:
      if (!(v >= 0.0) || !std::isfinite(v)) return ">= 0";
      break;
    case FactorKey::disturbance: break;
  }
  return std::nullopt;
}

struct Factor {
  const FactorInfo* info = nullptr;
  std::string at;    // location of the factor's value
  std::string path;  // e.g. scenarios.sets.robust[2].m1
  // Deterministic axes: the values (numbers, or multipliers of the nominal when
  // relative, or profile names).
  std::vector<double> numbers;
  std::vector<std::string> names;
  bool relative = false;
  // Random axes: uniform in [lo, hi] (relative: multipliers), or a uniform choice of
  // numbers / names.
  enum class Draw { uniform, choice } draw = Draw::choice;
  double lo = 0.0, hi = 0.0;

  std::size_t length() const { return info->key == FactorKey::disturbance ? names.size() : numbers.size(); }
};

struct Axis {
  std::string at;
  std::string path;
  bool random = false;
  std::size_t samples = 0;
  std::optional<std::uint64_t> seed;
  std::vector<Factor> factors;
  std::size_t length = 0;
};

struct SetSpec {
  std::string name;
  std::string at;
  std::vector<Axis> axes;
};

struct ScenariosSpec {
  std::string origin;
  std::optional<std::string> default_name;
  std::string default_at;
  std::map<std::string, std::vector<DisturbanceTerm>> profiles;
  std::vector<SetSpec> sets;
};

// --- parsing -------------------------------------------------------------------------

DisturbanceTerm parse_term(const toml::node& node, const std::string& origin, const std::string& path) {
  const auto* t = node.as_table();
  if (!t) refuse(where(origin, node), path, "expected a table {type = ..., ...}", node_text(node));
  DisturbanceTerm term;
  term.seed = 0;  // 0: the study's seed (see resolve)
  const auto* type = t->get("type");
  if (!type) refuse(where(origin, node), path + ".type", "required: one of {constant, step, sine, noise}", "nothing");
  const std::string kind = require_string(*type, origin, path + ".type");
  if (kind == "constant") term.kind = DisturbanceTerm::Kind::constant;
  else if (kind == "step") term.kind = DisturbanceTerm::Kind::step;
  else if (kind == "sine") term.kind = DisturbanceTerm::Kind::sine;
  else if (kind == "noise") term.kind = DisturbanceTerm::Kind::noise;
  else refuse(where(origin, *type), path + ".type", "one of {constant, step, sine, noise}", node_text(*type));
  using K = DisturbanceTerm::Kind;
  for (const auto& [k, v] : *t) {
    const std::string key(k.str());
    const std::string full = path + "." + key;
    if (key == "type") continue;
    // (node: an init-capture, as clang 14 cannot capture a structured binding)
    const auto finite = [&, &node = v] {
      const double x = require_number(node, origin, full);
      if (!std::isfinite(x)) refuse(where(origin, node), full, key + " finite", node_text(node));
      return x;
    };
    if (key == "value" && (term.kind == K::constant || term.kind == K::step)) term.value = finite();
    else if (key == "t_step" && term.kind == K::step) term.t_step = finite();
    else if (key == "amplitude" && term.kind == K::sine) term.amplitude = finite();
    else if (key == "omega" && term.kind == K::sine) term.omega = finite();
    else if (key == "phase" && term.kind == K::sine) term.phase = finite();
    else if (key == "rms" && term.kind == K::noise) {
      term.rms = finite();
      if (term.rms < 0.0) refuse(where(origin, v), full, "rms >= 0", node_text(v));
    } else if (key == "omega_c" && term.kind == K::noise) {
      term.omega_c = finite();
      if (!(term.omega_c > 0.0)) refuse(where(origin, v), full, "omega_c > 0", node_text(v));
    } else if (key == "components" && term.kind == K::noise) {
      const auto c = require_integer(v, origin, full);
      if (c < 1 || c > 100000) refuse(where(origin, v), full, "1 <= components <= 100000", node_text(v));
      term.components = static_cast<int>(c);
    } else if (key == "seed" && term.kind == K::noise) {
      const auto c = require_integer(v, origin, full);
      if (c < 0) refuse(where(origin, v), full, "seed >= 0", node_text(v));
      term.seed = static_cast<std::uint64_t>(c);
    } else {
      refuse(where(origin, v), full, "unknown key for a " + to_string(term.kind) + " term", node_text(v));
    }
  }
  return term;
}

std::vector<double> grid_values(const toml::table& t, const toml::node& node, const std::string& origin,
                                const std::string& path) {
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (key != "from" && key != "to" && key != "step" && key != "count" && key != "exclude")
      refuse(where(origin, v), path + "." + key, "a grid takes {from, to, step | count, exclude}", node_text(v));
  }
  const auto* from_node = t.get("from");
  const auto* to_node = t.get("to");
  if (!from_node || !to_node)
    refuse(where(origin, node), path, "a grid needs from and to (and step or count)", node_text(node));
  const double from = require_number(*from_node, origin, path + ".from");
  const double to = require_number(*to_node, origin, path + ".to");
  if (!std::isfinite(from) || !std::isfinite(to) || to < from)
    refuse(where(origin, *to_node), path + ".to", "finite from <= to", number_text(from) + " .. " + number_text(to));
  const auto* step_node = t.get("step");
  const auto* count_node = t.get("count");
  if ((step_node != nullptr) == (count_node != nullptr))
    refuse(where(origin, node), path, "a grid needs exactly one of step, count", node_text(node));
  std::vector<double> values;
  if (step_node) {
    const double step = require_number(*step_node, origin, path + ".step");
    if (!(step > 0.0) || !std::isfinite(step)) refuse(where(origin, *step_node), path + ".step", "step > 0", node_text(*step_node));
    const double n = std::floor((to - from) / step + 1e-9);
    if (n + 1 > static_cast<double>(max_scenarios))
      refuse(where(origin, *step_node), path + ".step", "at most 1000000 grid points", node_text(*step_node));
    for (long k = 0; k <= static_cast<long>(n); ++k) values.push_back(from + static_cast<double>(k) * step);
  } else {
    const auto count = require_integer(*count_node, origin, path + ".count");
    if (count < 1 || count > static_cast<std::int64_t>(max_scenarios))
      refuse(where(origin, *count_node), path + ".count", "1 <= count <= 1000000 (empty grid)", node_text(*count_node));
    if (count == 1) values.push_back(from);
    for (std::int64_t k = 0; count > 1 && k < count; ++k)
      values.push_back(from + (to - from) * static_cast<double>(k) / static_cast<double>(count - 1));
  }
  if (const auto* ex = t.get("exclude")) {
    const auto* arr = ex->as_array();
    if (!arr) refuse(where(origin, *ex), path + ".exclude", "expected an array of numbers", node_text(*ex));
    for (const auto& e : *arr) {
      const double x = require_number(e, origin, path + ".exclude");
      std::erase_if(values, [&](double v) { return std::abs(v - x) <= 1e-9 * std::max(1.0, std::abs(x)); });
    }
  }
  if (values.empty()) refuse(where(origin, node), path, "non-empty grid (every point excluded)", node_text(node));
  return values;
}

// Deterministic factor value: list, grid or relative spread.
void parse_fixed_factor(Factor& f, const toml::node& node, const std::string& origin) {
  const bool names = f.info->key == FactorKey::disturbance;
  if (const auto* arr = node.as_array()) {
    if (arr->empty()) refuse(f.at, f.path, "non-empty list", "[]");
    for (const auto& e : *arr) {
      if (names) f.names.push_back(require_string(e, origin, f.path));
      else f.numbers.push_back(require_number(e, origin, f.path));
    }
  } else if (const auto* t = node.as_table(); t && !names) {
    if (const auto* rel = t->get("relative")) {
      if (!f.info->relative_allowed)
        refuse(where(origin, *rel), f.path + ".relative", "relative uncertainty only for g, L, m1, m2, Ts", node_text(*rel));
      for (const auto& [k, v] : *t)
        if (k.str() != "relative" && k.str() != "points")
          refuse(where(origin, v), f.path + "." + std::string(k.str()), "{relative = r, points = n}", node_text(v));
      const double r = require_number(*rel, origin, f.path + ".relative");
      if (!(r >= 0.0 && r < 1.0)) refuse(where(origin, *rel), f.path + ".relative", "0 <= relative < 1", node_text(*rel));
      std::int64_t points = 2;
      if (const auto* p = t->get("points")) {
        points = require_integer(*p, origin, f.path + ".points");
        if (points < 2 || points > 1001) refuse(where(origin, *p), f.path + ".points", "2 <= points <= 1001", node_text(*p));
      }
      f.relative = true;
      for (std::int64_t k = 0; k < points; ++k)
        f.numbers.push_back(1.0 + r * (-1.0 + 2.0 * static_cast<double>(k) / static_cast<double>(points - 1)));
      return;
    }
    f.numbers = grid_values(*t, node, origin, f.path);
  } else if (node.is_string() && names) {
    f.names.push_back(*node.value<std::string>());
  } else if (auto x = number_of(node); x && !names) {
    f.numbers.push_back(*x);
  } else {
    refuse(f.at, f.path, names ? "a profile name or a list of names" : "a number, a list, a grid or {relative = r}",
           node_text(node));
  }
  if (!f.relative)
    for (double v : f.numbers)
      if (auto broken = domain_problem(f.info->key, v)) refuse(f.at, f.path, f.path + " " + *broken, number_text(v));
}

void parse_random_factor(Factor& f, const toml::node& node, const std::string& origin) {
  const bool names = f.info->key == FactorKey::disturbance;
  if (const auto* arr = node.as_array()) {
    if (arr->empty()) refuse(f.at, f.path, "non-empty list", "[]");
    f.draw = Factor::Draw::choice;
    for (const auto& e : *arr) {
      if (names) f.names.push_back(require_string(e, origin, f.path));
      else f.numbers.push_back(require_number(e, origin, f.path));
    }
    for (double v : f.numbers)
      if (auto broken = domain_problem(f.info->key, v)) refuse(f.at, f.path, f.path + " " + *broken, number_text(v));
    return;
  }
  const auto* t = node.as_table();
  if (!t || names || t->size() != 1)
    refuse(f.at, f.path, "in a random axis: {uniform = [lo, hi]}, {relative = r} or a list to choose from",
           node_text(node));
  f.draw = Factor::Draw::uniform;
  if (const auto* u = t->get("uniform")) {
    const auto* arr = u->as_array();
    if (!arr || arr->size() != 2)
      refuse(where(origin, *u), f.path + ".uniform", "[lo, hi] with lo <= hi", node_text(*u));
    f.lo = require_number(*arr->get(0), origin, f.path + ".uniform");
    f.hi = require_number(*arr->get(1), origin, f.path + ".uniform");
    if (!(f.lo <= f.hi)) refuse(where(origin, *u), f.path + ".uniform", "lo <= hi", number_text(f.lo) + ", " + number_text(f.hi));
    for (double v : {f.lo, f.hi})
      if (auto broken = domain_problem(f.info->key, v)) refuse(where(origin, *u), f.path, f.path + " " + *broken, number_text(v));
  } else if (const auto* rel = t->get("relative")) {
    if (!f.info->relative_allowed)
      refuse(where(origin, *rel), f.path + ".relative", "relative uncertainty only for g, L, m1, m2, Ts", node_text(*rel));
    const double r = require_number(*rel, origin, f.path + ".relative");
    if (!(r >= 0.0 && r < 1.0)) refuse(where(origin, *rel), f.path + ".relative", "0 <= relative < 1", node_text(*rel));
    f.relative = true;
    f.lo = 1.0 - r;
    f.hi = 1.0 + r;
  } else {
    refuse(f.at, f.path, "in a random axis: {uniform = [lo, hi]}, {relative = r} or a list to choose from",
           node_text(node));
  }
}

Axis parse_axis(const toml::node& node, const std::string& origin, const std::string& path) {
  Axis axis;
  axis.at = where(origin, node);
  axis.path = path;
  const auto* t = node.as_table();
  if (!t) refuse(axis.at, path, "expected a table of factors ([[scenarios.sets.<name>]])", node_text(node));
  if (const auto* s = t->get("samples")) {
    const auto n = require_integer(*s, origin, path + ".samples");
    if (n < 1 || n > static_cast<std::int64_t>(max_scenarios))
      refuse(where(origin, *s), path + ".samples", "1 <= samples <= 1000000", node_text(*s));
    axis.random = true;
    axis.samples = static_cast<std::size_t>(n);
  }
  if (const auto* s = t->get("seed")) {
    if (!axis.random) refuse(where(origin, *s), path + ".seed", "seed only in a random axis (with samples)", node_text(*s));
    const auto seed = require_integer(*s, origin, path + ".seed");
    if (seed < 0) refuse(where(origin, *s), path + ".seed", "seed >= 0", node_text(*s));
    axis.seed = static_cast<std::uint64_t>(seed);
  }
  for (const auto& [k, v] : *t) {
    const std::string key(k.str());
    if (key == "samples" || key == "seed") continue;
    Factor f;
    f.info = find_factor(key);
    f.at = where(origin, v);
    f.path = path + "." + key;
    if (!f.info) refuse(f.at, f.path, "unknown factor: " + known_factors(), node_text(v));
    if (axis.random) parse_random_factor(f, v, origin);
    else parse_fixed_factor(f, v, origin);
    axis.factors.push_back(std::move(f));
  }
  if (axis.factors.empty()) refuse(axis.at, path, "an axis varies at least one factor", "an empty table");
  if (axis.random) {
    axis.length = axis.samples;
  } else {
    axis.length = axis.factors.front().length();
    for (const Factor& f : axis.factors)
      if (f.length() != axis.length)
        refuse(f.at, f.path, "factors of one axis are zipped: equal lengths (" + std::to_string(axis.length) + ")",
               std::to_string(f.length()) + " values");
  }
  return axis;
}

ScenariosSpec parse_scenarios(const toml::table& section, const std::string& origin) {
  ScenariosSpec spec;
  spec.origin = origin;
  for (const auto& [k, v] : section) {
    const std::string key(k.str());
    if (key == "default") {
      spec.default_name = require_string(v, origin, "scenarios.default");
      spec.default_at = where(origin, v);
    } else if (key == "disturbances") {
      const auto* t = v.as_table();
      if (!t) refuse(where(origin, v), "scenarios.disturbances", "expected a table of named profiles", node_text(v));
      for (const auto& [name, profile] : *t) {
        const std::string path = "scenarios.disturbances." + std::string(name.str());
        const auto* arr = profile.as_array();
        if (!arr) refuse(where(origin, profile), path, "expected an array of terms ([] for none)", node_text(profile));
        std::vector<DisturbanceTerm> terms;
        for (const auto& term : *arr) terms.push_back(parse_term(term, origin, path));
        if (name.str() == "study")
          refuse(where(origin, profile), path, "'study' is reserved for the [[disturbance]] list", "study");
        spec.profiles[std::string(name.str())] = std::move(terms);
      }
    } else if (key == "sets") {
      const auto* t = v.as_table();
      if (!t) refuse(where(origin, v), "scenarios.sets", "expected a table of sets ([[scenarios.sets.<name>]])", node_text(v));
      for (const auto& [name, axes] : *t) {
        SetSpec set;
        set.name = std::string(name.str());
        set.at = where(origin, axes);
        const std::string path = "scenarios.sets." + set.name;
        const auto* arr = axes.as_array();
        if (!arr) refuse(set.at, path, "expected an array of axes ([[" + path + "]])", node_text(axes));
        for (std::size_t i = 0; i < arr->size(); ++i)
          set.axes.push_back(parse_axis(*arr->get(i), origin, path + "[" + std::to_string(i) + "]"));
        // A factor may be varied by one axis only; x1 and x1_deg exclude each other.
        std::vector<std::string> seen;
        for (const Axis& a : set.axes)
          for (const Factor& f : a.factors) {
            std::string n(f.info->name);
            if (n == "x1_deg") n = "x1";
            if (std::find(seen.begin(), seen.end(), n) != seen.end())
              refuse(f.at, f.path, "each factor in one axis of a set only (x1 and x1_deg count as one)", node_text(v));
            seen.push_back(n);
          }
        double size = 1.0;
        for (const Axis& a : set.axes) size *= static_cast<double>(a.length);
        if (size > static_cast<double>(max_scenarios))
          refuse(set.at, path, "at most 1000000 scenarios per set", number_text(size));
        spec.sets.push_back(std::move(set));
      }
    } else {
      refuse(where(origin, v), "scenarios." + key, "known keys: default, disturbances, sets", node_text(v));
    }
  }
  // Profile names used by the sets must exist.
  for (const SetSpec& set : spec.sets)
    for (const Axis& a : set.axes)
      for (const Factor& f : a.factors)
        for (const std::string& n : f.names)
          if (n != "study" && !spec.profiles.contains(n)) {
            std::string known = "a profile of [scenarios.disturbances] or \"study\" (known:";
            for (const auto& [p, _] : spec.profiles) known += " " + p;
            refuse(f.at, f.path, known + ")", '"' + n + '"');
          }
  if (spec.default_name) {
    const bool found = std::any_of(spec.sets.begin(), spec.sets.end(),
                                   [&](const SetSpec& s) { return s.name == *spec.default_name; });
    if (!found) refuse(spec.default_at, "scenarios.default", "the name of a set in [scenarios.sets]", '"' + *spec.default_name + '"');
  }
  return spec;
}

ScenariosSpec spec_of(const Study& study) {
  const std::string origin = study.source.empty() ? std::string("study") : study.source.string();
  if (const auto* t = study.document["scenarios"].as_table()) return parse_scenarios(*t, origin);
  ScenariosSpec empty;
  empty.origin = origin;
  return empty;
}

// --- resolution ----------------------------------------------------------------------

double nominal_of(const Scenario& base, FactorKey key) {
  switch (key) {
    case FactorKey::g: return base.plant.g;
    case FactorKey::L: return base.plant.L;
    case FactorKey::m1: return base.plant.m1;
    case FactorKey::m2: return base.plant.m2;
    case FactorKey::Ts: return base.Ts;
    default: return 1.0;
  }
}

void set_number(Scenario& s, FactorKey key, double v) {
  switch (key) {
    case FactorKey::x1_deg: s.x0[0] = v * std::numbers::pi / 180.0; break;
    case FactorKey::x1: s.x0[0] = v; break;
    case FactorKey::x2: s.x0[1] = v; break;
    case FactorKey::x3: s.x0[2] = v; break;
    case FactorKey::x4: s.x0[3] = v; break;
    case FactorKey::g: s.plant.g = v; break;
    case FactorKey::L: s.plant.L = v; break;
    case FactorKey::m1: s.plant.m1 = v; break;
    case FactorKey::m2: s.plant.m2 = v; break;
    case FactorKey::Ts: s.Ts = v; break;
    case FactorKey::disturbance_scale: s.disturbance_scale = v; break;
    case FactorKey::disturbance: break;
  }
}

// Per-axis resolved values, one entry per position along the axis.
struct AxisValues {
  struct Assignment {
    FactorKey key;
    double number = 0.0;
    std::string name;
  };
  std::vector<std::vector<Assignment>> at;  // at[position][factor]
};

AxisValues resolve_axis(const Axis& axis, const Scenario& base, std::uint64_t seed, std::string_view set_name,
                        std::size_t axis_index) {
  AxisValues out;
  out.at.resize(axis.length);
  for (const Factor& f : axis.factors) {
    const double nominal = nominal_of(base, f.info->key);
    Stream stream{stream_seed(axis.seed.value_or(seed), fnv1a(set_name) + axis_index, fnv1a(f.info->name))};
    for (std::size_t j = 0; j < axis.length; ++j) {
      AxisValues::Assignment a{f.info->key, 0.0, {}};
      if (!axis.random) {
        if (f.info->key == FactorKey::disturbance) a.name = f.names[j];
        else a.number = f.relative ? nominal * f.numbers[j] : f.numbers[j];
      } else if (f.draw == Factor::Draw::uniform) {
        const double u = stream.uniform();
        const double v = f.lo + (f.hi - f.lo) * u;
        a.number = f.relative ? nominal * v : v;
      } else {
        const std::size_t n = f.info->key == FactorKey::disturbance ? f.names.size() : f.numbers.size();
        const std::size_t pick = std::min(n - 1, static_cast<std::size_t>(stream.uniform() * static_cast<double>(n)));
        if (f.info->key == FactorKey::disturbance) a.name = f.names[pick];
        else a.number = f.numbers[pick];
      }
      out.at[j].push_back(std::move(a));
    }
  }
  return out;
}

void finish_disturbance(Scenario& s, const ScenariosSpec& spec, const Study& study) {
  s.disturbance = s.disturbance_name == "study" ? study.disturbance : spec.profiles.at(s.disturbance_name);
  for (std::size_t k = 0; k < s.disturbance.size(); ++k) {
    DisturbanceTerm& term = s.disturbance[k];
    term.value *= s.disturbance_scale;
    term.amplitude *= s.disturbance_scale;
    term.rms *= s.disturbance_scale;
    if (term.kind == DisturbanceTerm::Kind::noise) {
      const std::uint64_t base_seed = (s.disturbance_name == "study" || term.seed != 0) ? term.seed : study.seed;
      term.seed = stream_seed(base_seed, s.id, k);
    }
  }
}

}  // namespace

ScenarioSet resolve_scenario_set(const Study& study, std::string_view name) {
  const ScenariosSpec spec = spec_of(study);
  Scenario base;
  base.plant = study.plant;
  base.x0 = study.x0;
  base.Ts = study.simulation.Ts;

  const SetSpec* chosen = nullptr;
  std::string wanted(name);
  if (wanted.empty() && spec.default_name) wanted = *spec.default_name;
  if (wanted.empty() && spec.sets.size() == 1) wanted = spec.sets.front().name;
  if (!wanted.empty() && wanted != "base") {
    for (const SetSpec& s : spec.sets)
      if (s.name == wanted) chosen = &s;
    if (!chosen) {
      std::string known = "a set of [scenarios.sets] or \"base\" (known:";
      for (const std::string& n : scenario_set_names(study)) known += " " + n;
      throw StudyError(spec.origin + ": key 'scenarios.sets': rule " + known + "), got \"" + wanted + "\"");
    }
  } else if (wanted.empty() && spec.sets.size() > 1) {
    throw StudyError(spec.origin + ": key 'scenarios.default': rule name the set to use when there are several, got nothing");
  }

  ScenarioSet out;
  out.name = chosen ? chosen->name : "base";
  if (!chosen) {
    base.id = 0;
    finish_disturbance(base, spec, study);
    out.scenarios.push_back(std::move(base));
    return out;
  }
  std::vector<AxisValues> axes;
  std::size_t total = 1;
  for (std::size_t a = 0; a < chosen->axes.size(); ++a) {
    axes.push_back(resolve_axis(chosen->axes[a], base, study.seed, chosen->name, a));
    total *= chosen->axes[a].length;
    for (const Factor& f : chosen->axes[a].factors) out.factors.emplace_back(f.info->name);
  }
  out.scenarios.reserve(total);
  for (std::size_t i = 0; i < total; ++i) {
    Scenario s = base;
    s.id = i;
    // Mixed-radix digits of i, the last axis fastest.
    std::size_t rest = i;
    std::vector<std::size_t> digit(axes.size());
    for (std::size_t a = axes.size(); a-- > 0;) {
      digit[a] = rest % chosen->axes[a].length;
      rest /= chosen->axes[a].length;
    }
    for (std::size_t a = 0; a < axes.size(); ++a)
      for (const auto& assignment : axes[a].at[digit[a]]) {
        if (assignment.key == FactorKey::disturbance) s.disturbance_name = assignment.name;
        else set_number(s, assignment.key, assignment.number);
      }
    if (s.Ts > study.simulation.horizon)
      throw StudyError(chosen->at + ": key 'scenarios.sets." + chosen->name + ".Ts': rule Ts <= horizon (" +
                       number_text(study.simulation.horizon) + " s), got " + number_text(s.Ts) + " in scenario " +
                       std::to_string(i));
    finish_disturbance(s, spec, study);
    out.scenarios.push_back(std::move(s));
  }
  return out;
}

std::vector<std::string> scenario_set_names(const Study& study) {
  std::vector<std::string> names;
  for (const SetSpec& s : spec_of(study).sets) names.push_back(s.name);
  return names;
}

std::string scenarios_csv(const ScenarioSet& set) {
  std::string out = "id,x1_deg,x1,x2,x3,x4,g,L,m1,m2,Ts,disturbance,disturbance_scale\n";
  char line[640];
  for (const Scenario& s : set.scenarios) {
    std::snprintf(line, sizeof line, "%zu,%.15g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s,%.17g\n", s.id,
                  s.x0[0] * 180.0 / std::numbers::pi, s.x0[0], s.x0[1], s.x0[2], s.x0[3], s.plant.g, s.plant.L,
                  s.plant.m1, s.plant.m2, s.Ts, s.disturbance_name.c_str(), s.disturbance_scale);
    out += line;
  }
  return out;
}

void validate_scenarios_section(const toml::table& section, const std::string& origin) {
  (void)parse_scenarios(section, origin);
}

}  // namespace smctune
