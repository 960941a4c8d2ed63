// The replanning FSM that ego, ranav-rastar and ranav share: EGO-Planner's
// state machine (Zhou et al., RA-L 2021; shared/notes/ego-planner.md step 5)
// with its released behaviour by default (docs/deviations.md) and simulated
// time only. The planners differ only in the strategy objects it is built
// with: the planner's belief (occupancy only, or with perception and risk),
// the front end and the back-end configuration.
//
// States: INIT, WAIT_TARGET, GEN_NEW_TRAJ, REPLAN_TRAJ, EXEC_TRAJ,
// EMERGENCY_STOP. Every call (rate_hz, 100 Hz) checks the execution: no
// replan within thresh_no_replan of the goal; a replan once thresh_replan has
// been travelled since the current trajectory's start, in the next call from
// REPLAN_TRAJ, starting from that trajectory evaluated then. The safety check
// (20 Hz) samples the first 2/3 of the trajectory (the rest once past it); on
// a collision it replans with up to three attempts (EGO's
// planFromCurrentTraj: the previous trajectory's remainder, a fresh
// polynomial from its state, a random one), and if they fail with the
// collision closer than emergency_time the robot stops (holds its position,
// or brakes at a_max). A failed replan is retried while the old trajectory is
// flown.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "common/params.hpp"
#include "planning/front_end.hpp"
#include "planning/global_reference.hpp"
#include "planning/planner.hpp"
#include "planning/rebound_optimizer.hpp"
#include "planning/safety_check.hpp"
#include "planning/planner_belief.hpp"

namespace ranav {

/// Parameters of the FSM (EGO's released defaults).
struct FsmParams {
  double rate_hz = 100.0;            // execution checks per second (EGO: 100)
  double planning_horizon = 7.5;     // m, distance of the local target (EGO: 7.5)
  double thresh_replan = 1.5;        // m travelled since the trajectory's start before a replan (EGO: 1.5)
  double thresh_no_replan = 2.0;     // m from the goal within which no replan happens (EGO: 2.0)
  double stop_speed = 0.1;           // m/s below which the emergency stop has ended
  double give_up_after_s = 10.0;     // s without getting closer to the goal before the plan is infeasible
  double progress_epsilon = 0.5;     // m closer to the goal that counts as progress
  // EGO's retry: from the second consecutive GEN_NEW_TRAJ call on, the fresh
  // initial path passes through a random point beside the start-target
  // midpoint (released EGO: on; offset scale 0.8 x (0.989 - 0.978 / (n + 0.989))
  // x |start - target|, n the consecutive failures).
  bool random_retry = true;
  double random_retry_scale = 0.8;
  // That count n: "every_failure" counts every failed plan; "released" as
  // EGO's planner manager, where a failed rebound solve sets n = -1 and only
  // other failures add one, so that a retry after a failed solve has
  // 0.989 - 0.978 / (-1 + 0.989) = 89.9 times the scale (its point up to
  // 36 |start - target| aside).
  std::string failure_count = "released";
  // Attempts of a replan from the current trajectory before it counts as
  // failed (EGO's planFromCurrentTraj: 3; 1 = the remainder only).
  int replan_attempts = 3;
  // After a failed replan: "retry" stays in REPLAN_TRAJ and tries again every
  // call while the old trajectory is flown (EGO); "restart" plans afresh from
  // the robot's state (GEN_NEW_TRAJ).
  std::string failed_replan = "retry";
  // Start acceleration of a fresh plan: "zero" (EGO) or the "measured" one.
  std::string fresh_start_acceleration = "zero";
  // The local target's velocity away from the goal: "global_reference", the
  // speed of EGO's minimum-snap global reference where it reaches the target
  // (EGO), or "v_max" along the start-goal line.
  std::string target_velocity = "global_reference";
  // The local target: "line", on the start-goal line planning_horizon from
  // the robot and moved back out of an obstacle; "global_reference", EGO's
  // search along its global reference (steps of horizon / 20 / v_max from
  // the last progress, the first point at least the horizon away, kept even
  // in an obstacle).
  std::string local_target = "global_reference";
  // The emergency stop: "brake" at a_max from the reference state, or
  // "hold_position", EGO's trajectory of identical control points at the
  // robot's position (the tracking controller brakes as hard as it can).
  std::string emergency_stop = "hold_position";
  // A replan triggered in EXEC_TRAJ runs in the "same_call", or in the
  // "next_call" from REPLAN_TRAJ (EGO changes state and plans 10 ms later).
  std::string replan_in = "next_call";
  // A trajectory flown to its end away from the goal: "replan", one
  // remainder attempt and then a fresh plan; "wait_target", released EGO's
  // WAIT_TARGET, its state for a reached goal: no target, no safety check,
  // no more plans, the robot hovers where the trajectory ended (a REPLAN_TRAJ
  // retry from an ended trajectory keeps all attempts, as released).
  std::string trajectory_end = "replan";
  void describe(ParamTable& t);
};

/// Everything a local planner is configured with.
struct LocalPlannerParams {
  FsmParams fsm;
  SafetyCheckParams safety;
  FrontEndParams front_end;
  AnchorPairParams anchors;
  ReboundParams rebound;
  PlannerBeliefParams belief;
  RAStarParams rastar;
  RiskInitialisationParams init;
};

/// What distinguishes ego, ranav-rastar and ranav.
struct LocalPlannerVariant {
  std::string name;
  bool semantic = false;       // perception, risk map (the RA-Nav planners)
  bool risk_front_end = false; // R-A* front end instead of EGO's obstacle-blind path
  bool shift_eq13 = false;     // control points shifted along -grad R (eq. 13)
  bool risk_term = false;      // Jr in the back-end
};

/// The FSM states.
enum class FsmState { Init, WaitTarget, GenNewTraj, ReplanTraj, ExecTraj, EmergencyStop };
const char* to_string(FsmState s);

/// EGO's growth of the random retry's offset with the failure count n:
/// 0.989 - 0.978 / (n + 0.989).
double random_retry_growth(int n);

/// The shared local planner.
class LocalPlanner : public Planner {
 public:
  LocalPlanner(LocalPlannerParams params, LocalPlannerVariant variant);

