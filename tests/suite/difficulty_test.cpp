#include <catch2/catch.hpp>

#include <cmath>

#include "suite/difficulty.hpp"
#include "tests/support/scenes.hpp"

using namespace ranav;

namespace {

/// A person at (6, -2) who starts when the robot is within 4 m and walks to (6, 3).
Obstacle crossing_starter(const std::string& id) {
  Obstacle o = test::circle(id, SemanticClass::Person, Vec2(6, -2), 0.25);
  o.behaviour.kind = Behaviour::Kind::SuddenStart;
  o.behaviour.motion.waypoints = {Vec2(6, 3)};
  o.behaviour.motion.speed = 1.3;
  Trigger t;
  t.kind = Trigger::Kind::Distance;
  t.distance = 4.0;
  o.behaviour.triggers = {t};
  return o;
}

}  // namespace

TEST_CASE("difficulty of one crossing starter, worked out by hand", "[suite][difficulty]") {
  Scenario s = test::empty_scenario();
  s.robot.goal = Vec2(12, 0);
  s.sensor.range = 5.0;
  s.obstacles.push_back(crossing_starter("p"));
  const SceneDifficulty d = measure_difficulty(s);
  REQUIRE(d.starters.size() == 1);
  const StarterMeasure& m = d.starters[0];
  CHECK(m.lateral_offset_m == Approx(2.0));
  CHECK(m.triggers);
  // Within 4 m of (6, -2) from x = 6 - sqrt(12) = 2.536; the first robot position on the 5 cm grid is 2.55.
  CHECK(m.trigger_at_m == Approx(2.55));
  // Its path enters the contact band (0.2 + 0.25 m) at x = 6.
  CHECK(m.crossing_at_m == Approx(6.0));
  // D_react = 2 * 0.2 + 4 / 6 + 0.45 = 1.5167.
  CHECK(m.reaction_margin_m == Approx(6.0 - 2.55 - (0.4 + 2.0 / 3.0 + 0.45)));
  // Nothing hides it: in sight from where it comes within the 5 m sensor range, x = 6 - sqrt(21) = 1.417
  // (1.45 on the grid), at the trigger; the time between on the minimum-time profile.
  CHECK_FALSE(m.hidden_at_trigger);
  const double t_visible = 2.0 / 3.0 + (1.45 - 2.0 / 3.0) / 2.0, t_trigger = 2.0 / 3.0 + (2.55 - 2.0 / 3.0) / 2.0;
  CHECK(m.visible_before_trigger_s == Approx(t_trigger - t_visible).margin(1e-9));
  CHECK(d.margin_band() == "long");
  // One person within 3 m of the 12 m segment: 100 / (2 * 3 * 12 + 9 pi) per 100 m^2.
  CHECK(d.people_density_per_100m2 == Approx(100.0 / (72.0 + 9.0 * kPi)));
}

TEST_CASE("a starter behind a wall is hidden at its trigger", "[suite][difficulty]") {
  Scenario s = test::empty_scenario();
  s.robot.goal = Vec2(12, 0);
  s.sensor.range = 5.0;
  s.obstacles.push_back(crossing_starter("p"));
  // A wall between the track and the person, from x = 3 to 7 at y = -1.
  s.obstacles.push_back(test::box("w", SemanticClass::Wall, Vec2(5, -1.0), Vec2(2.0, 0.1)));
  const SceneDifficulty d = measure_difficulty(s);
  CHECK(d.starters[0].hidden_at_trigger);
  CHECK(d.starters[0].visible_before_trigger_s == 0.0);
}

TEST_CASE("the trigger check refuses starters that hold no encounter", "[suite][difficulty]") {
  Scenario s = test::empty_scenario();
  s.robot.goal = Vec2(12, 0);
  s.obstacles.push_back(crossing_starter("p"));
  CHECK(trigger_check_failure(measure_difficulty(s)).empty());
  // Trigger radius below the lateral offset: never fires on the line.
  s.obstacles[0].behaviour.triggers[0].distance = 1.5;
  CHECK(trigger_check_failure(measure_difficulty(s)).find("never triggers") != std::string::npos);
  // Fires at the start: the robot has not flown toward it.
  s.obstacles[0].behaviour.triggers[0].distance = 7.0;
  CHECK(trigger_check_failure(measure_difficulty(s)).find("before the robot leaves") != std::string::npos);
  // A line-of-sight trigger whose range only reaches the person after the robot passed its crossing at x = 6.
  s.obstacles[0].behaviour.triggers[0].kind = Trigger::Kind::LineOfSight;
  s.obstacles[0].behaviour.triggers[0].max_range = 2.05;
  s.obstacles[0].behaviour.motion.waypoints = {Vec2(4, 3)};  // enters the band at x = 5.38, in range from 5.55
  CHECK(trigger_check_failure(measure_difficulty(s)).find("after the robot passed") != std::string::npos);
}

TEST_CASE("bands: blind flight and reaction margin", "[suite][difficulty]") {
  CHECK(blind_band(0.0) == "hard");
  CHECK(blind_band(0.29) == "hard");
  CHECK(blind_band(0.3) == "medium");
  CHECK(blind_band(0.69) == "medium");
  CHECK(blind_band(0.7) == "easy");
  CHECK(blind_band(1.0) == "easy");
  SceneDifficulty d;
  CHECK(d.margin_band() == "none");
  d.min_reaction_margin_m = -0.1;
  CHECK(d.margin_band() == "negative");
  d.min_reaction_margin_m = 1.49;
  CHECK(d.margin_band() == "short");
  d.min_reaction_margin_m = 1.5;
  CHECK(d.margin_band() == "long");
}
