// The rebound back-end: a straight spline through an obstacle comes out
// collision-free, at dist0 from the anchor planes, within the limits.
#include <catch2/catch.hpp>

#include "local_planner_test_util.hpp"
#include "planning/rebound_optimizer.hpp"

using namespace ranav;

TEST_CASE("rebound pushes a spline out of an obstacle to about dist0", "[planning][rebound]") {
  const Vec2 c(5.0, 0.3);
  const double radius = 1.0;
  const OccupancyGrid g = test::disc_grid(c, radius);
  UniformBspline s = test::straight_spline(10.0);
  ReboundParams rp;
  AnchorPairParams ap;
  ap.check_fraction = 1.0;
  ReboundOptimizer opt(rp, ap);
  ReboundProblem prob;
  prob.grid = &g;
  const Vec2 p0 = s.position(s.start_time()), p1 = s.position(s.end_time());
  const ReboundResult r = opt.optimize(s, prob);
  INFO("rebounds " << r.rebounds << " doublings " << r.doublings << " reallocations "
                   << r.reallocations << " status " << to_string(r.status));
  REQUIRE(r.status == ReboundStatus::Ok);
  CHECK_FALSE(opt.spline_collides(s, g));
  const double d = test::min_distance(s, c) - radius;
  INFO("distance from the obstacle surface " << d);
  CHECK(d >= 0.5 * rp.optimizer.dist0);
  WARN("rebound: distance from the surface " << d << " m, rebounds " << r.rebounds);
  // The ends did not move: the start only as far as the refinement's
  // least-squares refit lets it (EGO does not pin it; pinned: exactly).
  CHECK((s.position(s.start_time()) - p0).norm() < 1e-3);
  CHECK((s.position(s.end_time()) - p1).norm() < 0.05);
  CHECK(s.max_velocity(16) <= 1.05 * prob.v_max);
  CHECK(s.max_acceleration() <= 1.05 * prob.a_max);
}

TEST_CASE("pin_start_state makes the spline start at the given state", "[planning][rebound]") {
  UniformBspline s = test::straight_spline(4.0);
  ControlPoints q = s.control_points();
  const Vec2 p(0.1, -0.2), v(1.5, 0.3), a(-0.5, 2.0);
  pin_start_state(q, s.ts(), p, v, a);
  const UniformBspline t(q, s.ts(), 0.0);
  CHECK((t.position(0.0) - p).norm() < 1e-12);
  CHECK((t.velocity(0.0) - v).norm() < 1e-12);
  CHECK((t.acceleration(0.0) - a).norm() < 1e-12);
}

TEST_CASE("a spline that cannot leave the obstacle fails the plan", "[planning][rebound]") {
  // The end is inside a wall that spans the whole grid: no guide path exists.
  OccupancyGrid g(400, 200, 0.1, Vec2(-5, -10), 0);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if (std::abs(g.cell_center({x, y}).x() - 5.0) < 0.3) g(x, y) = 1;
  UniformBspline s = test::straight_spline(10.0);
  ReboundOptimizer opt{ReboundParams{}, AnchorPairParams{}};
  ReboundProblem prob;
  prob.grid = &g;
  const ReboundResult r = opt.optimize(s, prob);
  CHECK(r.status != ReboundStatus::Ok);
}

TEST_CASE("with a pinned start the refinement keeps the start exactly", "[planning][rebound]") {
  const OccupancyGrid g = test::disc_grid(Vec2(5.0, 0.3), 1.0);
  UniformBspline s = test::straight_spline(10.0);
  ReboundParams rp;
  rp.pin_start = true;
  AnchorPairParams ap;
  ap.check_fraction = 1.0;
  ReboundOptimizer opt(rp, ap);
  ReboundProblem prob;
  prob.grid = &g;
  const TrajectoryPoint p0 = s.sample(s.start_time());
  const ReboundResult r = opt.optimize(s, prob);
  REQUIRE(r.status == ReboundStatus::Ok);
  REQUIRE(r.reallocations == 1);
  const TrajectoryPoint p1 = s.sample(s.start_time());
  CHECK((p1.p - p0.p).norm() < 1e-9);
  CHECK((p1.v - p0.v).norm() < 1e-9);
}
