#include "analysis/paper_reproduction.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "analysis/run_file_reading.hpp"
#include "sim/controller_parameters.hpp"
#include "sim/rk4.hpp"
#include "study/study.hpp"

namespace smctune {
namespace {

// s(t) of s' = -R(s) on a fixed grid for the Fig. 4 figure (RK4, h = 1e-4 s; a plotting
// aid only: the reported times come from reaching_time_quadrature/_simulated).
ReachingCurves reaching_curves(const ReachingGains& gains, double s0, double t_end) {
  ReachingCurves curves{s0, {}};
  std::array<double, 3> s{s0, s0, s0};
  const double h = 1e-4;
  const long n = std::lround(t_end / h);
  for (long i = 0; i <= n; ++i) {
    if (i % 20 == 0) curves.samples.push_back({static_cast<double>(i) * h, s[0], s[1], s[2]});
    for (int l = 0; l < 3; ++l) {
      with_reaching_law(static_cast<LawKind>(l), gains, [&](const auto& law) {
        const auto f = [&](double, const std::array<double, 1>& y) { return std::array<double, 1>{-law.rate(y[0])}; };
        s[l] = rk4_step(f, static_cast<double>(i) * h, std::array<double, 1>{s[l]}, h)[0];
        if (std::abs(s[l]) < 1e-12 || s[l] * s0 < 0.0) s[l] = 0.0;  // reached: stays on the surface
      });
    }
  }
  return curves;
}

// Fig. 4 (Section 3.1): reaching times of s' = -R(s) from s0 = 1, 5, 50.
void reproduce_fig4(const Study& reaching, PaperReproduction& rep) {
  for (const auto& row : paper_fig4)
    for (std::size_t i = 0; i < paper_fig4_initial.size(); ++i) {
      const ReachingTimeReport r = reaching_time_report(row.law, reaching.controller.gains, paper_fig4_initial[i]);
      rep.measures.fig4_exact[std::string(to_string(row.law))][i] = r.exact;
      if (r.sup) rep.measures.fig4_sup[std::string(to_string(row.law))] = *r.sup;
      rep.fig4.push_back({row.times[i], r});
    }
  for (double s0 : paper_fig4_initial)
    rep.curves.push_back(reaching_curves(reaching.controller.gains, s0, s0 > 10 ? 1.5 : 0.8));
}

// Figs. 5-7 (Section 3.2.1): the closed loop without disturbance, every 10 ms recorded.
void reproduce_section_3_2_1(const Study& pendulum, PaperReproduction& rep) {
  Study run = pendulum;
  run.simulation.record_every = std::max(1, static_cast<int>(std::lround(0.01 / pendulum.simulation.Ts)));
  for (const auto& row : paper_section_3_2_1) {
    ClosedLoopCase c{row.law, row.pendulum, row.cart, run.closed_loop(row.law), {}};
    c.result = simulate(c.spec);
    rep.measures.closed_loop[std::string(to_string(row.law))] = c.result.metrics;
    rep.measures.x1_initial = c.spec.x0[0];
    rep.section_3_2_1.push_back(std::move(c));
  }
}

// Figs. 8-10 (Section 3.2.2): d = 0.2 sin t, standard against printed observer.
void reproduce_section_3_2_2(const Study& disturbed, PaperReproduction& rep) {
  for (ObserverKind kind : {ObserverKind::standard, ObserverKind::printed}) {
    for (LawKind law : disturbed.laws) {
      Study run = disturbed;
      run.controller.observer = kind;
      if (law == LawKind::pdprl) run.simulation.record_every = std::max(1, static_cast<int>(std::lround(0.01 / run.simulation.Ts)));
      ObserverCase c{kind, law, run.closed_loop(law), {}};
      c.result = simulate(c.spec);
      if (law == LawKind::pdprl) {
        (kind == ObserverKind::standard ? rep.observer_rms : rep.printed_observer_rms) = c.result.metrics.observer_rms_error;
        // RMS of d over the observer's window (t >= horizon / 2), from the recorded samples.
        const double from = run.simulation.observer_window_start >= 0.0 ? run.simulation.observer_window_start
                                                                         : run.simulation.horizon / 2.0;
        double sum = 0.0;
        std::size_t n = 0;
        for (const Sample& sample : c.result.trajectory)
          if (sample.t >= from) {
            sum += sample.d * sample.d;
            ++n;
          }
        if (kind == ObserverKind::standard && n > 0) rep.d_rms = std::sqrt(sum / static_cast<double>(n));
      }
      rep.section_3_2_2.push_back(std::move(c));
    }
  }
  rep.measures.observer_rms = rep.observer_rms;
  rep.measures.printed_observer_rms = rep.printed_observer_rms;
  rep.measures.d_rms = rep.d_rms;
}

// Why the PDPRL chatters more with the paper's gains: near s = 0 its rate is
// (eps1 + eps2)|s|^beta2 and continuity at |s| = 1 forces eps1 + eps2 = k + k1 + k2,
// against k2 |s|^r1 (+ a vanishing term) for the FPRL and the DPRL.
void chattering_cases(const Study& pendulum, PaperReproduction& rep) {
  const ReachingGains& g = pendulum.controller.gains;
  for (LawKind law : {LawKind::fprl, LawKind::dprl, LawKind::pdprl}) {
    ChatteringCase c{law, {}, law == LawKind::pdprl ? g.eps1 + g.eps2 : g.k2, 0.0};
    with_reaching_law(law, g, [&](const auto& l) { c.rate = {l.rate(1e-3), l.rate(1e-2), l.rate(1e-1)}; });
    const std::string name(to_string(law));
    if (rep.measures.closed_loop.contains(name)) c.chattering_tv = rep.measures.closed_loop.at(name).chattering_tv;
    rep.chattering.push_back(c);
  }
}

// gamma1, gamma2, p, phi_s identified on the six printed settling times
// (tune/settling_identification.hpp), then Section 3.2.1 re-run at the identified values.
void identify_surface_parameters(const Study& pendulum, const SettlingIdentificationSettings& settings,
                                 PaperReproduction& rep) {
  std::vector<SettlingCase> cases;
  for (const auto& row : paper_section_3_2_1)
    cases.push_back({std::string(to_string(row.law)), pendulum.closed_loop(row.law), row.pendulum, row.cart});
  SurfaceIdentification id{settings, identify_settling_parameters(cases, settings), {}, {}};
  Study identified = pendulum;
  for (const IdentifiedValue& v : id.result.values) {
    id.shipped.push_back(controller_parameter(pendulum.controller, v.name));
    controller_parameter(identified.controller, v.name) = v.value;
  }
  for (const auto& row : paper_section_3_2_1)
    id.loop[std::string(to_string(row.law))] = simulate(identified.closed_loop(row.law)).metrics;
  rep.measures.identified_loop = id.loop;
  rep.identification = std::move(id);
}

// The three laws tuned under the same budget and requirements (studies/compare-laws*.toml),
// read from <dir>/compare-laws-<law>/tuned.json when all three exist.
TunedComparison tuned_comparison(const std::filesystem::path& dir, ClaimMeasures& measures) {
  TunedComparison out;
  std::map<std::string, nlohmann::json> tuned;  // by name: dprl, fprl, pdprl (the table's order)
  for (const char* law : {"fprl", "dprl", "pdprl"}) {
    const std::filesystem::path file = dir / (std::string("compare-laws-") + law) / "tuned.json";
    std::error_code missing;
    if (!std::filesystem::exists(file, missing)) {
      out.missing = file;
      return out;
    }
    // Bounded like every run-folder file (a regular file of at most 1 GiB, JSON nested at
    // most 64 deep; analysis/run_file_reading.hpp): StudyError otherwise.
    tuned[law] = read_run_json(file);
  }
  for (const auto& [law, t] : tuned) {
    const auto heldout = [&t = t](const char* objective, const char* aggregate) {
      return t.at("heldout_set").at("aggregated").at(objective).at(aggregate).get<double>();
    };
    TunedLaw row{law, t.at("status").get<std::string>(), t.at("evaluations").get<std::size_t>(),
                 t.at("tuning_set").at("cost").get<double>(), t.at("heldout_set").at("cost").get<double>(),
                 heldout("settling_time_x1", "mean"), heldout("settling_time_x3", "mean"),
                 heldout("chattering_tv", "mean"), heldout("max_abs_u", "max")};
    measures.tuned_laws[law] = {row.heldout_cost, row.status != "infeasible"};
    out.laws.push_back(std::move(row));
  }
  return out;
}

}  // namespace

SettlingIdentificationSettings default_paper_identification() {
  SettlingIdentificationSettings s;
  s.parameters = {{"gamma1", 1.01, 1.99, false}, {"gamma2", 1.01, 1.99, false}, {"p", 0.05, 0.95, false}, {"phi_s", 0.2, 20.0, true}};
  s.global_evaluations = 1500;
  s.starts = 24;
  s.local_searches = 4;
  s.local_evaluations = 200;
  return s;
}

PaperReproduction reproduce_paper(const ReproductionInputs& in) {
  // Read every study first: a refused study runs nothing.
  const Study reaching = load_study(in.reaching_study);
  const Study pendulum = load_study(in.pendulum_study);
  const Study disturbed = load_study(in.disturbed_study);

  PaperReproduction r;
  r.inputs = in;
  r.reaching_gains = reaching.controller.gains;
  r.pendulum_gains = pendulum.controller.gains;
  r.reaching_Ts = reaching.simulation.Ts;
  r.pendulum_Ts = pendulum.simulation.Ts;
  r.measures.Ts = reaching.simulation.Ts;
  reproduce_fig4(reaching, r);
  reproduce_section_3_2_1(pendulum, r);
  reproduce_section_3_2_2(disturbed, r);
  chattering_cases(pendulum, r);
  if (in.identify) identify_surface_parameters(pendulum, in.identification, r);
  if (!in.comparison_results.empty()) r.tuned_comparison = tuned_comparison(in.comparison_results, r.measures);
  r.bound = fixed_time_bound(make_piecewise_double_power_law(reaching.controller.gains));
  r.measures.printed_22 = r.bound.printed_22;
  r.measures.corrected_22 = r.bound.corrected_22;
  r.measures.sup_pdprl = r.measures.fig4_sup["pdprl"];
  r.claims = paper_claims(r.measures);
  return r;
}

}  // namespace smctune
