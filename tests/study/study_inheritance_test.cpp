// Study inheritance ([study] extends, study/study_inheritance.hpp): a derived study equals
// the same study written out flat; tables merge key by key, arrays and inline tables
// replace; chains resolve relative to each file; a missing base, a cycle and a
// non-string value are refused at the extends line; a refused key names the file it
// was written in.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "study/study.hpp"
#include "util/study_error.hpp"
#include "support/cli_runner.hpp"
#include "support/study_text.hpp"
#include "sim/plant_registry.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

const std::string kBase = R"([study]
name = "base"
description = "the base"
seed = 7

[plant]
g = 9.8
L = 0.5
m1 = 0.05
m2 = 1.0

[initial]
x1_deg = -60.0

[simulation]
Ts = 1e-3
horizon = 2.0

[controller]
laws = ["fprl", "dprl", "pdprl"]
k = 2.0
k1 = 2.0
k2 = 6.0
eps1 = 5.0
eps2 = 5.0
gamma1 = 1.05

[[disturbance]]
type = "sine"
amplitude = 0.2
omega = 1.0

[[disturbance]]
type = "constant"
value = 0.1

[objective.terms]
settling_time_x1 = 1.0

[objective.metrics]
band_x1 = { relative = 0.02, if_zero = 1e-3 }
steady_window = 1.0
)";

// The refusal `f` throws, or a failed test.
template <class F>
std::string refusal_of(F&& f) {
  try {
    f();
  } catch (const StudyError& e) {
    return e.what();
  }
  FAIL("accepted");
  return {};
}

struct Files {
  std::string dir = test::temporary_directory("extends");
  std::string write(const std::string& name, const std::string& text) const {
    const auto path = std::filesystem::path(dir) / name;
    std::filesystem::create_directories(path.parent_path());
    test::write_text(path.string(), text);
    return path.string();
  }
  ~Files() { std::filesystem::remove_all(dir); }
};

}  // namespace

TEST_CASE("a derived study equals the same study written out flat", "[study][extends]") {
  Files files;
  files.write("base.toml", kBase);
  const std::string derived = files.write("derived.toml", R"([study]
extends = "base.toml"
name = "derived"

[plant]
L = 0.7

[controller]
gamma1 = 1.3
)");
  // The flat equivalent, written by hand: the base with L and gamma1 replaced.
  std::string flat = kBase;
  flat.replace(flat.find("name = \"base\""), 13, "name = \"derived\"");
  flat.erase(flat.find("description = \"the base\"\n"), 25);  // not inherited
  flat.replace(flat.find("L = 0.5"), 7, "L = 0.7");
  flat.replace(flat.find("gamma1 = 1.05"), 13, "gamma1 = 1.3");
  const std::string flat_path = files.write("flat.toml", flat);

  const Study d = load_study(derived);
  const Study f = load_study(flat_path);
  CHECK(d.name == "derived");
  CHECK(d.seed == 7);  // inherited
  CHECK(plant_parameter(d.plant, "L") == 0.7);
  CHECK(plant_parameter(d.plant, "g") == plant_parameter(f.plant, "g"));
  CHECK(plant_parameter(d.plant, "m1") == plant_parameter(f.plant, "m1"));
  CHECK(d.x0 == f.x0);
  CHECK(d.simulation.Ts == f.simulation.Ts);
  CHECK(d.simulation.horizon == f.simulation.horizon);
  CHECK(d.controller.gains.k2 == f.controller.gains.k2);
  CHECK(d.controller.surfaces.gamma1 == 1.3);
  CHECK(d.laws == f.laws);
  REQUIRE(d.disturbance.size() == 2);
  CHECK(d.disturbance[1].value == 0.1);
  // Every section of the base is there, merged as the flat file says.
  REQUIRE(d.objective.cost.terms.size() == 1);
  CHECK(d.objective.cost.terms[0].weight == f.objective.cost.terms[0].weight);
  CHECK(d.objective.metrics.steady_window == 1.0);
  CHECK(d.objective.metrics.bands[0].relative == f.objective.metrics.bands[0].relative);
  CHECK(d.objective.metrics.bands[0].width == f.objective.metrics.bands[0].width);
  CHECK(d.objective.metrics.bands[0].if_zero == f.objective.metrics.bands[0].if_zero);
  // The same keys as the flat file, each at the line of the file it was written in.
  std::vector<std::string> dk, fk;
  for (const auto& [key, at] : d.key_locations) dk.push_back(key);
  for (const auto& [key, at] : f.key_locations) fk.push_back(key);
  CHECK(dk == fk);
  CHECK_THAT(d.key_locations.at("plant.L"), Contains("derived.toml:"));
  CHECK_THAT(d.key_locations.at("plant.g"), Contains("base.toml:"));
  // The files it was read from, the study first.
  REQUIRE(d.files.size() == 2);
  CHECK(d.files[0].path == derived);
  CHECK(std::filesystem::path(d.files[1].path).filename() == "base.toml");
}

