// EGO's {p, v} anchor pairs: p on the obstacle surface, v towards free space.
#include <catch2/catch.hpp>

#include "local_planner_test_util.hpp"
#include "planning/anchor_pairs.hpp"

using namespace ranav;

TEST_CASE("anchor pairs put p on the obstacle surface and v towards the guide path",
          "[planning][anchors]") {
  const Vec2 c(5.0, 0.3);
  const double radius = 1.0;
  const OccupancyGrid g = test::disc_grid(c, radius);
  const UniformBspline s = test::straight_spline(12.0);
  const ControlPoints& q = s.control_points();
  AnchorPairParams ap;
  ap.check_fraction = 1.0;
  AnchorPairBuilder b(ap);
  AnchorPairs pairs;
  int added = 0;
  REQUIRE(b.build(q, g, pairs, &added));
  REQUIRE(added > 0);
  int colliding = 0;
  for (int i = 0; i < q.cols(); ++i) {
    const bool blocked = is_blocked(g, q.col(i));
    if (blocked && i >= kBsplineDegree) {
      ++colliding;
      REQUIRE(pairs[i].size() == 1);
    }
    for (const AnchorPair& p : pairs[i]) {
      CHECK(p.v.norm() == Approx(1.0));
      // p lies just outside the disc, within two cells of its surface
      CHECK((p.p - c).norm() >= radius);
      CHECK((p.p - c).norm() <= radius + 0.25);
      // the control point is behind the pair's plane (inside the obstacle side)
      CHECK((q.col(i) - p.p).dot(p.v) < 0.0);
      // v points out of the obstacle
      CHECK(p.v.dot((p.p - c).normalized()) > 0.0);
    }
  }
  CHECK(colliding > 0);
}

TEST_CASE("collision segments are bounded by free control points", "[planning][anchors]") {
  const OccupancyGrid g = test::disc_grid(Vec2(5.0, 0.0), 1.0);
  const UniformBspline s = test::straight_spline(12.0);
  const auto segs = find_collision_segments(s.control_points(), g, 3, s.num_control_points() - 4);
  REQUIRE(segs.size() == 1);
  const ControlPoints& q = s.control_points();
  CHECK_FALSE(is_blocked(g, q.col(segs[0].in)));
  CHECK_FALSE(is_blocked(g, q.col(segs[0].out)));
  for (int j = segs[0].in + 1; j < segs[0].out; ++j) CHECK(is_blocked(g, q.col(j)));
}
