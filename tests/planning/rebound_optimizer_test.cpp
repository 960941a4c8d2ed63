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
  // The reallocation stretches time when its samples exceed v_max by 5 %;
  // between its samples, and after the refinement solve, which is not
  // checked again (EGO's order), the dense maximum can be a little higher:
  // 2.080 m/s here with the Nocedal-Wright search, 2.102 with Moré-Thuente,
  // 2.121 with EGO's march for p. The bound is the one the closed-loop
  // conformance test allows the released back end's reference (10 %).
  CHECK(s.max_velocity() <= 1.10 * prob.v_max);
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

TEST_CASE("the released check fails a plan that collides in its first knot interval at once",
          "[planning][rebound]") {
  // One blocked cell on the line a fifth of the way into the first interval,
  // where the three fixed control points hold the spline.
  UniformBspline s = test::straight_spline(10.0);
  const Vec2 p = s.position(s.start_time() + 0.2 * s.ts());
  OccupancyGrid g(400, 200, 0.1, Vec2(-5, -10), 0);
  const Cell c = g.world_to_cell(p);
  g(c.x, c.y) = 1;
  ReboundParams rp;
  rp.post_check = "examined";
  ReboundOptimizer examined(rp, AnchorPairParams{});
  rp.post_check = "released";
  ReboundOptimizer released(rp, AnchorPairParams{});
  CHECK(released.first_hit(s, g) <= s.ts());
  ReboundProblem prob;
  prob.grid = &g;
  UniformBspline a = s, b = s;
  const ReboundResult ra = examined.optimize(a, prob);
  const ReboundResult rb = released.optimize(b, prob);
  CHECK(rb.status == ReboundStatus::CollisionAtStart);
  CHECK(rb.doublings == 0);
  // The examined check repairs with lambda_c doubled before it gives up.
  CHECK(ra.status == ReboundStatus::CollisionAfterRebound);
  CHECK(ra.doublings == rp.max_collision_doublings);
}

TEST_CASE("the released check samples the first two thirds of the spline only", "[planning][rebound]") {
  const UniformBspline s = test::straight_spline(10.0);
  const double T = s.end_time() - s.start_time();
  ReboundParams rp;
  rp.post_check = "released";
  const ReboundOptimizer released(rp, AnchorPairParams{});
  const OccupancyGrid late = test::disc_grid(s.position(s.start_time() + 0.8 * T), 0.2);
  CHECK(released.first_hit(s, late) < 0.0);
  const OccupancyGrid early = test::disc_grid(s.position(s.start_time() + 0.5 * T), 0.2);
  const double hit = released.first_hit(s, early);
  CHECK(hit > 0.4 * T);
  CHECK(hit < 0.5 * T);
}

TEST_CASE("a rebound solve that ends in a solver error fails the plan as released",
          "[planning][rebound]") {
  // A curvature constant no step can meet: the first line search fails.
  const OccupancyGrid g = test::disc_grid(Vec2(5.0, 0.3), 1.0);
  ReboundParams rp;
  rp.optimizer.lbfgs_wolfe = 1e-6;
  rp.optimizer.lbfgs_max_linesearch = 1;
  ReboundProblem prob;
  prob.grid = &g;
  rp.solver_error = "fail_plan";
  UniformBspline a = test::straight_spline(10.0);
  CHECK(ReboundOptimizer(rp, AnchorPairParams{}).optimize(a, prob).status == ReboundStatus::SolverError);
  rp.solver_error = "keep_best";
  UniformBspline b = test::straight_spline(10.0);
  CHECK(ReboundOptimizer(rp, AnchorPairParams{}).optimize(b, prob).status != ReboundStatus::SolverError);
}
