// EGO's front end: the duration of a fresh plan, and the start state held
// exactly (pinned) or by the least-squares fit only (released).
#include <catch2/catch.hpp>

#include "planning/front_end.hpp"

using namespace ranav;

TEST_CASE("a short fresh plan lasts sqrt(d / a) as released, 2 sqrt(d / a) rest to rest",
          "[planning][front_end]") {
  FrontEndParams p;
  p.short_plan_duration = "trapezoid";
  // 1 m at 2 m/s and 3 m/s^2: shorter than v^2 / a = 4/3 m.
  CHECK(fresh_plan_duration(1.0, 2.0, 3.0, p) == Approx(2.0 * std::sqrt(1.0 / 3.0)));
  p.short_plan_duration = "released";
  CHECK(fresh_plan_duration(1.0, 2.0, 3.0, p) == Approx(std::sqrt(1.0 / 3.0)));
  // A long one is the trapezoid either way: d / v + v / a.
  CHECK(fresh_plan_duration(10.0, 2.0, 3.0, p) == Approx(5.0 + 2.0 / 3.0));
}

TEST_CASE("a pinned fresh plan starts exactly in the start state, the released fit closely",
          "[planning][front_end]") {
  FrontEndRequest req;
  req.t0 = 1.0;
  req.start = {Vec2(0.5, 0.2), Vec2(1.2, 0.4), Vec2(0.5, -1.0)};
  req.target = Vec2(7.0, 1.0);
  req.target_vel = Vec2(2.0, 0.0);
  FrontEndParams pinned;
  pinned.pin_start = true;
  FrontEndParams fitted = pinned;
  fitted.pin_start = false;
  const auto a = EgoFrontEnd(pinned).initial_trajectory(req);
  const auto b = EgoFrontEnd(fitted).initial_trajectory(req);
  REQUIRE(a);
  REQUIRE(b);
  const TrajectoryPoint sa = a->sample(req.t0), sb = b->sample(req.t0);
  CHECK((sa.p - req.start.p).norm() < 1e-12);
  CHECK((sa.v - req.start.v).norm() < 1e-12);
  CHECK((sa.a - req.start.a).norm() < 1e-9);
  // The least-squares fit misses the start state, by little.
  const double miss = (sb.p - req.start.p).norm() + (sb.v - req.start.v).norm();
  CHECK(miss > 1e-6);
  CHECK((sb.p - req.start.p).norm() < 0.05);
  CHECK((sb.v - req.start.v).norm() < 0.3);
}

TEST_CASE("EGO's replan path: the remainder, a quintic to the target, samples every ctrl_pt_dist",
          "[planning][front_end]") {
  // The previous plan: a fresh one from rest at the origin to (7.5, 0).
  FrontEndRequest first;
  first.target = Vec2(7.5, 0.0);
  FrontEndParams p;
  p.pin_start = false;
  const auto previous = EgoFrontEnd(p).initial_trajectory(first);
  REQUIRE(previous);
  // A replan 1 s in, to a target that turned 2 m sideways.
  FrontEndRequest req;
  req.t0 = 1.0;
  req.start = previous->sample(1.0);
  req.previous = &*previous;
  req.target = Vec2(8.5, 2.0);
  p.replan_path = "quintic";
  const auto quintic = EgoFrontEnd(p).initial_trajectory(req);
  p.replan_path = "straight";
  const auto straight = EgoFrontEnd(p).initial_trajectory(req);
  REQUIRE(quintic);
  REQUIRE(straight);
  // Both end at the target (the least-squares fit, its end velocity held at
  // zero, ends within 0.15 m of it) and leave the start along the remainder.
  for (const auto* s : {&*quintic, &*straight}) {
    CHECK((s->sample(s->end_time()).p - req.target).norm() < 0.15);
    CHECK((s->sample(req.t0).p - req.start.p).norm() < 0.05);
  }
  // The quintic leaves the remainder's end smoothly: its path bends less
  // sharply than the straight segment's corner.
  const auto max_acc = [](const UniformBspline& s) {
    double a = 0.0;
    for (double t = s.start_time(); t <= s.end_time(); t += 0.01) a = std::max(a, s.sample(t).a.norm());
    return a;
  };
  CHECK(max_acc(*quintic) < max_acc(*straight));
}

