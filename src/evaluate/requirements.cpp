#include "evaluate/requirements.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "objectives/objective_catalog.hpp"
#include "util/number_text.hpp"

namespace smctune {
namespace {

constexpr double kScaleFloor = 1e-12;

Validation check_limit(const std::optional<RequirementLimit>& limit, const std::string& key) {
  if (!limit) return std::nullopt;
  if (limit->relative_to_baseline) {
    if (!(limit->value > 0.0) || !std::isfinite(limit->value))
      return RuleViolation{key + ".baseline", "finite factor > 0", number_text(limit->value)};
  } else if (!std::isfinite(limit->value)) {
    return RuleViolation{key, "a finite number, \"baseline\" or { baseline = factor }", number_text(limit->value)};
  }
  return std::nullopt;
}

}  // namespace

std::string_view to_string(LimitSense sense) { return sense == LimitSense::at_most ? "max" : "min"; }

Validation Requirement::Validate() const {
  if (!find_objective(objective)) return RuleViolation{objective, "a known objective of the catalogue", '"' + objective + '"'};
  if (!max && !min) return RuleViolation{objective, "at least one of max, min", "neither"};
  if (aggregate.kind == AggregateKind::percentile && !(aggregate.parameter > 0.0 && aggregate.parameter <= 100.0))
    return RuleViolation{objective + ".q", "0 < q <= 100", number_text(aggregate.parameter)};
  if (aggregate.kind == AggregateKind::cvar && !(aggregate.parameter > 0.0 && aggregate.parameter < 1.0))
    return RuleViolation{objective + ".alpha", "0 < alpha < 1", number_text(aggregate.parameter)};
  if (auto v = check_limit(max, objective + ".max")) return v;
  if (auto v = check_limit(min, objective + ".min")) return v;
  if (max && min && !max->relative_to_baseline && !min->relative_to_baseline && !(min->value <= max->value))
    return RuleViolation{objective + ".min", "min <= max", number_text(min->value) + " > " + number_text(max->value)};
  if (max && min && max->relative_to_baseline && min->relative_to_baseline && !(min->value <= max->value))
    return RuleViolation{objective + ".min", "min factor <= max factor",
                         number_text(min->value) + " > " + number_text(max->value)};
  return std::nullopt;
}

bool RequirementsSpec::needs_baseline() const {
  for (const Requirement& r : requirements)
    if ((r.max && r.max->relative_to_baseline) || (r.min && r.min->relative_to_baseline)) return true;
  return false;
}

Validation RequirementsSpec::Validate() const {
  for (const Requirement& r : requirements)
    if (auto v = r.Validate()) return v;
  return std::nullopt;
}

namespace {

std::string short_text(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

}  // namespace

std::string ResolvedLimit::label() const {
  std::string s = std::string(objective_catalog()[objective].name) + " " + to_string(aggregate) + " " +
                  (sense == LimitSense::at_most ? "<= " : ">= ");
  if (!written.relative_to_baseline) return s + short_text(written.value);
  if (written.value == 1.0) return s + "baseline";
  return s + short_text(written.value) + " x baseline";
}

double requirement_aggregate(const Evaluation& e, std::size_t objective, const Aggregate& how) {
  std::vector<double> column(e.scenarios.size()), scratch;
  for (std::size_t i = 0; i < column.size(); ++i) column[i] = e.scenarios[i].values[objective];
  return aggregate(column, how, scratch);
}

std::vector<ResolvedLimit> resolve_requirements(const RequirementsSpec& spec, const Evaluation* baseline) {
  if (spec.needs_baseline() && !baseline)
    throw std::invalid_argument("resolve_requirements: baseline limits need the baseline evaluation");
  std::vector<ResolvedLimit> out;
  for (const Requirement& r : spec.requirements) {
    const std::size_t k = *find_objective(r.objective);
    for (LimitSense sense : {LimitSense::at_most, LimitSense::at_least}) {
      const std::optional<RequirementLimit>& written = sense == LimitSense::at_most ? r.max : r.min;
      if (!written) continue;
      ResolvedLimit l;
      l.objective = k;
      l.aggregate = r.aggregate;
      l.sense = sense;
      l.written = *written;
      l.limit = written->relative_to_baseline ? written->value * requirement_aggregate(*baseline, k, r.aggregate)
                                              : written->value;
      l.scale = std::abs(l.limit) >= kScaleFloor ? std::abs(l.limit) : 1.0;
      out.push_back(l);
    }
  }
  return out;
}

RequirementCheck check_requirements(const std::vector<ResolvedLimit>& limits, const Evaluation& evaluation) {
  RequirementCheck check;
  for (const ResolvedLimit& l : limits) {
    RequirementMargin m;
    m.limit = l;
    m.value = requirement_aggregate(evaluation, l.objective, l.aggregate);
    m.g = (l.sense == LimitSense::at_most ? m.value - l.limit : l.limit - m.value) / l.scale;
    if (!std::isfinite(m.g)) m.g = 1e12;  // values are capped, so only a defensive guard
    m.holds = m.g <= 0.0;
    check.feasible = check.feasible && m.holds;
    check.total_violation += std::max(0.0, m.g);
    check.margins.push_back(m);
  }
  return check;
}

}  // namespace smctune
