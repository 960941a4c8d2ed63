// EGO's global reference: a quintic for a short line, minimum snap through
// 4 m waypoints for a long one, timed at v_max with doubled end pieces.
#include <catch2/catch.hpp>

#include "planning/global_reference.hpp"

using namespace ranav;

TEST_CASE("a short global reference is one rest-to-rest quintic of four times L / v_max",
          "[planning][global]") {
  const GlobalReference g(Vec2(1, 1), Vec2(4, 1), 2.0);  // 3 m at 2 m/s: T = 4 x 1.5 s
  CHECK(g.duration() == Approx(6.0));
  CHECK(g.distance(g.duration()) == Approx(3.0));
  // A rest-to-rest quintic peaks at 15/8 of the mean speed, half-way.
  CHECK(g.speed(3.0) == Approx(1.875 * 3.0 / 6.0));
  CHECK(g.distance(3.0) == Approx(1.5));
  CHECK(g.speed(0.0) == Approx(0.0).margin(1e-12));
}

TEST_CASE("a long global reference is the minimum-snap profile through its waypoints",
          "[planning][global]") {
  const double L = 20.0, v = 2.0;
  const GlobalReference g(Vec2(0, 0), Vec2(0, L), v);
  // floor(20 / 4) + 1 = 6 pieces of 10/3 m, 5/3 s each, the first and last 10/3 s.
  const int K = 6;
  std::vector<double> T(K, (L / K) / v);
  T.front() *= 2;
  T.back() *= 2;
  double t = 0.0;
  for (int k = 0; k < K; ++k) {
    CHECK(g.distance(t) == Approx(L * k / K));
    t += T[k];
  }
  CHECK(g.duration() == Approx(t));
  // Symmetric in time, at rest at both ends.
  for (double f : {0.1, 0.3, 0.45}) CHECK(g.speed(f * t) == Approx(g.speed((1 - f) * t)));
  CHECK(g.speed(t) == Approx(0.0).margin(1e-12));
  // Optimal: moving any interior speed or acceleration raises the snap cost.
  const auto cost = [&](const std::vector<double>& vs, const std::vector<double>& as) {
    double c = 0.0;
    for (int k = 0; k < K; ++k)
      c += quintic_snap_cost(T[k], L * k / K, vs[k], as[k], L * (k + 1) / K, vs[k + 1], as[k + 1]);
    return c;
  };
  const std::vector<double> vs = g.waypoint_speeds(), as = g.waypoint_accelerations();
  const double best = cost(vs, as);
  CHECK(best == Approx(g.snap_cost()));
  for (int k = 1; k < K; ++k)
    for (double d : {-0.05, 0.05}) {
      std::vector<double> v2 = vs, a2 = as;
      v2[k] += d;
      CHECK(cost(v2, as) > best);
      a2[k] += d;
      CHECK(cost(vs, a2) > best);
    }
  // The velocity where the reference reaches 10 m points along the line.
  const Vec2 vel = g.velocity_at_distance(10.0, 0.01);
  CHECK(vel.x() == Approx(0.0).margin(1e-12));
  CHECK(vel.y() == Approx(g.speed(0.5 * t)).epsilon(0.02));
}

TEST_CASE("the random retry's via derivatives minimise the two pieces' snap", "[planning][global]") {
  // One axis: from rest at 0 through 3 at the joint to 5 at 1 m/s, 1 s and 1.5 s.
  const double T1 = 1.0, T2 = 1.5, s0 = 0.0, v0 = 0.0, a0 = 0.0, s1 = 3.0, s2 = 5.0, v2 = 1.0;
  double v1 = 0.0, a1 = 0.0;
  min_snap_via(T1, T2, s0, v0, a0, s1, s2, v2, 0.0, v1, a1);
  const auto cost = [&](double v, double a) {
    return quintic_snap_cost(T1, s0, v0, a0, s1, v, a) + quintic_snap_cost(T2, s1, v, a, s2, v2, 0.0);
  };
  const double best = cost(v1, a1);
  for (double d : {-0.01, 0.01}) {
    CHECK(cost(v1 + d, a1) > best);
    CHECK(cost(v1, a1 + d) > best);
  }
  // A 6 m global reference at 2 m/s is two pieces of 3 s through the middle:
  // the same problem, at rest at both ends, symmetric (no acceleration there).
  const GlobalReference g(Vec2(0, 0), Vec2(6, 0), 2.0);
  REQUIRE(g.waypoint_speeds().size() == 3);
  min_snap_via(3.0, 3.0, 0.0, 0.0, 0.0, 3.0, 6.0, 0.0, 0.0, v1, a1);
  CHECK(v1 == Approx(g.waypoint_speeds()[1]));
  CHECK(a1 == Approx(0.0).margin(1e-9));
}