TEST_CASE("the random retry passes its point: two quintics, or EGO's minimum-snap polynomial",
          "[planning][front_end]") {
  FrontEndRequest req;
  req.start = {Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2::Zero()};
  req.target = Vec2(6.0, 0.0);
  req.target_vel = Vec2(2.0, 0.0);
  req.via = Vec2(3.0, 1.5);
  FrontEndParams quintics;
  quintics.random_retry_path = "two_quintics";
  FrontEndParams min_snap = quintics;
  min_snap.random_retry_path = "min_snap";
  const auto a = EgoFrontEnd(quintics).initial_trajectory(req);
  const auto b = EgoFrontEnd(min_snap).initial_trajectory(req);
  REQUIRE(a);
  REQUIRE(b);
  const auto closest = [&](const UniformBspline& s) {
    double d = 1e9;
    for (double t = s.start_time(); t <= s.end_time(); t += 0.005)
      d = std::min(d, (s.position(t) - *req.via).norm());
    return d;
  };
  CHECK(closest(*a) < 0.1);
  CHECK(closest(*b) < 0.1);
  // EGO times the retry by the straight distance, not the detour's length.
  CHECK(b->end_time() - b->start_time() == Approx(fresh_plan_duration(6.0, 2.0, 3.0, min_snap)).epsilon(0.01));
  CHECK(b->end_time() - b->start_time() < a->end_time() - a->start_time());
}

TEST_CASE("a fresh plan's samples: an even split of its duration, or EGO's ts shrunk by 1.5 until 0.6 m apart",
          "[planning][front_end]") {
  FrontEndParams even;
  FrontEndParams released = even;
  released.fresh_sampling = "released";
  const double ts_nominal = 0.4 / 2.0 * 1.2;
  const auto max_gap = [](const UniformBspline& s) {
    double gap = 0.0;
    const ControlPoints& q = s.control_points();
    for (int i = 1; i < q.cols(); ++i) gap = std::max(gap, (q.col(i) - q.col(i - 1)).norm());
    return gap;
  };
  // The plans of both samplings.
  const auto both = [&](const FrontEndRequest& req) {
    std::optional<UniformBspline> a = EgoFrontEnd(even).initial_trajectory(req);
    std::optional<UniformBspline> b = EgoFrontEnd(released).initial_trajectory(req);
    REQUIRE(a);
    REQUIRE(b);
    return std::pair<std::optional<UniformBspline>, std::optional<UniformBspline>>(std::move(a), std::move(b));
  };
  SECTION("a straight fresh plan at cruise: EGO keeps the nominal ts") {
    FrontEndRequest req;
    req.start.v = Vec2(2.0, 0.0);  // never faster than 2 m/s: 0.48 m between samples
    req.target = Vec2(7.5, 0.0);
    req.target_vel = Vec2(2.0, 0.0);
    const auto [a, b] = both(req);
    const double T = fresh_plan_duration(7.5, 2.0, 3.0, even);
    CHECK(a->ts() == Approx(T / std::ceil(T / ts_nominal)));
    CHECK(a->ts() != Approx(ts_nominal));
    CHECK(b->ts() == Approx(ts_nominal));
  }
  SECTION("a random retry far aside: EGO shrinks ts until its samples are close") {
    FrontEndRequest req;
    req.target = Vec2(6.0, 0.0);
    req.via = Vec2(3.0, 6.0);
    const auto [a, b] = both(req);
    CHECK(max_gap(*a) > 0.8);
    const double shrinks = std::log(ts_nominal / b->ts()) / std::log(1.5);
    CHECK(shrinks >= 1.0 - 1e-9);
    CHECK(shrinks == Approx(std::round(shrinks)).margin(1e-9));
    CHECK(max_gap(*b) < 0.7);
  }
}
