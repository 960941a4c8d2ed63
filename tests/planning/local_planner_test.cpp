// The shared FSM after a failed replan: released EGO stays in REPLAN_TRAJ and
// retries while the old trajectory is flown; "restart" plans afresh.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "planning/local_planner.hpp"

using namespace ranav;

namespace {

/// A 360 deg scan from the origin: free (nothing hit) or a closed circle of
/// wall at `ring` m around the robot, which no plan can leave.
Scan ring_scan(double t, double ring) {
  Scan s;
  s.t = t;
  s.range_max = 10.0;
  for (int i = 0; i < 720; ++i) {
    ScanRay r;
    r.angle = -kPi + 2.0 * kPi * i / 720;
    r.hit = ring > 0.0;
    r.range = r.hit ? ring : s.range_max;
    r.point = unit(r.angle) * r.range;
    r.object_id = r.hit ? 0 : -1;
    r.cls = r.hit ? SemanticClass::Building : SemanticClass::Unknown;
    s.rays.push_back(r);
  }
  return s;
}

/// An ego planner with `lp` that has made its first plan at t = 0 from rest
/// at the origin in free space towards (20, 0); `in` is left set up for it.
std::unique_ptr<LocalPlanner> ego_after_first_plan(const LocalPlannerParams& lp, PlannerInput& in,
                                                   const Scan& free_space, PlanResult& first) {
  LocalPlannerVariant v;
  v.name = "ego";
  auto p = std::make_unique<LocalPlanner>(lp, v);
  in.goal = Vec2(20, 0);
  in.scan = &free_space;
  p->reset(in.state, in.goal, in.limits);
  first = p->plan(in);
  REQUIRE(first.status == PlanResult::Status::Ok);
  REQUIRE(p->state() == FsmState::ExecTraj);
  return p;
}

/// An ego planner with `lp` after a plan in free space, a ring of wall 3 m
/// away (found by the safety check 1.5 s or more before the robot would reach
/// it) and `calls` more calls at 100 Hz.
std::unique_ptr<LocalPlanner> ego_after_ring(const LocalPlannerParams& lp, int calls) {
  PlannerInput in;
  PlanResult first;
  const Scan free_space = ring_scan(0.0, 0.0);
  std::unique_ptr<LocalPlanner> p = ego_after_first_plan(lp, in, free_space, first);
  const Scan walled = ring_scan(0.05, 3.0);
  in.scan = &walled;
  for (int k = 0; k <= calls; ++k) {
    in.t = 0.05 + 0.01 * k;
    p->plan(in);
  }
  return p;
}

/// The ego FSM's state there.
FsmState state_after_ring(const std::string& failed_replan, int calls) {
  LocalPlannerParams lp;
  lp.fsm.failed_replan = failed_replan;
  return ego_after_ring(lp, calls)->state();
}

}  // namespace

TEST_CASE("a failed replan is retried while the old trajectory is flown, as released",
          "[planning][fsm]") {
  // The safety check finds the ring, every replan fails, the hit is more than
  // emergency_time away: REPLAN_TRAJ.
  CHECK(state_after_ring("retry", 0) == FsmState::ReplanTraj);
  CHECK(state_after_ring("restart", 0) == FsmState::ReplanTraj);
  // One call later the released FSM is still retrying; ours has given the
  // trajectory up and plans from the robot's state.
  CHECK(state_after_ring("retry", 1) == FsmState::ReplanTraj);
  CHECK(state_after_ring("restart", 1) == FsmState::GenNewTraj);
  CHECK(state_after_ring("retry", 5) == FsmState::ReplanTraj);
}

