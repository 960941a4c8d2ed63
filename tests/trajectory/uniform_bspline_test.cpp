#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "common/rng.hpp"
#include "trajectory/bspline_fit.hpp"
#include "trajectory/time_reallocation.hpp"
#include "trajectory/uniform_bspline.hpp"

using namespace ranav;

namespace {

ControlPoints random_points(RandomStream& rng, int n, double scale) {
  ControlPoints q(2, n);
  for (int i = 0; i < n; ++i) q.col(i) = Vec2(rng.uniform(-scale, scale), rng.uniform(-scale, scale));
  return q;
}

// Evaluates a uniform B-spline of degree 2 (three points per segment) or 1.
Vec2 quadratic_bspline(const ControlPoints& v, int k, double s) {
  return 0.5 * (1 - s) * (1 - s) * v.col(k) + 0.5 * (-2 * s * s + 2 * s + 1) * v.col(k + 1) +
         0.5 * s * s * v.col(k + 2);
}
Vec2 linear_bspline(const ControlPoints& a, int k, double s) {
  return (1 - s) * a.col(k) + s * a.col(k + 1);
}

}  // namespace

TEST_CASE("B-spline derivatives match central differences of the level below", "[bspline]") {
  RandomStream rng(7);
  const UniformBspline sp(random_points(rng, 9, 3.0), 0.3, 1.5);
  const double h = 1e-5;
  for (int trial = 0; trial < 50; ++trial) {
    // stay off the knots, where jerk jumps
    const int k = static_cast<int>(rng.index(sp.num_segments()));
    const double t = sp.start_time() + (k + rng.uniform(0.05, 0.95)) * sp.ts();
    const Vec2 v_fd = (sp.position(t + h) - sp.position(t - h)) / (2 * h);
    const Vec2 a_fd = (sp.velocity(t + h) - sp.velocity(t - h)) / (2 * h);
    const Vec2 j_fd = (sp.acceleration(t + h) - sp.acceleration(t - h)) / (2 * h);
    CHECK((sp.velocity(t) - v_fd).norm() <= 1e-6 * std::max(1.0, v_fd.norm()));
    CHECK((sp.acceleration(t) - a_fd).norm() <= 1e-6 * std::max(1.0, a_fd.norm()));
    CHECK((sp.jerk(t) - j_fd).norm() <= 1e-6 * std::max(1.0, j_fd.norm()));
  }
}

TEST_CASE("B-spline is C2 across knots and position interpolates the knot formula", "[bspline]") {
  RandomStream rng(8);
  const UniformBspline sp(random_points(rng, 8, 2.0), 0.25, -1.0);
  const auto knots = sp.knot_points();
  REQUIRE(static_cast<int>(knots.size()) == sp.num_control_points() - 2);
  for (int k = 0; k < static_cast<int>(knots.size()); ++k) {
    const double t = sp.start_time() + k * sp.ts();
    CHECK((sp.position(t) - knots[k]).norm() < 1e-12);
    if (k > 0 && k + 1 < static_cast<int>(knots.size())) {
      const double e = 1e-9;
      CHECK((sp.position(t - e) - sp.position(t + e)).norm() < 1e-7);
      CHECK((sp.velocity(t - e) - sp.velocity(t + e)).norm() < 1e-6);
      CHECK((sp.acceleration(t - e) - sp.acceleration(t + e)).norm() < 1e-5);
    }
  }
}

TEST_CASE("derivative control points (eq. 12) define the derivative splines", "[bspline]") {
  RandomStream rng(9);
  const UniformBspline sp(random_points(rng, 10, 3.0), 0.4, 0.0);
  const ControlPoints v = sp.velocity_control_points();
  const ControlPoints a = sp.acceleration_control_points();
  const ControlPoints j = sp.jerk_control_points();
  REQUIRE(v.cols() == 9);
  REQUIRE(a.cols() == 8);
  REQUIRE(j.cols() == 7);
  for (int k = 0; k < sp.num_segments(); ++k) {
    CHECK((sp.jerk(k * sp.ts() + 0.5 * sp.ts()) - j.col(k)).norm() < 1e-9);
    for (double s : {0.0, 0.3, 0.77, 1.0}) {
      const double t = (k + s) * sp.ts();
      CHECK((sp.velocity(t) - quadratic_bspline(v, k, s)).norm() < 1e-9);
      CHECK((sp.acceleration(t) - linear_bspline(a, k, s)).norm() < 1e-9);
    }
  }
}

