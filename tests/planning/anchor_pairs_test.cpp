// EGO's {p, v} anchor pairs: p on the obstacle surface, v towards free space.
#include <catch2/catch.hpp>

#include "local_planner_test_util.hpp"
#include "planning/anchor_pairs.hpp"

using namespace ranav;

namespace {

/// Blocks a closed ring of wall, radii 0.6 to 1.0 m, around `c`.
void add_ring(OccupancyGrid& g, const Vec2& c) {
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      const double r = (g.cell_center({x, y}) - c).norm();
      if (r >= 0.6 && r <= 1.0) g(x, y) = 1;
    }
}

/// A passable disc at x = 5 and a closed ring around (9, 0), whose inside
/// is free but no guide path reaches.
OccupancyGrid disc_and_ring() {
  OccupancyGrid g = test::disc_grid(Vec2(5.0, 0.3), 1.0);
  add_ring(g, Vec2(9.0, 0.0));
  return g;
}

}  // namespace

TEST_CASE("anchor pairs put p on the obstacle surface and v towards the guide path",
          "[planning][anchors]") {
  const Vec2 c(5.0, 0.3);
  const double radius = 1.0;
  const OccupancyGrid g = test::disc_grid(c, radius);
  const UniformBspline s = test::straight_spline(12.0);
  const ControlPoints& q = s.control_points();
  AnchorPairParams ap;
  ap.check_fraction = 1.0;
  ap.segmentation = "control_points";  // the points inside the run only (edges: tested below)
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

TEST_CASE("with rebound_runs=keep a run without a guide path fails the plan, or goes without pairs beside the others",
          "[planning][anchors]") {
  const OccupancyGrid g = disc_and_ring();
  const UniformBspline s = test::straight_spline(14.0);
  const ControlPoints& q = s.control_points();
  AnchorPairParams ap;
  ap.check_fraction = 1.0;
  ap.rebound_runs = "keep";  // the rule guide_failure acts under
  ap.guide_failure = "fail_plan";
  AnchorPairs pairs;
  CHECK_FALSE(AnchorPairBuilder(ap).build(q, g, pairs));
  ap.guide_failure = "keep_pairs";
  pairs.clear();
  REQUIRE(AnchorPairBuilder(ap).build(q, g, pairs));
  int near_disc = 0, near_ring = 0;
  for (int i = 0; i < q.cols(); ++i) {
    if (std::abs(q(0, i) - 5.0) < 1.0) near_disc += static_cast<int>(pairs[i].size());
    if (std::abs(q(0, i) - 9.0) < 1.1) near_ring += static_cast<int>(pairs[i].size());
  }
  CHECK(near_disc > 0);
  CHECK(near_ring == 0);
}

TEST_CASE("released EGO's guide A* cuts the corners of a wall of diagonal cells", "[planning][anchors]") {
  // A diamond of single cells around (9, 0), joined only at their corners:
  // closed to a search that does not cut corners, open to one that does.
  OccupancyGrid g = test::disc_grid(Vec2(5.0, 0.3), 1.0);
  const Cell c = g.world_to_cell(Vec2(9.0, 0.0));
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) g(x, y) = std::abs(x - c.x) + std::abs(y - c.y) == 8 ? 1 : 0;
  const UniformBspline s = test::straight_spline(14.0);
  const ControlPoints& q = s.control_points();
  int with_pairs[2] = {0, 0};
  for (const bool cut : {false, true}) {
    AnchorPairParams ap;
    ap.check_fraction = 1.0;
    ap.guide_corner_cutting = cut;
    ap.rebound_runs = "keep";  // a run without a guide path goes without pairs
    // EGO's one-edge corner case gives no pair when the guide path crosses
    // the edge within 1 cm of its middle, as the cut corner here does.
    ap.pair_copies = "nearest";
    AnchorPairs pairs;
    REQUIRE(AnchorPairBuilder(ap).build(q, g, pairs));
    for (int i = 0; i < q.cols(); ++i) with_pairs[cut] += pairs[i].empty() ? 0 : 1;
  }
  CHECK(with_pairs[0] == 0);  // keep_pairs: the runs without a guide path go without pairs
  CHECK(with_pairs[1] > 0);
}

