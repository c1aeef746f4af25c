// `smctune reproduce` end to end: the paper's cases regenerate with the properties the
// report claims (exact and simulated reaching times agree; fixed-time laws have a finite
// supremum; the closed loop completes; the printed observer (26) fails where the
// standard one converges), and the same inputs give the same bytes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/study_text.hpp"

using smctune::test::slurp;

namespace {
}  // namespace

TEST_CASE("reproduce regenerates the paper's cases, deterministically", "[cli][reproduce]") {
  const std::string out = smctune::test::temporary_directory("reproduce");
  const auto run = smctune::test::run_cli("reproduce --quick --json --out '" + out + "'");
  REQUIRE(run.exit_code == 0);
  const auto j = nlohmann::json::parse(run.out);
  REQUIRE(j["fig4"].size() == 9);
  for (const auto& row : j["fig4"]) {
    CHECK(row["simulated"].get<double>() == Approx(row["exact"].get<double>()).epsilon(1e-3));
    CHECK(row["sup"].is_null() == (row["law"] == "fprl"));
    if (!row["sup"].is_null()) CHECK(row["exact"].get<double>() < row["sup"].get<double>());
  }
  for (const auto& r : j["section_3_2_1"]) CHECK(r["status"] == "completed");
  double standard = 0, printed = 0;
  for (const auto& r : j["section_3_2_2"])
    (r["observer"] == "standard" ? standard : printed) = r["metrics"]["observer_rms_error"].get<double>();
  CHECK(standard < 1e-2);
  CHECK(printed > 100 * standard);
  const std::string report = slurp(out + "/report.md");
  CHECK(report.find("| pdprl | 50 | 0.5 |") != std::string::npos);
  // The claims: one verdict each, computed from the numbers of the same document.
  REQUIRE(j["claims"].size() >= 7);  // 8 with the tuned three-law comparison in results/
  double tv_pdprl = 0, tv_other = 1e300;
  for (const auto& r : j["section_3_2_1"]) {
    const double tv = r["metrics"]["chattering_tv"].get<double>();
    if (r["law"] == "pdprl") tv_pdprl = tv;
    else tv_other = std::min(tv_other, tv);
  }
  bool found_chattering = false;
  for (const auto& c : j["claims"]) {
    CHECK(c["reproduced"].is_boolean());
    if (c["claim"].get<std::string>().find("chattering") != std::string::npos) {
      found_chattering = true;
      CHECK(c["reproduced"].get<bool>() == (tv_pdprl < tv_other));
    }
  }
  CHECK(found_chattering);
  CHECK(report.find("## The paper's claims") != std::string::npos);
  CHECK(j["identification"]["values"].size() == 4);
  CHECK(std::filesystem::exists(out + "/report.html"));
  const auto again = smctune::test::run_cli("reproduce --quick --out '" + out + "/again'");
  REQUIRE(again.exit_code == 0);
  CHECK(slurp(out + "/again/report.md") == report);
  CHECK(slurp(out + "/again/reproduce.json") == slurp(out + "/reproduce.json"));
  std::filesystem::remove_all(out);
}
