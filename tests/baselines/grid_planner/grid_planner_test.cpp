// The pieces `astar` and `dstar` share: the fixed occupancy grid, the
// shortcut, the path-to-trajectory conversion, and the closed loop they
// share beyond every planner's conformance (tests/sim/planner_conformance_test.cpp):
// replanning as the scans come in, and calling an unreachable goal infeasible.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "baselines/grid_planner/grid_planner_map.hpp"
#include "baselines/grid_planner/path_to_trajectory.hpp"
#include "common/error.hpp"
#include "sim/trial.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/trial_checks.hpp"

using namespace ranav;

namespace {

/// A scan from `origin` of a wall segment x = wall_x, |y| <= half, 1 deg rays, range 10.
Scan wall_scan(const Vec2& origin, double wall_x, double half) {
  Scan s;
  s.origin = origin;
  s.range_max = 10.0;
  for (int k = 0; k < 360; ++k) {
    ScanRay r;
    r.angle = k * 3.14159265358979323846 / 180.0;
    const Vec2 d(std::cos(r.angle), std::sin(r.angle));
    r.range = s.range_max;
    if (d.x() > 1e-9) {
      const double t = (wall_x - origin.x()) / d.x();
      const double y = origin.y() + t * d.y();
      if (t < s.range_max && std::abs(y) <= half) {
        r.range = t;
        r.hit = true;
      }
    }
    r.point = origin + d * r.range;
    s.rays.push_back(r);
  }
  return s;
}

}  // namespace

TEST_CASE("the grid map inflates scanned obstacles by the planning radius and reports the changed cells",
          "[grid_planner]") {
  GridPlannerMap map(Vec2(-2, -6), Vec2(12, 6), 0.1, 0.5, 0.3, 1'000'000, OccupancyParams());
  const Scan scan = wall_scan(Vec2(0, 0), 5.05, 2.0);
  const std::vector<CellChange> changes = map.update(scan);
  REQUIRE_FALSE(changes.empty());
  for (const CellChange& c : changes) CHECK(c.value == LocalOccupancyMap::kOccupied);
  // The wall's cells are at x in [5.0, 5.1): blocked from 4.55 to 5.55 by the 0.5 m radius.
  CHECK(map.blocked(map.cell_of(Vec2(5.05, 0.0))));
  CHECK(map.blocked(map.cell_of(Vec2(4.62, 0.0))));
  CHECK_FALSE(map.blocked(map.cell_of(Vec2(4.45, 0.0))));
  CHECK(map.in_collision(Vec2(4.82, 0.0)));
  CHECK_FALSE(map.in_collision(Vec2(4.65, 0.0)));  // inside the planning margin, outside the collision radius
  CHECK_FALSE(map.blocked(map.cell_of(Vec2(4.0, 0.0))));
  // The same scan again changes nothing.
  CHECK(map.update(scan).empty());
  // Unknown is free: behind the wall and beyond the range.
  CHECK_FALSE(map.blocked(map.cell_of(Vec2(6.5, 0.0))));
  CHECK_FALSE(map.blocked(map.cell_of(Vec2(11.0, 4.0))));
}

TEST_CASE("a grid map beyond its size limit is refused", "[grid_planner]") {
  CHECK_THROWS_AS(GridPlannerMap(Vec2(0, 0), Vec2(1000, 1000), 0.1, 0.5, 0.3, 1'000'000, OccupancyParams()),
                  InputError);
}

TEST_CASE("the shortcut keeps only points in sight of each other and never crosses a blocked cell",
          "[grid_planner]") {
  Grid2D<uint8_t> g(40, 40, 0.1, Vec2::Zero(), 0);
  for (int y = 0; y < 30; ++y) g(20, y) = 1;  // a wall from the bottom to y = 3 m
  // An L-shaped staircase path over the top of the wall.
  std::vector<Vec2> pts;
  for (int y = 5; y <= 32; ++y) pts.push_back(g.cell_center({5, y}));
  for (int x = 6; x <= 35; ++x) pts.push_back(g.cell_center({x, 32}));
  for (int y = 31; y >= 5; --y) pts.push_back(g.cell_center({35, y}));
  const std::vector<Vec2> s = shortcut_path(g, pts);
  CHECK(s.size() <= 4);
  CHECK(s.front() == pts.front());
  CHECK(s.back() == pts.back());
  for (size_t i = 1; i < s.size(); ++i) CHECK(segment_free(g, s[i - 1], s[i]));
  CHECK_FALSE(segment_free(g, pts.front(), pts.back()));
}