TEST_CASE("EGO's edge segmentation finds an obstacle between control points and merges close runs",
          "[planning][anchors]") {
  const UniformBspline s = test::straight_spline(12.0);
  const ControlPoints& q = s.control_points();
  // A thin wall at x = 5.0 .. 5.1 that no control point lands in (they sit at
  // multiples of about 0.4 m, none in the wall).
  OccupancyGrid wall(400, 200, 0.1, Vec2(-5, -10), 0);
  for (int y = 0; y < wall.height(); ++y) wall(100, y) = 0;
  for (int y = 80; y < 120; ++y) wall(100, y) = 1;  // x in [5.0, 5.1), y in [-2, 2)
  int inside = 0;
  for (int i = 0; i < q.cols(); ++i) inside += is_blocked(wall, q.col(i)) ? 1 : 0;
  REQUIRE(inside == 0);
  CHECK(find_collision_segments(q, wall, kBsplineDegree, static_cast<int>(q.cols()) - 4).empty());
  const auto segs = find_edge_segments(q, wall, kBsplineDegree, static_cast<int>(q.cols()) - 4, 0.05);
  REQUIRE(segs.size() == 1);
  CHECK(q(0, segs[0].in) < 5.0);
  CHECK(q(0, segs[0].out) > 5.1);
  CHECK(segs[0].out - segs[0].in == 1);
  // EGO's corner case for a run of one edge: both ends meet the guide path
  // round the wall where the plane through the edge's middle crosses it, on
  // the same side.
  {
    AnchorPairParams edge_params;
    edge_params.check_fraction = 1.0;
    AnchorPairs thin;
    REQUIRE(AnchorPairBuilder(edge_params).build(q, wall, thin));
    REQUIRE(thin[segs[0].in].size() == 1);
    REQUIRE(thin[segs[0].out].size() == 1);
    CHECK(thin[segs[0].in][0].v.y() * thin[segs[0].out][0].v.y() > 0.0);
    CHECK(std::abs(thin[segs[0].in][0].v.y()) > 0.9);
  }
  // A second wall one cell behind the first, sampled every cell: at most two
  // free samples between them, one run.
  OccupancyGrid two = wall;
  for (int y = 80; y < 120; ++y) two(102, y) = 1;  // x in [5.2, 5.3)
  CHECK(find_edge_segments(q, two, kBsplineDegree, static_cast<int>(q.cols()) - 4, 0.1).size() == 1);
  // Far apart (1.4 m of free samples): two runs.
  OccupancyGrid apart = wall;
  for (int y = 80; y < 120; ++y) apart(115, y) = 1;  // x in [6.5, 6.6)
  CHECK(find_edge_segments(q, apart, kBsplineDegree, static_cast<int>(q.cols()) - 4, 0.1).size() == 2);
  // Round a disc, the run's bounding free points get pairs too (the points
  // without their own intersection copy a neighbour's); by points they get none.
  const OccupancyGrid disc = test::disc_grid(Vec2(5.0, 0.3), 1.0);
  const auto runs = find_edge_segments(q, disc, kBsplineDegree, static_cast<int>(q.cols()) - 4, 0.05);
  REQUIRE(runs.size() == 1);
  CHECK_FALSE(is_blocked(disc, q.col(runs[0].in)));
  CHECK_FALSE(is_blocked(disc, q.col(runs[0].out)));
  AnchorPairParams ap;
  ap.check_fraction = 1.0;
  ap.segmentation = "control_points";
  AnchorPairs by_points, by_edges;
  REQUIRE(AnchorPairBuilder(ap).build(q, disc, by_points));
  ap.segmentation = "polygon_edges";
  REQUIRE(AnchorPairBuilder(ap).build(q, disc, by_edges));
  for (int j = runs[0].in; j <= runs[0].out; ++j) CHECK(by_edges[j].size() == 1);
  CHECK(by_points[runs[0].in].empty());
  CHECK(by_points[runs[0].out].empty());
}

TEST_CASE("a rebound pairs the new points only, or as released the whole run they are in",
          "[planning][anchors]") {
  const OccupancyGrid g = test::disc_grid(Vec2(5.0, 0.3), 1.0);
  const UniformBspline s = test::straight_spline(12.0);
  const ControlPoints& q = s.control_points();
  const auto runs = find_collision_segments(q, g, kBsplineDegree, static_cast<int>(q.cols()) - 4);
  REQUIRE(runs.size() == 1);
  const CollisionSegment run = runs[0];
  REQUIRE(run.out - run.in >= 4);  // at least three blocked points
  // Only the run's middle point is new (the others are accounted for).
  std::vector<char> only_new(q.cols(), 0);
  const int mid = (run.in + run.out) / 2;
  only_new[mid] = 1;
  AnchorPairParams ap;
  ap.check_fraction = 1.0;
  ap.new_pairs = "new_points";
  AnchorPairs ours, released;
  REQUIRE(AnchorPairBuilder(ap).build(q, g, ours, nullptr, &only_new));
  ap.new_pairs = "released";
  REQUIRE(AnchorPairBuilder(ap).build(q, g, released, nullptr, &only_new));
  for (int j = 0; j < q.cols(); ++j) {
    INFO("control point " << j << ", run " << run.in << ".." << run.out);
    CHECK(ours[j].size() == (j == mid ? 1u : 0u));
    CHECK(released[j].size() == (j >= run.in && j <= run.out ? 1u : 0u));
  }
  // A run without a new point gets nothing either way.
  std::vector<char> none(q.cols(), 0);
  AnchorPairs empty;
  int added = -1;
  REQUIRE(AnchorPairBuilder(ap).build(q, g, empty, &added, &none));
  CHECK(added == 0);
}