TEST_CASE("peak speed and acceleration: hull bounds, sampled and exact values", "[bspline]") {
  RandomStream rng(10);
  const UniformBspline sp(random_points(rng, 12, 3.0), 0.5, 0.0);
  double v_dense = 0, a_dense = 0;
  for (int i = 0; i <= 9 * 2000; ++i) {
    const double t = sp.duration() * i / (9 * 2000.0);  // 9 segments: knots included
    v_dense = std::max(v_dense, sp.velocity(t).norm());
    a_dense = std::max(a_dense, sp.acceleration(t).norm());
  }
  const double v_exact = sp.max_velocity();
  CHECK(v_exact >= v_dense - 1e-12);
  CHECK(v_exact <= v_dense + 1e-5);
  CHECK(sp.max_acceleration() == Approx(a_dense).epsilon(1e-9));
  CHECK(sp.max_velocity_hull() >= v_exact);
  CHECK(sp.max_acceleration_hull() >= sp.max_acceleration() - 1e-12);
}

TEST_CASE("the peak speed is the maximum of |v| over every segment, ends and interior", "[bspline]") {
  // Random splines, a straight line at constant speed, one that stops and
  // one with a speed peak inside a segment, each against dense samples.
  std::vector<UniformBspline> splines;
  RandomStream rng(12);
  for (int i = 0; i < 40; ++i) splines.emplace_back(random_points(rng, 4 + i % 9, 0.5 + i % 5), 0.1 + 0.05 * (i % 7), 0.0);
  ControlPoints line(2, 6), still(2, 5), bump(2, 4);
  for (int i = 0; i < 6; ++i) line.col(i) = Vec2(0.3 * i, -0.1 * i);
  still.colwise() = Vec2(1.0, 2.0);
  // V = 0, (2, 0), 0: v(s) = (1 + 2 s - 2 s^2) (1, 0), from 1 m/s at the
  // ends to 1.5 m/s at s = 0.5.
  bump << 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0;
  splines.emplace_back(line, 0.2, 0.0);
  splines.emplace_back(still, 0.2, 0.0);
  splines.emplace_back(bump, 0.5, 0.0);
  for (size_t n = 0; n < splines.size(); ++n) {
    const UniformBspline& sp = splines[n];
    double v_dense = 0.0;
    const int samples = 20000 * sp.num_segments();
    for (int i = 0; i <= samples; ++i) v_dense = std::max(v_dense, sp.velocity(sp.duration() * i / samples).norm());
    INFO("spline " << n);
    CHECK(sp.max_velocity() >= v_dense - 1e-12);
    CHECK(sp.max_velocity() <= v_dense * (1 + 1e-8) + 1e-12);
  }
  CHECK(splines[40].max_velocity() == Approx(std::hypot(0.3, 0.1) / 0.2).epsilon(1e-14));
  CHECK(splines[41].max_velocity() == 0.0);
  CHECK(splines[42].max_velocity() == Approx(1.5).epsilon(1e-14));
  CHECK(splines[42].velocity(0.0).norm() == Approx(1.0));
}

TEST_CASE("Trajectory interface clamps outside the interval", "[bspline]") {
  RandomStream rng(11);
  const UniformBspline sp(random_points(rng, 7, 2.0), 0.2, 3.0);
  CHECK(sp.start_time() == 3.0);
  CHECK(sp.end_time() == Approx(3.8));
  const TrajectoryPoint before = sp.sample(1.0);
  CHECK((before.p - sp.position(3.0)).norm() < 1e-12);
  CHECK((before.v - sp.velocity(3.0)).norm() < 1e-12);
  CHECK((before.a - sp.acceleration(3.0)).norm() < 1e-12);
  const TrajectoryPoint after = sp.sample(10.0);
  CHECK((after.p - sp.position(3.8)).norm() < 1e-12);
  CHECK(after.v.norm() == 0.0);
  CHECK(after.a.norm() == 0.0);
  const TrajectoryPoint mid = sp.sample(3.33);
  CHECK((mid.v - sp.velocity(3.33)).norm() < 1e-12);
  CHECK_THROWS_AS(UniformBspline(ControlPoints::Zero(2, 3), 0.1), std::invalid_argument);
  CHECK_THROWS_AS(UniformBspline(ControlPoints::Zero(2, 5), 0.0), std::invalid_argument);
}