  void set_random_stream(const RandomStream& stream) override { rng_ = stream; }
  void reset(const RobotState& start, const Vec2& goal, const RobotLimits& limits) override;
  void integrate(const Scan& scan) override;
  double rate_hz() const override { return params_.fsm.rate_hz; }
  PlanResult plan(const PlannerInput& in) override;

  FsmState state() const { return state_; }
  /// EGO's failure count n of the random retry (FsmParams::failure_count).
  int failure_count() const { return consecutive_failures_; }
  /// The local target from p (on the line, or EGO's search of its global reference).
  Vec2 local_target(const Vec2& p);
  const PlannerBelief* belief() const { return belief_.get(); }
  const Perception* perception() const override { return belief_ ? belief_->perception() : nullptr; }
  double cloud_period_s() const override { return belief_ ? belief_->cloud_period_s() : 0.0; }
  CompletionSensor cloud_sensor() const override { return belief_ ? belief_->cloud_sensor() : CompletionSensor{}; }

 private:
  /// Front end + back-end from `start` at time t; stores the result in traj_.
  bool make_plan(double t, const TrajectoryPoint& start, bool replan, std::string& why,
                 const std::optional<Vec2>& via = std::nullopt);
  bool make_plan_once(double t, const TrajectoryPoint& start, bool replan, std::string& why,
                      const std::optional<Vec2>& via);
  /// EGO's planFromCurrentTraj: up to replan_attempts plans from traj_ at t.
  bool plan_from_current_traj(double t, std::string& why);
  /// What the safety check does on a collision found at `hit_t`; `robot` is
  /// where the robot is (EGO's stop holds that position).
  PlanResult on_collision(double t, double hit_t, const RobotState& robot);
  /// A replan from traj_ at t, and the state it leaves the FSM in (EXEC_TRAJ,
  /// or after a failure REPLAN_TRAJ to retry or GEN_NEW_TRAJ to restart).
  bool replan_current(double t, std::string& why);
  /// The local target's velocity (zero within braking distance of the goal).
  Vec2 target_velocity(const Vec2& target) const;
  /// The local target on the straight start-goal line, `planning_horizon` from p.
  Vec2 line_target(const Vec2& p) const;
  /// EGO's getLocalTarget on its global reference; sets global_target_t_.
  Vec2 global_reference_target(const Vec2& p);
  /// EGO's random intermediate point for a retried fresh plan from `start`.
  Vec2 random_via(const Vec2& start);
  PlanResult ok();
  /// One FSM step; plan() adds whether it called make_plan().
  PlanResult step(const PlannerInput& in);

  LocalPlannerParams params_;
  LocalPlannerVariant variant_;
  std::unique_ptr<FrontEnd> front_end_;
  std::unique_ptr<ReboundOptimizer> back_end_;
  std::unique_ptr<PlannerBelief> belief_;
  // The risk snapshot of the last plan, which the next one reuses when the
  // sources and the window are the same (PlannerBelief::risk_snapshot).
  std::optional<RiskSnapshot> snapshot_;
  RobotLimits limits_;
  Vec2 start_ = Vec2::Zero(), goal_ = Vec2::Zero();
  std::optional<GlobalReference> global_;  // EGO's global reference, made at reset
  double last_progress_t_ = 0.0;  // EGO's last progress time on the global reference
  double global_target_t_ = 0.0;  // where on it the last local target was found
  Vec2 last_target_ = Vec2::Zero();
  FsmState state_ = FsmState::Init;
  TrajectoryPtr traj_;
  Vec2 traj_start_pos_ = Vec2::Zero();
  double last_scan_t_ = -1.0;
  double next_safety_t_ = 0.0;
  double best_goal_dist_ = 0.0, best_goal_time_ = 0.0;
  bool planned_ = false;  // make_plan() ran in the current call
  RandomStream rng_{0, "", 0, "planner"};
  int consecutive_failures_ = 0;  // make_plan() failures since the last success (EGO's count)
  bool solve_failed_ = false;     // the last make_plan_once() failed in the rebound solves
  bool gen_failed_last_ = false;  // the previous GEN_NEW_TRAJ call failed
  bool target_dropped_ = false;   // trajectory_end=wait_target: EGO's have_target_ cleared
};

}  // namespace ranav
