// Per-trial randomisation: reproducible, independent per entry, inside the support.
#include <catch2/catch.hpp>
#include <set>

#include "scenario/randomize.hpp"
#include "scenario/scenario_io.hpp"

using namespace ranav;

namespace {

const char* kDoc = R"({
  "version": 1,
  "name": "rand",
  "robot": {"start": [0, 0], "goal": [20, 0]},
  "obstacles": [
    {"id": "p", "class": "person", "shape": {"type": "circle", "center": [10, 1], "radius": 0.25},
     "behaviour": {"type": "sudden_start", "heading_deg": -90, "speed": 1.2,
                   "triggers": [{"type": "distance", "distance": 4}, {"type": "time", "time": 3},
                                {"type": "distance", "distance": 9}]}},
    {"id": "w", "class": "person", "shape": {"type": "circle", "center": [5, -3], "radius": 0.25},
     "behaviour": {"type": "dynamic", "waypoints": [[5, 3], [7, 3]], "speed": 1, "end": "loop"}},
    {"id": "h", "class": "building", "shape": {"type": "polygon", "vertices": [[0, 5], [2, 5], [1, 7]]}}
  ],
  "randomize": [
    {"obstacle": "p", "field": "trigger_distance", "uniform": [3, 5]},
    {"obstacle": "p", "field": "trigger_time", "choice": [1, 2, 4]},
    {"obstacle": "p", "field": "speed", "normal": [0.1, 1.0]},
    {"obstacle": "p", "field": "heading_deg", "uniform": [-100, -80]},
    {"obstacle": "w", "field": "heading_jitter_deg", "uniform": [-30, 30]},
    {"obstacle": "w", "field": "position_jitter", "uniform": [-0.5, 0.5]},
    {"obstacle": "h", "field": "position_jitter", "choice": [-1, 1]}
  ]
})";

const Scenario& base() {
  static const Scenario s = parse_scenario(kDoc, "rand.json");
  return s;
}

}  // namespace

TEST_CASE("the same seed and trial give the same world, other trials differ", "[randomize]") {
  const Scenario a = draw_trial(base(), 7, 3), b = draw_trial(base(), 7, 3);
  CHECK(a.randomize.empty());
  CHECK(a.obstacles[0].behaviour.triggers[0].distance == b.obstacles[0].behaviour.triggers[0].distance);
  CHECK(a.obstacles[0].behaviour.motion.speed == b.obstacles[0].behaviour.motion.speed);
  CHECK(a.obstacles[1].shape.center == b.obstacles[1].shape.center);
  std::set<double> distances, seeds;
  for (int t = 0; t < 20; ++t)
    distances.insert(draw_trial(base(), 7, t).obstacles[0].behaviour.triggers[0].distance);
  CHECK(distances.size() == 20);
  CHECK(draw_trial(base(), 8, 3).obstacles[0].behaviour.triggers[0].distance !=
        a.obstacles[0].behaviour.triggers[0].distance);
}

TEST_CASE("drawn values stay inside their distribution's support", "[randomize]") {
  std::set<double> times;
  for (int t = 0; t < 200; ++t) {
    const Scenario s = draw_trial(base(), 1, t);
    const auto& p = s.obstacles[0];
    // trigger_distance sets every distance trigger of the obstacle to one draw.
    CHECK(p.behaviour.triggers[0].distance >= 3.0);
    CHECK(p.behaviour.triggers[0].distance < 5.0);
    CHECK(p.behaviour.triggers[2].distance == p.behaviour.triggers[0].distance);
    times.insert(p.behaviour.triggers[1].time);
    // A normal draw of a speed is clamped to the valid range: never negative.
    CHECK(p.behaviour.motion.speed >= 0.0);
    CHECK(rad2deg(p.behaviour.motion.heading) >= Approx(-100.0));
    CHECK(rad2deg(p.behaviour.motion.heading) <= Approx(-80.0));
    // Position jitter moves the start and the waypoints by the same offset;
    // heading jitter then rotates the path about the start.
    const auto& w = s.obstacles[1];
    const Vec2 d = w.shape.center - Vec2(5, -3);
    CHECK(std::abs(d.x()) <= 0.5);
    CHECK(std::abs(d.y()) <= 0.5);
    CHECK(d.x() != d.y());
    CHECK((w.behaviour.motion.waypoints[0] - w.shape.center).norm() == Approx(6.0));
    CHECK((w.behaviour.motion.waypoints[1] - w.behaviour.motion.waypoints[0]).norm() == Approx(2.0));
    const double turn = std::atan2(w.behaviour.motion.waypoints[0].y() - w.shape.center.y(),
                                   w.behaviour.motion.waypoints[0].x() - w.shape.center.x());
    CHECK(std::abs(rad2deg(turn) - 90.0) <= 30.0 + 1e-9);
    const auto& h = s.obstacles[2];
    const Vec2 hd = h.shape.vertices[0] - base().obstacles[2].shape.vertices[0];
    CHECK(std::abs(hd.x()) == 1.0);
    CHECK(std::abs(hd.y()) == 1.0);
    CHECK(h.shape.center - base().obstacles[2].shape.center == hd);
  }
  CHECK(times == std::set<double>{1, 2, 4});
}

TEST_CASE("adding a randomize entry leaves the other draws unchanged", "[randomize]") {
  Scenario fewer = base();
  fewer.randomize.erase(fewer.randomize.begin() + 1);  // drop trigger_time
  for (int t = 0; t < 10; ++t) {
    const Scenario a = draw_trial(base(), 5, t), b = draw_trial(fewer, 5, t);
    CHECK(a.obstacles[0].behaviour.triggers[0].distance == b.obstacles[0].behaviour.triggers[0].distance);
    CHECK(a.obstacles[0].behaviour.motion.speed == b.obstacles[0].behaviour.motion.speed);
    CHECK(a.obstacles[1].shape.center == b.obstacles[1].shape.center);
    CHECK(b.obstacles[0].behaviour.triggers[1].time == 3.0);
  }
}

TEST_CASE("a scenario without randomize is drawn unchanged", "[randomize]") {
  Scenario s = base();
  s.randomize.clear();
  const Scenario d = draw_trial(s, 1, 0);
  CHECK(d.obstacles[0].behaviour.triggers[0].distance == 4.0);
  CHECK(d.obstacles[1].shape.center == Vec2(5, -3));
}