TEST_CASE("sample_position is sample's position bit for bit, inside and outside the interval", "[bspline]") {
  RandomStream rng(12);
  for (int n = 0; n < 200; ++n) {
    const UniformBspline sp(random_points(rng, 4 + n % 9, 3.0), rng.uniform(0.05, 0.5), rng.uniform(0.0, 20.0));
    const Trajectory& traj = sp;
    const double t0 = sp.start_time(), t1 = sp.end_time();
    std::vector<double> times = {t0 - 1.0, t0, std::nextafter(t0, 0.0), t1, std::nextafter(t1, 0.0),
                                 std::nextafter(t1, 1e9), t1 + 5.0};
    for (int i = 0; i < 20; ++i) times.push_back(rng.uniform(t0, t1));
    for (double t : times) {
      INFO("spline " << n << ", t = " << t);
      const Vec2 p = traj.sample_position(t), q = traj.sample(t).p;
      CHECK(p.x() == q.x());
      CHECK(p.y() == q.y());
    }
  }
}

TEST_CASE("least-squares fit reproduces the spline it was sampled from", "[bspline][fit]") {
  RandomStream rng(12);
  const UniformBspline sp(random_points(rng, 11, 4.0), 0.24, 2.0);
  const UniformBspline fit = fit_uniform_bspline(
      sp.knot_points(), sp.velocity(sp.start_time()), sp.velocity(sp.end_time()),
      sp.acceleration(sp.start_time()), sp.acceleration(sp.end_time()), sp.ts(), sp.start_time());
  REQUIRE(fit.num_control_points() == sp.num_control_points());
  CHECK((fit.control_points() - sp.control_points()).cwiseAbs().maxCoeff() < 1e-9);
  CHECK(fit.start_time() == sp.start_time());
}

TEST_CASE("fit of a straight line with rest ends starts and ends at rest", "[bspline][fit]") {
  std::vector<Vec2> pts;
  for (int i = 0; i <= 10; ++i) pts.emplace_back(0.4 * i, 1.0);
  const UniformBspline fit =
      fit_uniform_bspline(pts, Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), 0.24);
  CHECK(fit.velocity(fit.start_time()).norm() < 0.05);
  CHECK(fit.velocity(fit.end_time()).norm() < 0.05);
  // rest ends pull the end knots in; the middle follows the data
  CHECK((fit.position(fit.start_time() + 5 * 0.24) - pts[5]).norm() < 0.01);
  CHECK_THROWS_AS(fit_uniform_bspline({Vec2::Zero()}, Vec2::Zero(), Vec2::Zero(), Vec2::Zero(),
                                      Vec2::Zero(), 0.24),
                  std::invalid_argument);
}

TEST_CASE("time reallocation brings velocity and acceleration within limits", "[bspline][time]") {
  RandomStream rng(13);
  TimeReallocationParams params;  // 2 m/s, 3 m/s^2, 5 %
  for (int trial = 0; trial < 20; ++trial) {
    UniformBspline sp(random_points(rng, 10, 3.0), 0.24, 0.0);
    const double ts0 = sp.ts();
    const TimeReallocation r = reallocate_time(sp, params);
    REQUIRE(r.stretched);  // random control points 0.24 s apart are far too fast
    CHECK(sp.ts() == Approx(ts0 * r.ratio));
    CHECK(sp.max_velocity() <= params.v_max * (1 + 1e-6));
    CHECK(sp.max_acceleration() <= params.a_max * (1 + 1e-6));
    // the binding limit is reached: no more time than needed
    const bool at_v = sp.max_velocity() >= params.v_max * (1 - 1e-6);
    const bool at_a = sp.max_acceleration() >= params.a_max * (1 - 1e-6);
    CHECK((at_v || at_a));
    // a second pass leaves a feasible spline alone
    CHECK_FALSE(reallocate_time(sp, params).stretched);
  }
}

TEST_CASE("time reallocation tolerates an excess within the tolerance", "[bspline][time]") {
  // A straight line at constant 2.06 m/s (3 % over) is left alone.
  ControlPoints q(2, 8);
  for (int i = 0; i < 8; ++i) q.col(i) = Vec2(2.06 * 0.1 * i, 0);
  UniformBspline sp(q, 0.1);
  TimeReallocationParams params;
  const TimeReallocation r = reallocate_time(sp, params);
  CHECK_FALSE(r.stretched);
  CHECK(r.v_peak == Approx(2.06));
  params.tolerance = 0.01;
  CHECK(reallocate_time(sp, params).ratio == Approx(1.03));
}