TEST_CASE("a path becomes a trajectory from the current state to rest at its end, within the limits",
          "[grid_planner]") {
  RobotLimits lim;
  lim.v_max = 2.0;
  lim.a_max = 3.0;
  RobotState st;
  st.t = 4.0;
  st.p = Vec2(0, 0);
  st.v = Vec2(1.5, 0.5);
  st.a = Vec2(0.5, 0.0);
  const std::vector<Vec2> path = {Vec2(0, 0), Vec2(5, 0), Vec2(5, 4), Vec2(9, 8)};  // a right angle, then 45 deg
  PathTrajectoryParams p;
  const UniformBspline traj = path_to_trajectory(path, st, lim, p);
  CHECK(traj.start_time() == 4.0);
  // From the robot's state (its velocity divided by the reallocation ratio,
  // a few per cent), to rest at the end of the path.
  CHECK((traj.position(4.0) - st.p).norm() < 0.01);
  CHECK((traj.velocity(4.0) - st.v).norm() < 0.1 * st.v.norm());
  CHECK((traj.acceleration(4.0) - st.a).norm() < 0.2 * st.a.norm());
  CHECK((traj.position(traj.end_time()) - path.back()).norm() < 0.01);
  CHECK(traj.velocity(traj.end_time()).norm() < 1e-3);
  CHECK(traj.max_velocity() <= lim.v_max * (1 + p.limit_tolerance) + 1e-9);
  CHECK(traj.max_acceleration() <= lim.a_max * (1 + p.limit_tolerance) + 1e-9);
  // Corners are rounded inside the allowed deviation (plus a little fit error).
  double worst = 0.0;
  for (double t = traj.start_time(); t <= traj.end_time(); t += 0.01) {
    const Vec2 q = traj.position(t);
    double d = 1e9;
    for (size_t i = 1; i < path.size(); ++i) {
      const Vec2 ab = path[i] - path[i - 1];
      const double u = std::clamp((q - path[i - 1]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (q - (path[i - 1] + ab * u)).norm());
    }
    worst = std::max(worst, d);
  }
  INFO("largest distance from the path " << worst);
  CHECK(worst < p.corner_deviation_m + 0.1);
  // A one-point path: braking to rest there.
  const UniformBspline stop = path_to_trajectory({Vec2(0, 0)}, st, lim, p);
  CHECK((stop.position(stop.end_time()) - Vec2(0, 0)).norm() < 0.01);
  CHECK(stop.velocity(stop.end_time()).norm() < 1e-3);
  CHECK(stop.max_velocity() <= lim.v_max * (1 + p.limit_tolerance) + 1e-9);
  CHECK(stop.max_acceleration() <= lim.a_max * (1 + p.limit_tolerance) + 1e-9);
}

TEST_CASE("the grid planners replan as they fly and call a goal inside a building infeasible",
          "[grid_planner][trial]") {
  for (const std::string planner : {"astar", "dstar"}) {
    for (const Scenario& s : {test::wall_scene("grid_wall"), test::gap_scene("grid_gap"),
                              test::single_object_scene("grid_person", SemanticClass::Person, "person")}) {
      const TrialRecord r = run_trial(s, planner, 0, TrialOptions{});
      INFO(test::describe_record(r));
      CHECK(r.outcome == Outcome::Success);
      CHECK(r.replans > 1);
    }
    const TrialRecord r = run_trial(test::goal_in_building_scene("grid_goal_in_building"), planner, 0, TrialOptions{});
    INFO(test::describe_record(r));
    CHECK(r.outcome == Outcome::Failure);
    CHECK_THAT(r.message, Catch::Contains("infeasible"));
  }
}
