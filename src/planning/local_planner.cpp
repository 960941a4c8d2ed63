#include "planning/local_planner.hpp"

#include <algorithm>
#include <cmath>

#include "planning/emergency_stop.hpp"

namespace ranav {

void FsmParams::describe(ParamTable& t) {
  t.add("rate_hz", rate_hz, "FSM execution checks per second (EGO: 100)", 1, 10000);
  t.add("planning_horizon", planning_horizon, "distance of the local target [m] (EGO: 7.5)", 0.5,
        1000);
  t.add("thresh_replan", thresh_replan,
        "distance travelled since the trajectory's start before a replan [m] (EGO: 1.5)", 0, 1000);
  t.add("thresh_no_replan", thresh_no_replan,
        "no replan within this distance of the goal [m] (EGO: 2.0)", 0, 1000);
  t.add("stop_speed", stop_speed, "speed below which the emergency stop has ended [m/s]", 0, 10);
  t.add("give_up_after_s", give_up_after_s,
        "seconds without getting closer to the goal before the plan is declared infeasible", 0.1,
        1e6);
  t.add("progress_epsilon", progress_epsilon, "approach to the goal that counts as progress [m]",
        0, 100);
  t.add("random_retry", random_retry,
        "from the second consecutive fresh-plan attempt on, pass through a random point beside the "
        "start-target midpoint (EGO: on)");
  t.add("random_retry_scale", random_retry_scale,
        "lateral range of that point as a fraction of |start - target|, before EGO's growth with the "
        "failure count (EGO: 0.8)", 0, 10);
  t.add("failure_count", failure_count,
        "the random retry's failure count: every failed plan adds one, or as released a failed "
        "rebound solve sets it to -1 (EGO: released)", {"every_failure", "released"});
  t.add("replan_attempts", replan_attempts,
        "attempts of a replan from the current trajectory: its remainder, a fresh polynomial from its "
        "state, a random one (EGO: 3)", 1, 3);
  t.add("failed_replan", failed_replan,
        "after a failed replan: retry while the old trajectory is flown, or restart from the robot's "
        "state (EGO: retry)", {"retry", "restart"});
  t.add("fresh_start_acceleration", fresh_start_acceleration,
        "start acceleration of a fresh plan (EGO: zero)", {"zero", "measured"});
  t.add("local_target", local_target,
        "the local target: on the start-goal line (moved out of obstacles), or EGO's search of its "
        "global reference (EGO: global_reference)", {"line", "global_reference"});
  t.add("emergency_stop", emergency_stop,
        "the emergency stop: brake at a_max, or hold the robot's position (EGO: hold_position)",
        {"brake", "hold_position"});
  t.add("replan_in", replan_in,
        "a replan triggered in EXEC_TRAJ runs in the same call, or in the next from REPLAN_TRAJ "
        "(EGO: next_call)", {"same_call", "next_call"});
  t.add("trajectory_end", trajectory_end,
        "a trajectory flown to its end away from the goal: a remainder attempt, then a fresh plan; or "
        "released EGO's WAIT_TARGET, hovering there with no target (EGO: wait_target)",
        {"replan", "wait_target"});
  t.add("target_velocity", target_velocity,
        "the local target's velocity: from EGO's minimum-snap global reference, or v_max along the "
        "start-goal line (EGO: global_reference)", {"global_reference", "v_max"});
}

const char* to_string(FsmState s) {
  switch (s) {
    case FsmState::Init: return "INIT";
    case FsmState::WaitTarget: return "WAIT_TARGET";
    case FsmState::GenNewTraj: return "GEN_NEW_TRAJ";
    case FsmState::ReplanTraj: return "REPLAN_TRAJ";
    case FsmState::ExecTraj: return "EXEC_TRAJ";
    case FsmState::EmergencyStop: return "EMERGENCY_STOP";
  }
  return "?";
}

LocalPlanner::LocalPlanner(LocalPlannerParams params, LocalPlannerVariant variant)
    : params_(std::move(params)), variant_(std::move(variant)) {
  params_.rebound.pin_start = params_.front_end.pin_start;
  params_.front_end.planning_horizon = params_.fsm.planning_horizon;
  if (variant_.risk_front_end)
    front_end_ = std::make_unique<RiskAStarFrontEnd>(params_.front_end, params_.rastar,
                                                     params_.init, variant_.shift_eq13);
  else
    front_end_ = std::make_unique<EgoFrontEnd>(params_.front_end);
  params_.rebound.use_risk = variant_.risk_term;
  back_end_ = std::make_unique<ReboundOptimizer>(params_.rebound, params_.anchors);
  // A model that cannot be read is bad input, found when the planner is made
  // (before any trial runs), not in the middle of a trial.
  if (variant_.semantic && params_.belief.tracker.perception_mode == "lmscnet")
    load_scene_completer(params_.belief.tracker.completion.model);
}

void LocalPlanner::reset(const RobotState& start, const Vec2& goal, const RobotLimits& limits) {
  limits_ = limits;
  start_ = start.p;
  goal_ = goal;
  belief_ = std::make_unique<PlannerBelief>(params_.belief, variant_.semantic, limits.radius, rng_.child("label_noise"));
  snapshot_.reset();
  state_ = FsmState::WaitTarget;  // INIT ends once the trial has given the goal
  traj_.reset();
  last_scan_t_ = -1.0;
  next_safety_t_ = start.t;
  best_goal_dist_ = (goal - start.p).norm();
  best_goal_time_ = start.t;
  consecutive_failures_ = 0;
  gen_failed_last_ = false;
  target_dropped_ = false;
  global_.reset();
  if (params_.fsm.target_velocity == "global_reference" ||
      params_.fsm.local_target == "global_reference")
    global_.emplace(start.p, goal, limits.v_max);
  last_progress_t_ = global_target_t_ = 0.0;
  last_target_ = start.p;
}

Vec2 LocalPlanner::target_velocity(const Vec2& target) const {
  const double brake = limits_.v_max * limits_.v_max / (2.0 * limits_.a_max);
  if ((goal_ - target).norm() < brake) return Vec2::Zero();
  if (params_.fsm.target_velocity != "global_reference")
    return (goal_ - start_).normalized() * limits_.v_max;
  if (params_.fsm.local_target == "global_reference")
    return (goal_ - start_).normalized() * global_->speed(global_target_t_);
  // EGO walks its reference in steps of horizon / 20 / v_max.
  const double step = params_.fsm.planning_horizon / 20.0 / limits_.v_max;
  const Vec2 u = (goal_ - start_).normalized();
  return global_->velocity_at_distance((target - start_).dot(u), step);
}

Vec2 LocalPlanner::local_target(const Vec2& p) {
  return params_.fsm.local_target == "global_reference" ? global_reference_target(p) : line_target(p);
}

Vec2 LocalPlanner::global_reference_target(const Vec2& p) {
  const Vec2 u = (goal_ - start_).norm() > 1e-9 ? Vec2((goal_ - start_).normalized()) : Vec2::UnitX();
  const double h = params_.fsm.planning_horizon;
  const double step = h / 20.0 / limits_.v_max;
  const double T = global_->duration();
  double t = last_progress_t_, closest = 1e300, closest_t = t;
  for (; t < T; t += step) {
    const Vec2 at = start_ + u * global_->distance(t);
    const double d = (at - p).norm();
    // EGO's corner case: the robot is already a horizon past its last
    // progress point; the previous target stays.
    if (t < last_progress_t_ + 1e-5 && d > h) return last_target_;
    if (d < closest) {
      closest = d;
      closest_t = t;
    }
    if (d >= h) {
      last_progress_t_ = closest_t;
      global_target_t_ = t;
      return last_target_ = at;
    }
  }
  last_progress_t_ = global_target_t_ = T;
  return last_target_ = goal_;
}

Vec2 LocalPlanner::line_target(const Vec2& p) const {
  const Vec2 d = goal_ - start_;
  const double len = d.norm();
  Vec2 target = goal_;
  if (len > 1e-9) {
    const Vec2 u = d / len;
    const double s_p = (p - start_).dot(u);
    const double e = std::abs(cross2(u, p - start_));
    const double h = params_.fsm.planning_horizon;
    const double s = std::max(0.0, s_p + std::sqrt(std::max(0.0, h * h - e * e)));
    if (s < len) target = start_ + s * u;
  }
  // A target in an inflated obstacle fixes the spline's end there: move it
  // back towards the robot to the first free point.
  const OccupancyGrid& grid = belief_->occupancy();
  const Vec2 back = p - target;
  const double blen = back.norm();
  const double step = grid.resolution();
  for (double s = 0.0; s < blen && is_blocked(grid, target); s += step)
    target = target + back / blen * std::min(step, blen - s);
  return target;
}

PlanResult LocalPlanner::ok() {
  PlanResult r;
  r.status = PlanResult::Status::Ok;
  r.trajectory = traj_;
  return r;
}

double random_retry_growth(int n) { return 0.989 - 0.978 / (n + 0.989); }

Vec2 LocalPlanner::random_via(const Vec2& start) {
  const Vec2 target = local_target(start);
  const Vec2 d = target - start;
  const Vec2 side = d.norm() > 0.0 ? Vec2(-d.y(), d.x()) / d.norm() : Vec2(0.0, 1.0);
  // EGO's growth: about half the range after one failure, nearly all of it after many.
  const double growth = random_retry_growth(consecutive_failures_);
  const double u = rng_.uniform01() - 0.5;
  return 0.5 * (start + target) + u * d.norm() * params_.fsm.random_retry_scale * growth * side;
}

bool LocalPlanner::make_plan(double t, const TrajectoryPoint& start, bool replan, std::string& why,
                             const std::optional<Vec2>& via) {
  planned_ = true;
  solve_failed_ = false;
  const bool made = make_plan_once(t, start, replan, why, via);
  if (made)
    consecutive_failures_ = 0;
  else if (solve_failed_ && params_.fsm.failure_count == "released")
    consecutive_failures_ = -1;  // EGO's planner manager, after a failed rebound solve
  else
    ++consecutive_failures_;
  return made;
}

bool LocalPlanner::make_plan_once(double t, const TrajectoryPoint& start, bool replan, std::string& why,
                                  const std::optional<Vec2>& via) {
  const Vec2 target = local_target(start.p);
  const Vec2 target_vel = target_velocity(target);

  FrontEndRequest req;
  req.t0 = t;
  req.start = start;
  req.target = target;
  req.target_vel = target_vel;
  req.previous = replan ? traj_.get() : nullptr;
  req.via = via;
  req.v_max = limits_.v_max;
  req.a_max = limits_.a_max;
  std::optional<RiskSnapshot> previous = std::move(snapshot_);
  snapshot_.reset();
  std::optional<RiskSnapshot>& snap = snapshot_;
  if (front_end_->needs_risk() || variant_.risk_term) {
    snap = belief_->risk_snapshot(start.p, target, previous ? &*previous : nullptr);
    req.risk = &*snap;
  }
  std::optional<UniformBspline> spline = front_end_->initial_trajectory(req);
  if (!spline) {
    why = "front end: no initial path";
    return false;
  }
  PredictedObjects predicted;
  ReboundProblem problem;
  problem.grid = &belief_->occupancy();
  problem.v_max = limits_.v_max;
  problem.a_max = limits_.a_max;
  problem.end_vel = target_vel;
  problem.frame_origin = start_;
  if (variant_.risk_term && snap && !snap->predicted.objects.empty()) {
    // errata 14: the active set of Jr is fixed before the solve.
    predicted = snap->predicted;
    const RiskGridMap& risk = snap->risk;
    const RiskFn fn = [&risk](const Vec2& p, Vec2* grad) {
      if (grad) *grad = risk.gradient_at(p);
      return risk.risk_at(p);
    };
    predicted.active = risk_active_set(spline->control_points(), fn, params_.init.R_thresh);
    problem.predicted = &predicted;
  }
  const ReboundResult r = back_end_->optimize(*spline, problem);
  if (r.status != ReboundStatus::Ok) {
    why = std::string("back end: ") + to_string(r.status);
    solve_failed_ = r.status != ReboundStatus::CollisionAfterRefine;
    return false;
  }
  traj_ = std::make_shared<UniformBspline>(std::move(*spline));
  traj_start_pos_ = start.p;
  return true;
}

bool LocalPlanner::plan_from_current_traj(double t, std::string& why) {
  const TrajectoryPoint now = traj_->sample(t);
  const int attempts = params_.fsm.replan_attempts;
  if (make_plan(t, now, true, why)) return true;
  if (attempts >= 2 && make_plan(t, now, false, why)) return true;
  return attempts >= 3 && make_plan(t, now, false, why, random_via(now.p));
}

bool LocalPlanner::replan_current(double t, std::string& why) {
  // A trajectory flown to its end has one remainder attempt, then a fresh
  // plan; released EGO plans from its end state with every attempt.
  const bool ended = params_.fsm.trajectory_end == "replan" && t >= traj_->end_time();
  if (ended ? make_plan(t, traj_->sample(t), true, why) : plan_from_current_traj(t, why)) {
    state_ = FsmState::ExecTraj;
    return true;
  }
  const bool retry = !ended && params_.fsm.failed_replan == "retry";
  state_ = retry ? FsmState::ReplanTraj : FsmState::GenNewTraj;
  return false;
}

PlanResult LocalPlanner::on_collision(double t, double hit_t, const RobotState& robot) {
  std::string why;
  if (plan_from_current_traj(t, why)) {
    state_ = FsmState::ExecTraj;
    return ok();
  }
  if (hit_t - t < params_.safety.emergency_time) {
    // EGO publishes its stop once: a robot already braking keeps braking.
    if (state_ != FsmState::EmergencyStop)
      traj_ = params_.fsm.emergency_stop == "hold_position"
                  ? make_hold_trajectory(robot.p, t)
                  : make_braking_trajectory(traj_->sample(t), t, limits_.a_max);
    state_ = FsmState::EmergencyStop;
    return ok();
  }
  state_ = FsmState::ReplanTraj;
  PlanResult failed;
  failed.status = PlanResult::Status::Failed;
  failed.message = why;
  return failed;
}

PlanResult LocalPlanner::plan(const PlannerInput& in) {
  planned_ = false;
  PlanResult r = step(in);
  r.planned = planned_;
  return r;
}

void LocalPlanner::integrate(const Scan& scan) {
  if (!belief_ || scan.t == last_scan_t_) return;
  belief_->update(scan);
  last_scan_t_ = scan.t;
}

PlanResult LocalPlanner::step(const PlannerInput& in) {
  if (!belief_) reset(in.state, in.goal, in.limits);
  if (in.scan) integrate(*in.scan);
  PlanResult keep;
  if (last_scan_t_ < 0.0) return keep;  // nothing seen yet
  const double t = in.t;

  // A goal that the robot stops approaching cannot be reached (e.g. inside a building).
  const double dg = (in.state.p - goal_).norm();
  if (dg < best_goal_dist_ - params_.fsm.progress_epsilon) {
    best_goal_dist_ = dg;
    best_goal_time_ = t;
  } else if (t - best_goal_time_ > params_.fsm.give_up_after_s) {
    PlanResult r;
    r.status = PlanResult::Status::Infeasible;
    r.message = "no progress towards the goal for " + std::to_string(params_.fsm.give_up_after_s) +
                " s (state " + to_string(state_) + ")";
    return r;
  }

  std::string why;
  PlanResult failed;
  failed.status = PlanResult::Status::Failed;

  // The safety check (20 Hz) runs whenever a planned trajectory is followed,
  // also while new plans keep failing.
  const bool check_now = params_.safety.in_every_state || state_ != FsmState::EmergencyStop;
  if (traj_ && check_now && !target_dropped_ && t >= next_safety_t_) {
    next_safety_t_ += 1.0 / params_.safety.rate_hz;
    if (next_safety_t_ <= t) next_safety_t_ = t + 1.0 / params_.safety.rate_hz;
    const SafetyVerdict v =
        check_trajectory(*traj_, t, limits_.v_max, belief_->occupancy(), params_.safety);
    if (v.collision) return on_collision(t, v.time, in.state);
  }

  switch (state_) {
    case FsmState::Init:
    case FsmState::WaitTarget:
      if (target_dropped_) return keep;  // EGO waits for a target the trial never gives again
      state_ = FsmState::GenNewTraj;
      [[fallthrough]];
    case FsmState::GenNewTraj: {
      const bool zero_acc = params_.fsm.fresh_start_acceleration == "zero";
      TrajectoryPoint start{in.state.p, in.state.v, zero_acc ? Vec2::Zero() : in.state.a};
      std::optional<Vec2> via;
      if (params_.fsm.random_retry && gen_failed_last_) via = random_via(start.p);
      if (make_plan(t, start, false, why, via)) {
        gen_failed_last_ = false;
        state_ = FsmState::ExecTraj;
        return ok();
      }
      gen_failed_last_ = true;
      failed.message = why;
      return failed;
    }
    case FsmState::ReplanTraj:
      if (replan_current(t, why)) return ok();
      failed.message = why;
      return failed;
    case FsmState::EmergencyStop:
      if (in.state.v.norm() < params_.fsm.stop_speed) state_ = FsmState::GenNewTraj;
      return keep;
    case FsmState::ExecTraj:
      break;
  }

  // EXEC_TRAJ: the replanning thresholds.
  const bool ended = t >= traj_->end_time();
  if (ended && params_.fsm.trajectory_end == "wait_target") {
    // EGO tests the end first, so this holds near the goal too.
    state_ = FsmState::WaitTarget;
    target_dropped_ = true;
    return keep;
  }
  if (dg < params_.fsm.thresh_no_replan) return keep;
  if (ended || (in.state.p - traj_start_pos_).norm() >= params_.fsm.thresh_replan) {
    if (!ended && params_.fsm.replan_in == "next_call") {
      state_ = FsmState::ReplanTraj;
      return keep;
    }
    if (replan_current(t, why)) return ok();
    failed.message = why;
    return failed;
  }
  return keep;
}

}  // namespace ranav
