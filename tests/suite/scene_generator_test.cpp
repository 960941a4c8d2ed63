#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "common/error.hpp"
#include "scenario/scenario_checks.hpp"
#include "suite/difficulty.hpp"
#include "suite/scene_checks.hpp"
#include "suite/scene_generator.hpp"

using namespace ranav;

namespace {

/// Scenes per family in the property test ("a few hundred").
constexpr int kScenes = 300;

double segment_distance(const Shape& shape, const Vec2& a, const Vec2& b) {
  double d = 1e300;
  for (int k = 0; k <= 2000; ++k) d = std::min(d, distance_to_footprint(shape, a + (b - a) * (k / 2000.0)));
  return d;
}

/// What docs/suite.md promises of every scene, checked here from the
/// parsed file, apart from the generator's own check functions where that
/// is cheap.
void check_scene(const GeneratedScene& g, const std::string& family, int index) {
  INFO(g.name);
  const Scenario& s = g.scenario;
  // 1. The text as written validates and is what the scene holds.
  const Scenario again = parse_generated(scene_text(g.document), g.name);
  CHECK(again.obstacles.size() == s.obstacles.size());
  CHECK(s.name == g.name);
  CHECK(s.generator["family"] == family);
  CHECK(s.generator["index"] == index);
  // 2. A path on the static map.
  CHECK(static_path_exists(s));
  // 3. The straight line keeps the robot radius + 0.5 m (the default clearance) at t = 0.
  for (const auto& o : s.obstacles) CHECK(segment_distance(o.shape, s.robot.start, s.robot.goal) >= s.robot.radius + 0.5 - 1e-3);
  // 4.-5. Start, goal, walkers.
  CHECK(scene_check_failure(s, 0.5).empty());
  // 6. Every starter triggers on the way and before its crossing; the measures list exactly the starters.
  const SceneDifficulty d = measure_difficulty(s);
  CHECK(trigger_check_failure(d).empty());
  std::set<std::string> starters;
  for (const auto& o : s.obstacles)
    if (o.behaviour.kind == Behaviour::Kind::SuddenStart) starters.insert(o.id);
  const auto& listed = s.generator["measures"]["starters"];
  CHECK(listed.size() == starters.size());
  for (const auto& m : listed) CHECK(starters.count(m["id"].get<std::string>()) == 1);
  if (family == kStaticControl) {
    for (const auto& o : s.obstacles) CHECK(o.behaviour.kind == Behaviour::Kind::Stationary);
    CHECK(s.randomize.empty());
    CHECK(s.groups.empty());
  } else {
    CHECK_FALSE(starters.empty());
  }
}

}  // namespace

TEST_CASE("every generated scene of every family passes the checks, and repeats byte for byte",
          "[suite][generator]") {
  const SceneGenerator gen;
  const SceneGenerator other;
  for (const auto& family : family_names()) {
    for (int i = 0; i < kScenes; ++i) {
      const GeneratedScene g = gen.generate(family, 1, i);
      check_scene(g, family, i);
      // Deterministic: another generator, the same bytes.
      CHECK(scene_text(other.generate(family, 1, i).document) == scene_text(g.document));
    }
  }
}

TEST_CASE("plaza_group: every starter is in a group of which one or two start, crowd: the walkers walk by social force",
          "[suite][generator]") {
  const SceneGenerator gen;
  for (int i = 0; i < 20; ++i) {
    const Scenario plaza = gen.generate("plaza_group", 1, i).scenario;
    INFO(plaza.name);
    REQUIRE_FALSE(plaza.groups.empty());
    size_t members = 0;
    for (const auto& grp : plaza.groups) {
      members += grp.members.size();
      CHECK((grp.starts == 1 || (grp.starts == 2 && grp.members.size() >= 4)));
    }
    size_t starters = 0;
    for (const auto& o : plaza.obstacles) starters += o.behaviour.kind == Behaviour::Kind::SuddenStart;
    CHECK(members == starters);
    const Scenario crowd = gen.generate("crowd", 1, i).scenario;
    for (const auto& o : crowd.obstacles)
      if (o.behaviour.kind != Behaviour::Kind::Stationary)
        CHECK(o.behaviour.motion.model == Motion::Model::SocialForce);
  }
}

TEST_CASE("static_control is its base family's scene with everybody standing", "[suite][generator]") {
  const SceneGenerator gen;
  for (int i = 0; i < 6; ++i) {
    const std::string& base = base_families()[static_cast<size_t>(i) % base_families().size()];
    const GeneratedScene c = gen.generate(kStaticControl, 3, i);
    const GeneratedScene b = gen.generate(base, 3, i);
    REQUIRE(c.scenario.obstacles.size() == b.scenario.obstacles.size());
    for (size_t k = 0; k < c.scenario.obstacles.size(); ++k) {
      CHECK(c.scenario.obstacles[k].id == b.scenario.obstacles[k].id);
      CHECK(c.scenario.obstacles[k].shape.center == b.scenario.obstacles[k].shape.center);
    }
    CHECK(c.scenario.robot.goal == b.scenario.robot.goal);
    CHECK(c.scenario.generator["base_family"] == base);
  }
}

TEST_CASE("scene i does not depend on the other scenes, the seed changes it, parameters are recorded",
          "[suite][generator]") {
  SceneGenerator gen;
  const std::string five = scene_text(gen.generate("street_crossing", 1, 5).document);
  CHECK(scene_text(gen.generate("street_crossing", 2, 5).document) != five);
  gen.set("street_crossing.length_min=20");
  gen.set("street_crossing.length_max=20");
  const GeneratedScene g = gen.generate("street_crossing", 1, 5);
  CHECK(g.scenario.robot.goal.x() == 20.0);
  CHECK(g.scenario.generator["params"]["length_min"] == 20.0);
  CHECK_THROWS_AS(gen.set("street_crossing.length_mni=3"), InputError);
  CHECK_THROWS_AS(gen.set("street_crosing.length_min=3"), InputError);
  CHECK_THROWS_AS(gen.set("street_crossing.length_min=-1"), InputError);
  CHECK_THROWS_AS(gen.generate("street_crossin", 1, 0), InputError);
  // Impossible parameters end in a message naming the check that failed, not a hang.
  gen.set("street_crossing.line_clearance=9");
  try {
    gen.generate("street_crossing", 1, 0);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("start-goal segment") != std::string::npos);
  }
}

TEST_CASE("the blind measure sets the band", "[suite][generator]") {
  const SceneGenerator gen;
  GeneratedScene g = gen.generate("doorway", 1, 0);
  add_blind_measure(g, 2, 10, 1);
  const auto& m = g.document["generator"]["measures"];
  CHECK(m["blind_success"] == 0.2);
  CHECK(m["band"] == "hard");
  // The measures as written validate (schema and semantic checks).
  CHECK_NOTHROW(parse_generated(scene_text(g.document), g.name));
  // A measured starter that is not in the scene is refused with its pointer.
  auto bad = g.document;
  bad["generator"]["measures"]["starters"][0]["id"] = "starter_9";
  try {
    parse_generated(scene_text(bad), g.name);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("/generator/measures/starters/0/id") != std::string::npos);
  }
}
