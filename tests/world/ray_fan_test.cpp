// World::cast_fan against World::ray_cast, and the sectors of a RayFan.
#include <catch2/catch.hpp>

#include "common/rng.hpp"
#include "tests/support/scenes.hpp"
#include "world/ray_fan.hpp"
#include "world/world.hpp"

using namespace ranav;
using namespace ranav::test;

namespace {

// Circles, turned boxes, polygons (one of more vertices than a Box2D polygon
// holds) and walkers, packed around the origin so that rays graze, touch and
// start inside obstacles' bounding circles.
Scenario cluttered_scene(uint64_t seed) {
  Scenario s = empty_scenario("fan");
  RandomStream rng(seed, "ray-fan-test", 0, "scene");
  const auto at = [&] { return Vec2(rng.uniform(-6.0, 6.0), rng.uniform(-6.0, 6.0)); };
  for (int i = 0; i < 12; ++i)
    s.obstacles.push_back(circle("c" + std::to_string(i), SemanticClass::Tree, at(), rng.uniform(0.1, 1.0)));
  for (int i = 0; i < 10; ++i)
    s.obstacles.push_back(box("b" + std::to_string(i), SemanticClass::Building, at(),
                              Vec2(rng.uniform(0.2, 2.0), rng.uniform(0.1, 0.8)), rng.uniform(-kPi, kPi)));
  std::vector<Vec2> ring;
  for (int k = 0; k < 12; ++k) ring.push_back(Vec2(3.0, -2.5) + 0.8 * unit(2.0 * kPi * k / 12.0));
  s.obstacles.push_back(polygon("ring", SemanticClass::Unknown, ring));
  s.obstacles.push_back(polygon("rock", SemanticClass::Unknown, {Vec2(-4, 3), Vec2(-2, 3.2), Vec2(-3, 4.5)}));
  for (int i = 0; i < 4; ++i)
    s.obstacles.push_back(heading_walker("w" + std::to_string(i), at(), rng.uniform(-kPi, kPi), 1.2));
  return s;
}

std::vector<Vec2> beams(int n, double first_deg, double step_deg) {
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) out.push_back(unit(deg2rad(first_deg + i * step_deg)));
  return out;
}

}  // namespace

TEST_CASE("a fan's hits are World::ray_cast's, ray by ray, as the obstacles move", "[world][ray]") {
  // A full turn of 0.5 degree beams, and a 90-degree fan of odd beams.
  const std::vector<RayFan> fans{RayFan(beams(720, -180.0, 0.5)), RayFan(beams(61, -45.0, 1.5))};
  int compared = 0, hits = 0, mismatches = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    World w(cluttered_scene(seed));
    RandomStream rng(seed, "ray-fan-test", 0, "origins");
    for (int step = 0; step < 6; ++step) {
      for (int k = 0; k < 8; ++k) {
        const Vec2 origin(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
        const double range = rng.uniform(0.5, 12.0);
        for (const RayFan& fan : fans) {
          const std::vector<RayHit> got = w.cast_fan(fan, origin, range);
          REQUIRE(got.size() == fan.size());
          for (size_t i = 0; i < fan.size(); ++i) {
            const RayHit want = w.ray_cast(origin, origin + range * fan.direction(i));
            ++compared;
            hits += want.hit;
            mismatches += got[i].hit != want.hit || got[i].range != want.range || got[i].obstacle != want.obstacle;
          }
        }
      }
      for (int n = 0; n < 50; ++n) w.step();
    }
  }
  INFO(compared << " rays, " << hits << " hits");
  REQUIRE(hits > compared / 4);
  CHECK(mismatches == 0);
}

TEST_CASE("a fan without obstacles in reach hits nothing", "[world][ray]") {
  Scenario s = empty_scenario();
  s.obstacles.push_back(circle("far", SemanticClass::Tree, Vec2(30, 0), 1.0));
  World w(s);
  const RayFan fan(beams(360, -180.0, 1.0));
  for (const RayHit& h : w.cast_fan(fan, Vec2::Zero(), 10.0)) CHECK_FALSE(h.hit);
  const std::vector<RayHit> reach = w.cast_fan(fan, Vec2::Zero(), 29.5);
  CHECK(reach[180].hit);  // the beam at 0 degrees
  CHECK(reach[180].range == Approx(29.0));
}

TEST_CASE("sectors split the full turn evenly, whatever the angle's turn", "[world][ray]") {
  CHECK(RayFan::sector_of(-kPi) == RayFan::kSectors / 2);
  CHECK(RayFan::sector_of(0.0) == 0);
  CHECK(RayFan::sector_of(2.0 * kPi * 0.999) == RayFan::kSectors - 1);
  CHECK(RayFan::sector_of(2.0 * kPi * 3.25) == RayFan::kSectors / 4);
  CHECK(RayFan::sector_of(-0.5 * kPi) == 3 * RayFan::kSectors / 4);
  const RayFan fan({Vec2(0, 1), Vec2(-1, 0)});
  CHECK(fan.sector(0) == RayFan::kSectors / 4);
  CHECK(fan.sector(1) == RayFan::kSectors / 2);
}
