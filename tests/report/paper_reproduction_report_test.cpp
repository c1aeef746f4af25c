// The reproduction report (report/paper_reproduction_report.hpp) formats the typed
// reproduction it is given and computes nothing: built from a PaperReproduction whose
// numbers are chosen here, report.md quotes them (%.4g) in their tables and verdicts, the
// claims table comes first, reproduce.json holds them unrounded, and a figure's data
// files are the cases' samples.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "report/paper_reproduction_report.hpp"

using namespace smctune;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

PaperReproduction chosen() {
  PaperReproduction rep;
  rep.inputs.reaching_study = "r.toml";
  rep.inputs.pendulum_study = "p.toml";
  rep.inputs.disturbed_study = "d.toml";
  rep.pendulum_Ts = 1e-3;
  ReachingTimeReport t;
  t.law = LawKind::dprl;
  t.s0 = 5.0;
  t.exact = 0.4425087;
  t.simulated = 0.4425086;
  t.sup = 0.3;  // below the paper's 0.37: "not possible"
  rep.fig4.push_back({0.37, t});
  rep.curves.push_back({1.0, {{0.0, 1.0, 1.0, 1.0}, {0.002, 0.5, 0.25, 0.125}}});
  for (LawKind law : {LawKind::fprl, LawKind::dprl, LawKind::pdprl}) {
    ClosedLoopCase c{law, 6.5, 6.7, {}, {}};
    c.result.metrics.settling_time_x1 = law == LawKind::pdprl ? 6.123456 : 7.0;
    c.result.metrics.chattering_tv = law == LawKind::pdprl ? 20.0 : 40.0;
    c.result.trajectory.push_back({});
    rep.section_3_2_1.push_back(c);
    rep.measures.closed_loop[std::string(to_string(law))] = c.result.metrics;
  }
  rep.pendulum_gains.eps1 = 4.0;
  rep.pendulum_gains.eps2 = 6.0;
  rep.pendulum_gains.k2 = 2.5;
  rep.chattering.push_back({LawKind::pdprl, {0.1, 0.2, 0.3}, 10.0, 20.0});
  rep.claims.push_back({"claim A", "rule A", "measured A", "", true, {}});
  rep.claims.push_back({"claim |B|", "rule B", "measured B", "", false, {}});
  return rep;
}

}  // namespace

TEST_CASE("reproduction report: quotes the typed numbers it is given", "[report][reproduce]") {
  const fs::path out = fs::temp_directory_path() / ("smctune-reproduce-report-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const PaperReproduction rep = chosen();
  const nlohmann::json result = write_paper_reproduction(rep, out);
  const std::string md = read(out / "report.md");
  // Claims first, a '|' in a cell escaped, each verdict.
  CHECK(md.find("## The paper's claims") < md.find("## Fig. 4"));
  CHECK(md.find("| claim A | rule A | measured A | **reproduced** |") != std::string::npos);
  CHECK(md.find("| claim \\|B\\| | rule B | measured B | **not reproduced** |") != std::string::npos);
  // Fig. 4: %.4g of the case, the paper's value above the supremum judged impossible.
  CHECK(md.find("| dprl | 5 | 0.37 | 0.4425 | 0.4425 | 0.3 | no: above the law's supremum |") != std::string::npos);
  // Section 3.2.1 and the chattering ratio from the cases' metrics: 20 / 40.
  CHECK(md.find("| pdprl | completed | 6.5 | 6.123 | 6.7 |") != std::string::npos);
  CHECK(md.find("Ratio of near-zero gains PDPRL / FPRL = 4; ratio of the measured TV = 0.5.") != std::string::npos);
  // No identification, no tuned comparison given: neither section.
  CHECK(md.find("## Identification") == std::string::npos);
  CHECK(md.find("## The three laws, each tuned") == std::string::npos);
  // JSON: unrounded, and the same document as reproduce.json.
  CHECK(result["fig4"][0]["exact"].get<double>() == 0.4425087);
  CHECK(result["section_3_2_1"][2]["metrics"]["settling_time_x1"].get<double>() == 6.123456);
  CHECK(result["claims"][1]["reproduced"] == false);
  CHECK(nlohmann::json::parse(read(out / "reproduce.json")) == result);
  // The Fig. 4 figure's data: the curve's samples.
  CHECK(read(out / "reaching_s0_1.csv") == "t,fprl,dprl,pdprl\n0,1,1,1\n0.002,0.5,0.25,0.125\n");
  fs::remove_all(out);
}