TEST_CASE("a rebound's run into a closed ring goes without pairs, or as released is joined to the next",
          "[planning][anchors]") {
  // A closed ring of wall around (9, 0): the spline enters it through one
  // wall and leaves through the other, the points inside are free.
  OccupancyGrid g = test::disc_grid(Vec2(5.0, 0.3), 1.0);
  g.fill(0);
  add_ring(g, Vec2(9.0, 0.0));
  const UniformBspline s = test::straight_spline(14.0);
  const ControlPoints& q = s.control_points();
  const auto runs = find_collision_segments(q, g, kBsplineDegree, static_cast<int>(q.cols()) - 4);
  REQUIRE(runs.size() == 2);  // in through one wall, out through the other
  const std::vector<char> all_new(q.cols(), 1);
  int added[2] = {-1, -1};
  for (const std::string how : {"keep", "released"}) {
    AnchorPairParams ap;
    ap.check_fraction = 1.0;
    ap.new_pairs = "released";
    ap.rebound_runs = how;
    AnchorPairs pairs;
    REQUIRE(AnchorPairBuilder(ap).build(q, g, pairs, &added[how == "released"], &all_new));
  }
  // Neither run alone has a guide path (one end is inside the ring); joined,
  // the run from outside to outside goes round it.
  CHECK(added[0] == 0);
  CHECK(added[1] >= runs[1].out - runs[0].in + 1);
}

TEST_CASE("EGO's last run without a guide path: dropped in a rebound, no pair at all in a first build",
          "[planning][anchors]") {
  const OccupancyGrid g = disc_and_ring();  // the spline ends inside the ring
  const UniformBspline s = test::straight_spline(9.0);
  const ControlPoints& q = s.control_points();
  REQUIRE(find_collision_segments(q, g, kBsplineDegree, static_cast<int>(q.cols()) - 4).size() == 2);
  const std::vector<char> all_new(q.cols(), 1);
  const auto built = [&](const std::string& how, const std::vector<char>* only_new) {
    AnchorPairParams ap;
    ap.check_fraction = 1.0;
    ap.rebound_runs = how;
    ap.segmentation = "control_points";  // the two runs above in the first build too
    AnchorPairs pairs;
    int added = -1;
    REQUIRE(AnchorPairBuilder(ap).build(q, g, pairs, &added, only_new));
    return added;
  };
  CHECK(built("keep", nullptr) > 0);       // the disc's run keeps its pairs
  CHECK(built("released", nullptr) == 0);  // EGO's initControlPoints returns before pairing
  CHECK(built("released", &all_new) > 0);  // its rebound drops the last run only
}

namespace {

/// A wall across the path, one cell thick, between y = -1 and 1 at `x`.
void add_wall(OccupancyGrid& g, double x) {
  const int cx = g.world_to_cell(Vec2(x, 0.0)).x;
  for (int y = 90; y < 110; ++y) g(cx, y) = 1;
}

}  // namespace

