// Provenance of simulate and evaluate (cli/provenance.hpp, run_provenance): simulate.json and
// evaluate.json carry a "provenance" object with the study's files and their FNV-1a 64
// hashes (the study and every base it extends), every --set, the seed, the version and
// the git commit; outside it two runs are byte-identical.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"

using namespace smctune;

namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// FNV-1a 64 written out from its definition (offset basis 14695981039346656037, prime
// 1099511628211), independent of the implementation under test.
std::string fnv1a64_hex(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

nlohmann::json without_provenance(nlohmann::json j) {
  j.erase("provenance");
  return j;
}

}  // namespace

TEST_CASE("simulate.json records provenance, outside it two runs are identical", "[cli][provenance]") {
  const std::string dir = test::temporary_directory("provenance-simulate");
  const std::string flags = " --law pdprl --set horizon=0.5 --set gamma1=1.1 --scenario-seed 3";
  const auto a = test::run_cli("simulate studies/paper-pendulum-disturbed.toml" + flags + " --out '" + dir + "/a'");
  const auto b = test::run_cli("simulate studies/paper-pendulum-disturbed.toml" + flags + " --out '" + dir + "/b'");
  INFO(a.err);
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  const std::string text_a = read_bytes(dir + "/a/simulate.json");
  const auto ja = nlohmann::json::parse(text_a);
  const auto jb = nlohmann::json::parse(read_bytes(dir + "/b/simulate.json"));
  REQUIRE(ja.contains("provenance"));
  const auto& p = ja["provenance"];
  // The study and the base it extends, each with the hash of its bytes.
  REQUIRE(p["study_files"].size() == 2);
  const std::string source = SMCTUNE_SOURCE_DIR;
  CHECK(p["study_files"][0]["path"] == "studies/paper-pendulum-disturbed.toml");
  CHECK(p["study_files"][1]["path"] == "studies/paper-pendulum.toml");
  for (const auto& f : p["study_files"]) {
    const std::string bytes = read_bytes(source + "/" + f["path"].get<std::string>());
    CHECK(f["bytes"] == bytes.size());
    CHECK(f["fnv1a64"] == fnv1a64_hex(bytes));
  }
  CHECK(p["overrides"] == nlohmann::json::array({"horizon=0.5", "gamma1=1.1"}));
  CHECK(p["seed"] == 3);
  CHECK(p["smctune"] == SMCTUNE_VERSION);
  CHECK(p["git_commit"].is_string());
  CHECK(p.contains("git_dirty"));
  // Outside "provenance": byte-identical.
  CHECK(without_provenance(ja).dump(2) == without_provenance(jb).dump(2));
  CHECK(ja["seed"] == 3);
  CHECK(p["scenario_seed_option"] == true);
  CHECK(p["search_seed"] == 1);  // the study's: simulate searches nothing
  // --seed seeds searches only: simulate's numbers stay those of the study's seed.
  const auto d = test::run_cli("simulate studies/paper-pendulum-disturbed.toml --law pdprl --set horizon=0.5 "
                               "--set gamma1=1.1 --out '" + dir + "/d'");
  const auto e = test::run_cli("simulate studies/paper-pendulum-disturbed.toml --law pdprl --set horizon=0.5 "
                               "--set gamma1=1.1 --seed 3 --out '" + dir + "/e'");
  REQUIRE(d.exit_code == 0);
  REQUIRE(e.exit_code == 0);
  const auto jd = nlohmann::json::parse(read_bytes(dir + "/d/simulate.json"));
  const auto je = nlohmann::json::parse(read_bytes(dir + "/e/simulate.json"));
  CHECK(without_provenance(jd).dump(2) == without_provenance(je).dump(2));
  CHECK(je["provenance"]["search_seed"] == 3);
  // --json on stdout prints the runs alone (as before), identical across runs.
  const auto c = test::run_cli("simulate studies/paper-pendulum-disturbed.toml" + flags + " --json --out '" + dir + "/c'");
  REQUIRE(c.exit_code == 0);
  CHECK(nlohmann::json::parse(c.out) == ja["runs"]);
  std::filesystem::remove_all(dir);
}

TEST_CASE("evaluate.json records provenance, outside it runs at 1 and 2 threads are identical", "[cli][provenance]") {
  const std::string dir = test::temporary_directory("provenance-evaluate");
  const std::string common = "evaluate studies/robust-pendulum.toml --law pdprl --set horizon=0.3 --json";
  const auto a = test::run_cli(common + " --threads 1 --out '" + dir + "/a'");
  const auto b = test::run_cli(common + " --threads 2 --out '" + dir + "/b'");
  INFO(a.err);
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  CHECK(ja == nlohmann::json::parse(read_bytes(dir + "/a/evaluate.json")));  // stdout is the file
  const auto& p = ja["provenance"];
  REQUIRE(p["study_files"].size() == 2);
  CHECK(p["study_files"][0]["fnv1a64"] ==
        fnv1a64_hex(read_bytes(std::string(SMCTUNE_SOURCE_DIR) + "/studies/robust-pendulum.toml")));
  CHECK(p["overrides"] == nlohmann::json::array({"horizon=0.3"}));
  CHECK(p["seed"] == 1);
  CHECK(p["threads"] == 1);
  CHECK(jb["provenance"]["threads"] == 2);
  CHECK(without_provenance(ja).dump(2) == without_provenance(jb).dump(2));
  std::filesystem::remove_all(dir);
}