TEST_CASE("tables merge key by key, arrays of tables and inline tables replace", "[study][extends]") {
  Files files;
  files.write("base.toml", kBase);
  SECTION("[[disturbance]] in the derived file replaces the base's whole array") {
    const Study s = load_study(files.write("d.toml", R"([study]
extends = "base.toml"
[[disturbance]]
type = "step"
value = 0.3
t_step = 2.0
)"));
    REQUIRE(s.disturbance.size() == 1);
    CHECK(s.disturbance[0].kind == DisturbanceTerm::Kind::step);
  }
  SECTION("disturbance = [] removes the base's terms") {
    const Study s = load_study(files.write("d.toml", "disturbance = []\n[study]\nextends = \"base.toml\"\n"));
    CHECK(s.disturbance.empty());
  }
  SECTION("an inline table is a value: {absolute} replaces {relative, if_zero}") {
    const Study s = load_study(files.write("d.toml", R"([study]
extends = "base.toml"
[objective.metrics]
band_x1 = { absolute = 0.01 }
)"));
    CHECK_FALSE(s.objective.metrics.bands[0].relative);
    CHECK(s.objective.metrics.bands[0].width == 0.01);
    CHECK(s.objective.metrics.steady_window == 1.0);  // sibling kept
  }
  SECTION("x1 replaces the base's x1_deg, law replaces laws") {
    const Study s = load_study(files.write("d.toml", R"([study]
extends = "base.toml"
[initial]
x1 = 0.5
[controller]
law = "dprl"
)"));
    CHECK(s.x0[0] == 0.5);
    CHECK(s.laws == std::vector<LawKind>{LawKind::dprl});
  }
  SECTION("name and description are not inherited") {
    const Study s = load_study(files.write("unnamed.toml", "[study]\nextends = \"base.toml\"\n"));
    CHECK(s.name == "unnamed");
    CHECK(s.description.empty());
    CHECK(s.seed == 7);
  }
}

TEST_CASE("a chain of extends resolves each path relative to the file that says it", "[study][extends]") {
  Files files;
  files.write("root/c.toml", kBase);
  files.write("root/mid/b.toml", "[study]\nextends = \"../c.toml\"\n[controller]\ngamma1 = 1.2\n[plant]\nm1 = 0.1\n");
  const std::string a = files.write("root/mid/leaf/a.toml", "[study]\nextends = \"../b.toml\"\n[controller]\ngamma1 = 1.4\n");
  const Study s = load_study(a);
  CHECK(s.controller.surfaces.gamma1 == 1.4);  // a over b
  CHECK(plant_parameter(s.plant, "m1") == 0.1);                    // b over c
  CHECK(plant_parameter(s.plant, "L") == 0.5);                     // c
  REQUIRE(s.files.size() == 3);
  CHECK(s.files[1].path.filename() == "b.toml");
  CHECK(s.files[2].path.filename() == "c.toml");
  CHECK(s.files[2].bytes == kBase);
}

TEST_CASE("extends refusals: missing base, cycle, not a string", "[study][extends][refusal]") {
  Files files;
  SECTION("missing base") {
    const std::string text = "[study]\nname = \"x\"\nextends = \"nowhere.toml\"\n";
    const std::string path = files.write("x.toml", text);
    const std::string m = refusal_of([&] { load_study(path); });
    INFO(m);
    CHECK_THAT(m, Contains(path + ":3:11"));
    CHECK_THAT(m, Contains("'study.extends'"));
    CHECK_THAT(m, Contains("a readable study file"));
    CHECK_THAT(m, Contains("\"nowhere.toml\""));
  }
  SECTION("a cycle of two files") {
    const std::string a = files.write("a.toml", "[study]\nextends = \"b.toml\"\n");
    const std::string b_text = "[controller]\nk = 2.0\n[study]\nextends = \"a.toml\"\n";
    const std::string b = files.write("b.toml", b_text);
    const std::string m = refusal_of([&] { load_study(a); });
    INFO(m);
    CHECK_THAT(m, Contains("b.toml:" + std::to_string(test::line_of(b_text, "extends")) + ":11"));
    CHECK_THAT(m, Contains("'study.extends'"));
    CHECK_THAT(m, Contains("no cycle of extends"));
    CHECK_THAT(m, Contains("\"a.toml\""));
  }
  SECTION("a file that extends itself") {
    const std::string a = files.write("self.toml", "[study]\nextends = \"./self.toml\"\n");
    const std::string m = refusal_of([&] { load_study(a); });
    CHECK_THAT(m, Contains("self.toml:2:11"));
    CHECK_THAT(m, Contains("no cycle of extends"));
  }
  SECTION("not a string") {
    const std::string a = files.write("n.toml", "[study]\nextends = 3\n");
    const std::string m = refusal_of([&] { load_study(a); });
    CHECK_THAT(m, Contains("n.toml:2:11"));
    CHECK_THAT(m, Contains("'study.extends'"));
    CHECK_THAT(m, Contains("string"));
    CHECK_THAT(m, Contains("got 3"));
  }
}

TEST_CASE("a refused key names the file it was written in", "[study][extends][refusal]") {
  Files files;
  SECTION("a bad value in the base is reported at the base's line") {
    std::string bad = kBase;
    bad.replace(bad.find("gamma1 = 1.05"), 13, "gamma1 = 2.5");
    const std::string base = files.write("bad-base.toml", bad);
    const std::string derived = files.write("ok.toml", "[study]\nextends = \"bad-base.toml\"\n[plant]\nL = 0.6\n");
    const std::string m = refusal_of([&] { load_study(derived); });
    INFO(m);
    CHECK_THAT(m, Contains(base + ":" + std::to_string(test::line_of(bad, "gamma1 = 2.5")) + ":"));
    CHECK_THAT(m, Contains("controller.gamma1"));
    CHECK_THAT(m, Contains("1 < gamma1 < 2"));
  }
  SECTION("a bad value in the derived file is reported at the derived line") {
    files.write("base.toml", kBase);
    const std::string text = "[study]\nextends = \"base.toml\"\n[simulation]\nTs = -1.0\n";
    const std::string derived = files.write("d.toml", text);
    const std::string m = refusal_of([&] { load_study(derived); });
    CHECK_THAT(m, Contains(derived + ":4:"));
    CHECK_THAT(m, Contains("simulation.Ts"));
  }
  SECTION("a module section's key of the base names the base") {
    std::string bad = kBase;
    bad.replace(bad.find("steady_window = 1.0"), 19, "steady_window = -1.0");
    const std::string base = files.write("b2.toml", bad);
    const std::string derived = files.write("d2.toml", "[study]\nextends = \"b2.toml\"\n");
    const std::string m = refusal_of([&] { load_study(derived); });
    INFO(m);
    CHECK_THAT(m, Contains(base + ":" + std::to_string(test::line_of(bad, "steady_window")) + ":"));
    CHECK_THAT(m, Contains("steady_window"));
  }
  SECTION("a cross-key rule names the file of the key it reports") {
    // k of the derived file breaks continuity; the rule is reported at eps2, in the base.
    const std::string base = files.write("base.toml", kBase);
    const std::string derived = files.write("d3.toml", "[study]\nextends = \"base.toml\"\n[controller]\nk = 3.0\n");
    const std::string m = refusal_of([&] { load_study(derived); });
    INFO(m);
    CHECK_THAT(m, Contains(base + ":" + std::to_string(test::line_of(kBase, "eps2")) + ":"));
    CHECK_THAT(m, Contains("continuity"));
  }
}

TEST_CASE("the shipped studies build on paper-pendulum.toml and keep the paper's values", "[study][extends]") {
  const std::string dir = std::string(SMCTUNE_SOURCE_DIR) + "/studies/";
  const Study paper = load_study(dir + "paper-pendulum.toml");
  CHECK(paper.files.size() == 1);
  for (const char* name : {"paper-pendulum-disturbed", "robust-pendulum", "pendulum-tuning", "tune-pendulum", "pareto-pendulum",
                           "fit-reaching", "paper-reaching"}) {
    INFO(name);
    const Study s = load_study(dir + name + ".toml");
    CHECK(s.name == name);
    REQUIRE(s.files.size() >= 2);
    CHECK(s.files.back().path.filename() == "paper-pendulum.toml");
    CHECK(s.controller.gains.k == paper.controller.gains.k);
    CHECK(s.controller.gains.k1 == paper.controller.gains.k1);
    CHECK(s.controller.gains.k2 == paper.controller.gains.k2);
    CHECK(s.controller.gains.eps1 == paper.controller.gains.eps1);
    CHECK(s.controller.gains.eps2 == paper.controller.gains.eps2);
    CHECK(s.controller.gains.alpha1 == paper.controller.gains.alpha1);
    CHECK(s.controller.gains.beta2 == paper.controller.gains.beta2);
    CHECK(s.controller.surfaces.gamma1 == paper.controller.surfaces.gamma1);
    CHECK(s.controller.surfaces.phi_s == paper.controller.surfaces.phi_s);
    CHECK(plant_parameter(s.plant, "L") == plant_parameter(paper.plant, "L"));
    CHECK(s.x0 == paper.x0);
  }
}