TEST_CASE("EGO moves apart the ends of two runs that share a free point, so neither pairs it",
          "[planning][anchors]") {
  const UniformBspline s = test::straight_spline(12.0);
  const ControlPoints& q = s.control_points();
  // Two thin walls on either side of Q_k, in the edges (Q_k-1, Q_k) and (Q_k, Q_k+1).
  const int k = 12;
  OccupancyGrid g(400, 200, 0.1, Vec2(-5, -10), 0);
  add_wall(g, q(0, k - 1) + 0.12);
  add_wall(g, q(0, k + 1) - 0.12);
  const auto runs = find_edge_segments(q, g, kBsplineDegree, static_cast<int>(q.cols()) - 4, 0.05);
  REQUIRE(runs.size() == 2);
  REQUIRE(runs[0].out == k);
  REQUIRE(runs[1].in == k);
  const auto build = [&](const std::string& ends, const std::string& copies) {
    AnchorPairParams ap;
    ap.check_fraction = 1.0;
    ap.run_ends = ends;
    ap.pair_copies = copies;
    AnchorPairs pairs;
    REQUIRE(AnchorPairBuilder(ap).build(q, g, pairs));
    return pairs;
  };
  const AnchorPairs shared = build("shared", "nearest");
  const AnchorPairs apart = build("released", "nearest");
  CHECK(shared[k].size() == 2);  // one pair from each run
  CHECK(apart[k].empty());
  // The outer ends are paired alike: the guide searches kept their ends.
  for (int j : {k - 1, k + 1}) {
    REQUIRE(shared[j].size() == 1);
    REQUIRE(apart[j].size() == 1);
    CHECK(shared[j][0].p == apart[j][0].p);
    CHECK(shared[j][0].v == apart[j][0].v);
  }
  // With EGO's corner case the second run's first end, Q_k, is its own p.
  const AnchorPairs released = build("released", "released");
  REQUIRE(released[k].size() == 1);
  CHECK(released[k][0].p == q.col(k));
  REQUIRE(released[k + 1].size() == 1);
  CHECK(released[k + 1][0].v == released[k][0].v);  // the second end copies the first
}

TEST_CASE("EGO's rebound scan resumes two points after a run, missing a one-point run behind it",
          "[planning][anchors]") {
  const UniformBspline s = test::straight_spline(12.0);
  const ControlPoints& q = s.control_points();
  OccupancyGrid g(400, 200, 0.1, Vec2(-5, -10), 0);
  // Q_10 and Q_11 blocked, Q_12 free, Q_13 blocked, Q_14 free.
  for (int j : {10, 11, 13}) g[g.world_to_cell(q.col(j))] = 1;
  const int last = static_cast<int>(q.cols()) - 4;
  const auto every = find_collision_segments(q, g, kBsplineDegree, last, nullptr, 1);
  REQUIRE(every.size() == 2);
  CHECK(every[1].in == 12);
  CHECK(every[1].out == 14);
  const auto released = find_collision_segments(q, g, kBsplineDegree, last, nullptr, 2);
  REQUIRE(released.size() == 1);
  CHECK(released[0].in == 9);
  CHECK(released[0].out == 12);
}

TEST_CASE("EGO's chain copies: after the last crossing a run's points copy that crossing's pair",
          "[planning][anchors]") {
  // Round a disc, the run's free end after the last inner point copies that
  // point's pair in both modes, and the first free end copies its right
  // neighbour's; the chain and the nearest pair agree when every inner point
  // has its own crossing.
  const OccupancyGrid disc = test::disc_grid(Vec2(5.0, 0.3), 1.0);
  const UniformBspline s = test::straight_spline(12.0);
  const ControlPoints& q = s.control_points();
  const auto runs = find_edge_segments(q, disc, kBsplineDegree, static_cast<int>(q.cols()) - 4, 0.05);
  REQUIRE(runs.size() == 1);
  AnchorPairParams ap;
  ap.check_fraction = 1.0;
  AnchorPairs nearest, chain;
  REQUIRE(AnchorPairBuilder(ap).build(q, disc, nearest));
  ap.pair_copies = "released";
  REQUIRE(AnchorPairBuilder(ap).build(q, disc, chain));
  const int in = runs[0].in, out = runs[0].out;
  REQUIRE(chain[out].size() == 1);
  CHECK(chain[out][0].p == chain[out - 1][0].p);
  REQUIRE(chain[in].size() == 1);
  CHECK(chain[in][0].p == chain[in + 1][0].p);
  for (int j = in; j <= out; ++j) {
    REQUIRE(nearest[j].size() == 1);
    CHECK(nearest[j][0].p == chain[j][0].p);
  }
}

TEST_CASE("EGO's examined end is N - 3 - (N - 6) / 3 in integers, below floor(2N/3) for some N",
          "[planning][anchors]") {
  AnchorPairParams ap;
  ap.examined_end = "fraction";
  const AnchorPairBuilder fraction(ap);
  ap.examined_end = "released";
  const AnchorPairBuilder released(ap);
  CHECK(fraction.last_checked(15) == 10);
  CHECK(released.last_checked(15) == 9);
  CHECK(fraction.last_checked(20) == 13);
  CHECK(released.last_checked(20) == 13);
  CHECK(fraction.last_checked(30) == 20);
  CHECK(released.last_checked(30) == 19);
  CHECK(released.last_checked(7) == 3);  // never past the last free point, N - 4
  ap.check_fraction = 1.0;  // everything up to the last free point
  CHECK(AnchorPairBuilder(ap).last_checked(30) == 26);
}

