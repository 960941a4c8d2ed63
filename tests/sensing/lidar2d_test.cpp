// The 2-D LiDAR: first-hit ranges, occlusion, beam layout, labels, noise.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "sensing/lidar2d.hpp"
#include "tests/support/scenes.hpp"
#include "world/world.hpp"

using namespace ranav;
using namespace ranav::test;

namespace {
RandomStream stream(uint64_t seed = 7) { return RandomStream(seed, "test", 0, "sensor"); }

/// The beam whose angle is closest to `angle`.
const ScanRay& beam_at(const Scan& s, double angle) {
  const ScanRay* best = &s.rays.front();
  for (const ScanRay& r : s.rays)
    if (std::abs(std::remainder(r.angle - angle, 2 * kPi)) < std::abs(std::remainder(best->angle - angle, 2 * kPi)))
      best = &r;
  return *best;
}
}  // namespace

TEST_CASE("a beam stops at the first obstacle at the analytic range", "[sensing][lidar]") {
  Scenario s = empty_scenario();
  s.sensor.range = 20.0;
  // Two trees on the +x axis; the beam at 0 rad must stop at the nearer one.
  s.obstacles.push_back(circle("far", SemanticClass::Tree, Vec2(9, 0), 0.5));
  s.obstacles.push_back(circle("near", SemanticClass::Tree, Vec2(4.3, 0), 0.7));
  // A rotated building on the +y axis.
  s.obstacles.push_back(box("house", SemanticClass::Building, Vec2(0, 6), Vec2(1, 1), kPi / 4));
  World w(s);
  Lidar2D lidar(s.sensor, stream());
  const Scan scan = lidar.scan(w, 0.0);

  const ScanRay& east = beam_at(scan, 0.0);
  REQUIRE(east.angle == Approx(0.0).margin(1e-12));
  CHECK(east.hit);
  CHECK(east.object_id == 1);
  CHECK(east.cls == SemanticClass::Tree);
  CHECK(std::abs(east.range - (4.3 - 0.7)) < 1e-6);
  CHECK((east.point - Vec2(3.6, 0)).norm() < 1e-6);

  const ScanRay& north = beam_at(scan, kPi / 2);
  CHECK(north.object_id == 2);
  CHECK(north.cls == SemanticClass::Building);
  CHECK(std::abs(north.range - (6.0 - std::sqrt(2.0))) < 1e-6);

  const ScanRay& west = beam_at(scan, kPi);
  CHECK_FALSE(west.hit);
  CHECK(west.object_id == -1);
  CHECK(west.range == s.sensor.range);
}

TEST_CASE("a person behind a building is not in the scan", "[sensing][lidar]") {
  Scenario s = empty_scenario();
  s.obstacles.push_back(box("house", SemanticClass::Building, Vec2(6, 0), Vec2(1, 3)));
  s.obstacles.push_back(circle("hidden", SemanticClass::Person, Vec2(9, 0), 0.3));
  s.obstacles.push_back(circle("visible", SemanticClass::Person, Vec2(0, 5), 0.3));
  World w(s);
  Lidar2D lidar(s.sensor, stream());
  const Scan scan = lidar.scan(w, 0.0);
  std::set<int> seen;
  for (const ScanRay& r : scan.rays)
    if (r.hit) seen.insert(r.object_id);
  CHECK(seen.count(0) == 1);
  CHECK(seen.count(1) == 0);
  CHECK(seen.count(2) == 1);
}

