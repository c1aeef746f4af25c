// `smctune cost` (the tuning problem as a black box, src/cli/cost_command.cpp) against
// `smctune tune`: the points a short tune evaluated, read back from its evaluation log
// (unit-box decisions and costs as hex floats) and handed to `cost` in decimal, give
// the tune's costs and constraint values bit for bit; phi orders them by the
// feasibility-first rules; a malformed line is refused with its line number.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/short_tune_pendulum_study.hpp"
#include "support/study_text.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

struct LoggedPoint {
  std::vector<double> y;
  double cost = 0.0;
  std::vector<double> tail;  // logged objectives then constraints
};

// Records of an evaluation log: "index stage y_1..y_n cost objectives... constraints...".
std::vector<LoggedPoint> read_log(const std::string& path, std::size_t n) {
  std::ifstream in(path);
  std::vector<LoggedPoint> points;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string w;
    words >> w >> w;  // index, stage
    LoggedPoint p;
    for (std::size_t i = 0; i < n && words >> w; ++i) p.y.push_back(std::strtod(w.c_str(), nullptr));
    words >> w;
    p.cost = std::strtod(w.c_str(), nullptr);
    while (words >> w) p.tail.push_back(std::strtod(w.c_str(), nullptr));
    points.push_back(std::move(p));
  }
  return points;
}

std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

}  // namespace

TEST_CASE("cost: the tune's evaluations, bit for bit, and phi's feasibility-first order", "[cost][cli]") {
  const std::string dir = test::temporary_directory("cost");
  test::write_text(dir + "/s.toml", test::short_tune_pendulum_study("cost-check"));
  const auto tuned = test::run_cli("tune '" + dir + "/s.toml' --quiet --no-report --out '" + dir + "/tune'");
  INFO(tuned.err);
  REQUIRE((tuned.exit_code == 0 || tuned.exit_code == 3));

  // The header alone (no stdin lines).
  const auto header_run = test::run_cli("cost '" + dir + "/s.toml'");
  REQUIRE(header_run.exit_code == 0);
  const auto header = json_lines(header_run.out);
  REQUIRE(header.size() == 1);
  const std::size_t n = header[0]["dimension"].get<std::size_t>();
  REQUIRE(header[0]["coordinates"].size() == n);
  REQUIRE(header[0]["baseline"].size() == n);
  CHECK(header[0]["scenario_set"] == "tiny");  // the test study's tuning set
  const std::size_t m = header[0]["constraints"].size();
  CHECK(m == 9);  // tune-pendulum's requirements

  const std::vector<LoggedPoint> logged = read_log(dir + "/tune/evaluations.log", n);
  REQUIRE(logged.size() == 8);
  std::string input = "# the points the tune evaluated\n\n";
  for (const LoggedPoint& p : logged) {
    char buf[40];
    for (double v : p.y) {
      std::snprintf(buf, sizeof buf, "%.17g ", v);
      input += buf;
    }
    input += "\n";
  }
  test::write_text(dir + "/points.txt", input);
  const auto served = test::run_cli_with_input("cost '" + dir + "/s.toml' --threads 2", dir + "/points.txt");
  INFO(served.err);
  REQUIRE(served.exit_code == 0);
  const auto lines = json_lines(served.out);
  REQUIRE(lines.size() == logged.size() + 1);
  for (std::size_t k = 0; k < logged.size(); ++k) {
    const nlohmann::json& r = lines[k + 1];
    CHECK(r["cost"].get<double>() == logged[k].cost);
    const auto g = r["constraints"].get<std::vector<double>>();
    REQUIRE(g.size() == m);
    REQUIRE(logged[k].tail.size() >= m);
    double v = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      CHECK(g[i] == logged[k].tail[logged[k].tail.size() - m + i]);
      v += std::max(0.0, g[i]);
    }
    CHECK(r["violation"].get<double>() == v);
    CHECK(r["feasible"].get<bool>() == (v == 0.0));
    const double J = r["cost"].get<double>();
    CHECK(r["phi"].get<double>() == (v == 0.0 ? J / (1.0 + J) : 1.0 + v));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("cost: a malformed line is refused with its line number", "[cost][cli]") {
  const std::string dir = test::temporary_directory("cost-bad");
  test::write_text(dir + "/s.toml", test::short_tune_pendulum_study("cost-check"));
  for (const auto& [text, message] :
       std::vector<std::pair<std::string, std::string>>{{"0.5 0.5\n", "stdin:1: 2 numbers, expected"},
                                                         {"\n0.5 x\n", "stdin:2: 'x' is not a number"},
                                                         {"1.5\n", "stdin:1: 1.5 is outside the unit box"},
                                                         {"nan\n", "stdin:1: nan is outside the unit box"}}) {
    test::write_text(dir + "/in.txt", text);
    const auto r = test::run_cli_with_input("cost '" + dir + "/s.toml'", dir + "/in.txt");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(message));
    CHECK(json_lines(r.out).size() == 1);  // the header, nothing for the refused line
  }
  std::filesystem::remove_all(dir);
}