TEST_CASE("EGO's rebound scan starts at Q2 and searches a run's free start backwards",
          "[planning][anchors]") {
  // Control points 0.4 m apart along x (a plan under way), Q2 and Q3 in
  // single blocked cells, Q1 and Q4 free.
  ControlPoints q(2, 16);
  for (int j = 0; j < q.cols(); ++j) q.col(j) = Vec2(0.4 * j + 0.05, 0.05);
  OccupancyGrid g(400, 200, 0.1, Vec2(-5, -10), 0);
  for (int j : {2, 3}) g[g.world_to_cell(q.col(j))] = 1;
  const int last = static_cast<int>(q.cols()) - 4;
  const auto ours = find_collision_segments(q, g, kBsplineDegree, last);
  REQUIRE(ours.size() == 1);
  CHECK(ours[0].in == 2);  // blocked: no guide path can start there
  const auto released = find_collision_segments(q, g, kBsplineDegree - 1, last, nullptr, 2, true);
  REQUIRE(released.size() == 1);
  CHECK(released[0].in == 1);
  CHECK(released[0].out == 4);
  std::vector<char> only_new(q.cols(), 0);
  only_new[3] = 1;
  int added[2] = {-1, -1};
  for (const std::string start : {"free_points", "released"}) {
    AnchorPairParams ap;
    ap.rebound_scan_start = start;
    AnchorPairs pairs;
    REQUIRE(AnchorPairBuilder(ap).build(q, g, pairs, &added[start == "released"], &only_new));
  }
  CHECK(added[0] == 0);  // the run's guide search started in an obstacle
  CHECK(added[1] > 0);
}

TEST_CASE("EGO's march for p steps from the crossing and keeps p within a cell of the surface",
          "[planning][anchors]") {
  const Vec2 c(5.0, 0.3);
  const double radius = 1.0;
  const OccupancyGrid g = test::disc_grid(c, radius);
  const UniformBspline s = test::straight_spline(12.0);
  const ControlPoints& q = s.control_points();
  AnchorPairs from_point, released;
  AnchorPairParams ap;
  ap.check_fraction = 1.0;
  ap.pair_march = "from_point";
  REQUIRE(AnchorPairBuilder(ap).build(q, g, from_point));
  ap.pair_march = "released";
  REQUIRE(AnchorPairBuilder(ap).build(q, g, released));
  int differ = 0, paired = 0;
  for (int j = 0; j < q.cols(); ++j) {
    REQUIRE(released[j].size() == from_point[j].size());
    for (size_t k = 0; k < released[j].size(); ++k) {
      ++paired;
      const AnchorPair& p = released[j][k];
      CHECK(p.v == from_point[j][k].v);  // the same crossing, the same direction
      CHECK((p.p - c).norm() >= radius - 0.08);  // the disc's cells reach 0.07 m past its radius
      CHECK((p.p - c).norm() <= radius + 0.2);
      differ += (p.p - from_point[j][k].p).norm() > 1e-9 ? 1 : 0;
    }
  }
  REQUIRE(paired > 0);
  CHECK(differ > 0);
}

TEST_CASE("EGO's rebound scan starts a run only at a new point, so known points do not hide one",
          "[planning][anchors]") {
  ControlPoints q(2, 16);
  for (int j = 0; j < q.cols(); ++j) q.col(j) = Vec2(0.4 * j + 0.05, 0.05);
  OccupancyGrid g(400, 200, 0.1, Vec2(-5, -10), 0);
  // Q5, Q6 blocked and known (behind their pairs' planes), Q7 free, Q8 blocked and new.
  for (int j : {5, 6, 8}) g[g.world_to_cell(q.col(j))] = 1;
  std::vector<char> only_new(q.cols(), 0);
  only_new[8] = 1;
  const int last = static_cast<int>(q.cols()) - 4;
  // Every blocked run, resuming two points on: the known run ends at Q7 and
  // the scan goes on at Q9, past the new point.
  const auto every = find_collision_segments(q, g, kBsplineDegree - 1, last, nullptr, 2, true);
  REQUIRE(every.size() == 1);
  CHECK(every[0].in == 4);
  CHECK(every[0].out == 7);
  // EGO's scan passes the known points one by one and finds the new one.
  const auto released = find_collision_segments(q, g, kBsplineDegree - 1, last, nullptr, 2, true, &only_new);
  REQUIRE(released.size() == 1);
  CHECK(released[0].in == 7);
  CHECK(released[0].out == 9);
}