TEST_CASE("a replan triggered in EXEC_TRAJ runs one call later from REPLAN_TRAJ, as released",
          "[planning][fsm]") {
  for (const std::string when : {"next_call", "same_call"}) {
    INFO(when);
    LocalPlannerParams lp;
    lp.fsm.replan_in = when;
    PlannerInput in;
    PlanResult r;
    const Scan free_space = ring_scan(0.0, 0.0);
    const std::unique_ptr<LocalPlanner> p = ego_after_first_plan(lp, in, free_space, r);
    const TrajectoryPtr traj = r.trajectory;
    // Fly the plan exactly until the robot is 1.5 m past its start.
    double t = 0.0;
    do {
      t += 0.01;
      const TrajectoryPoint ref = traj->sample(t);
      in.t = t;
      in.state.p = ref.p;
      in.state.v = ref.v;
      r = p->plan(in);
    } while (!r.planned && p->state() == FsmState::ExecTraj && t < 5.0);
    REQUIRE(in.state.p.norm() >= 1.5);
    if (when == "same_call") {
      CHECK(r.planned);
      CHECK(p->state() == FsmState::ExecTraj);
    } else {
      CHECK_FALSE(r.planned);
      CHECK(p->state() == FsmState::ReplanTraj);
      in.t = t + 0.01;
      CHECK(p->plan(in).planned);
      CHECK(p->state() == FsmState::ExecTraj);
    }
  }
}

TEST_CASE("a trajectory flown to its end away from the goal: a fresh plan, or EGO's WAIT_TARGET",
          "[planning][fsm]") {
  for (const std::string end : {"replan", "wait_target"}) {
    INFO(end);
    LocalPlannerParams lp;
    lp.fsm.trajectory_end = end;
    lp.fsm.thresh_replan = 1000.0;  // no replan on the way: the trajectory is flown to its end
    PlannerInput in;
    PlanResult r;
    const Scan free_space = ring_scan(0.0, 0.0);
    const std::unique_ptr<LocalPlanner> p = ego_after_first_plan(lp, in, free_space, r);
    const TrajectoryPtr traj = r.trajectory;
    // The robot flies the plan to its end, 7.5 m short of the goal 20 m away.
    for (double t = 0.01; t < traj->end_time(); t += 0.01) {
      in.t = t;
      in.state.p = traj->sample(t).p;
      in.state.v = traj->sample(t).v;
      REQUIRE_FALSE(p->plan(in).planned);
    }
    in.state.p = traj->sample(traj->end_time()).p;
    in.state.v = Vec2::Zero();
    REQUIRE((in.goal - in.state.p).norm() > 5.0);
    int plans = 0;
    for (int k = 0; k < 100; ++k) {
      in.t = traj->end_time() + 0.01 * k;
      plans += p->plan(in).planned ? 1 : 0;
    }
    if (end == "replan") {
      CHECK(plans >= 1);
      CHECK(p->state() == FsmState::ExecTraj);
    } else {
      CHECK(plans == 0);
      CHECK(p->state() == FsmState::WaitTarget);
    }
  }
}

TEST_CASE("EGO's local target is the first point of its global reference a horizon away",
          "[planning][fsm]") {
  for (const std::string how : {"global_reference", "line"}) {
    INFO(how);
    LocalPlannerParams lp;
    lp.fsm.local_target = how;
    LocalPlannerVariant v;
    v.name = "ego";
    LocalPlanner p(lp, v);
    RobotState start;
    p.reset(start, Vec2(20, 0), RobotLimits{});
    const Vec2 target = p.local_target(Vec2(0, 0));
    CHECK(target.y() == Approx(0.0).margin(1e-12));
    if (how == "line") {
      CHECK(target.x() == Approx(7.5));
    } else {
      // Searched in steps of horizon / 20 / v_max = 0.1875 s: at most one
      // step (at most v_max x 0.1875 = 0.375 m) past the horizon.
      CHECK(target.x() >= 7.5);
      CHECK(target.x() <= 7.5 + 0.375);
    }
  }
}

TEST_CASE("EGO's failure count: a failed rebound solve sets it to -1 as released", "[planning][fsm]") {
  // The retry's growth: about half the range after one failure, 89.9 times
  // it at n = -1, where the released planner manager leaves it.
  CHECK(random_retry_growth(1) == Approx(0.989 - 0.978 / 1.989));
  CHECK(random_retry_growth(-1) == Approx(0.989 + 0.978 / 0.011));
  // Inside a closed ring every plan's rebound solves fail.
  const auto count_after_ring = [](const std::string& rule) {
    LocalPlannerParams lp;
    lp.fsm.failed_replan = "restart";
    lp.fsm.failure_count = rule;
    return ego_after_ring(lp, 4)->failure_count();
  };
  CHECK(count_after_ring("released") == -1);
  CHECK(count_after_ring("every_failure") >= 4);
}