TEST_CASE("without occlusion the beam also reports what lies behind, as the released simulator",
          "[sensing][lidar]") {
  Scenario s = empty_scenario();
  s.obstacles.push_back(box("house", SemanticClass::Building, Vec2(6, 0), Vec2(1, 3)));
  s.obstacles.push_back(circle("hidden", SemanticClass::Person, Vec2(9, 0), 0.3));
  World w(s);
  Lidar2D occluding(s.sensor, stream());
  const Scan a = occluding.scan(w, 0.0);
  CHECK(a.hidden.empty());
  s.sensor.occlusion = false;
  Lidar2D through(s.sensor, stream());
  const Scan b = through.scan(w, 0.0);
  // The beams themselves are the same: first hits only.
  REQUIRE(b.rays.size() == a.rays.size());
  for (size_t i = 0; i < a.rays.size(); ++i) CHECK(b.rays[i].range == a.rays[i].range);
  // Behind the house's face at x = 5, the east beam enters the person at x = 8.7.
  bool person_face = false;
  for (const Vec2& p : b.hidden) {
    CHECK(p.x() > 5.0);
    if (std::abs(p.y()) < 1e-9 && std::abs(p.x() - 8.7) < 1e-6) person_face = true;
  }
  CHECK(person_face);
}

TEST_CASE("the scan has the configured number of beams in a fixed angular order", "[sensing][lidar]") {
  Scenario s = empty_scenario();
  World w(s);
  SECTION("full circle at the default 0.5 degrees: 720 beams, no duplicate at +180") {
    Lidar2D lidar(s.sensor, stream());
    const Scan scan = lidar.scan(w, 0.0);
    REQUIRE(scan.rays.size() == 720);
    CHECK(scan.rays.front().angle == Approx(-kPi));
    CHECK(scan.rays.back().angle == Approx(kPi - deg2rad(0.5)));
    for (size_t i = 1; i < scan.rays.size(); ++i)
      CHECK(scan.rays[i].angle - scan.rays[i - 1].angle == Approx(deg2rad(0.5)));
  }
  SECTION("a 90 degree fan at 1 degree: 91 beams from -45 to +45") {
    SensorSpec spec = s.sensor;
    spec.fov_deg = 90;
    spec.resolution_deg = 1;
    Lidar2D lidar(spec, stream());
    const Scan scan = lidar.scan(w, 0.0);
    REQUIRE(scan.rays.size() == 91);
    CHECK(scan.rays.front().angle == Approx(deg2rad(-45)));
    CHECK(scan.rays.back().angle == Approx(deg2rad(45)));
  }
}

TEST_CASE("range noise has the configured spread and comes from the trial's stream", "[sensing][lidar]") {
  Scenario s = empty_scenario();
  // A long wall 5 m north of the robot: beams within 30 degrees of north hit it at 5 / sin(angle).
  s.obstacles.push_back(box("n", SemanticClass::Wall, Vec2(0, 6), Vec2(20, 1)));
  World w(s);
  SensorSpec north = s.sensor;
  north.range_noise = 0.05;
  north.resolution_deg = 0.1;
  Lidar2D l1(north, stream(7)), l2(north, stream(7)), l3(north, stream(8));
  const Scan a = l1.scan(w, 0.0), b = l2.scan(w, 0.0), c = l3.scan(w, 0.0);
  double sum = 0, sum2 = 0;
  int n = 0;
  bool differs = false;
  for (size_t i = 0; i < a.rays.size(); ++i) {
    CHECK(a.rays[i].range == b.rays[i].range);
    if (a.rays[i].range != c.rays[i].range) differs = true;
    const double ang = a.rays[i].angle;
    if (!a.rays[i].hit || std::abs(ang - kPi / 2) > deg2rad(30)) continue;
    const double truth = 5.0 / std::sin(ang);
    const double e = a.rays[i].range - truth;
    sum += e;
    sum2 += e * e;
    ++n;
  }
  REQUIRE(n > 500);
  CHECK(differs);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK(std::abs(mean) < 0.01);
  CHECK(sd == Approx(0.05).epsilon(0.1));
}

TEST_CASE("the sensor does not see the robot itself and rejects bad specs", "[sensing][lidar]") {
  Scenario s = empty_scenario();
  World w(s);
  Lidar2D lidar(s.sensor, stream());
  for (const ScanRay& r : lidar.scan(w, 0.0).rays) CHECK_FALSE(r.hit);
  SensorSpec bad = s.sensor;
  bad.resolution_deg = 0;
  CHECK_THROWS(Lidar2D(bad, stream()));
}
