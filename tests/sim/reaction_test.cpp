// Reaction and actuation in the trial loop: sensor latency, planning
// latency, the lagged plant, and the `ideal` preset as the loop without them.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "sim/trial.hpp"
#include "sim/trial_observer.hpp"
#include "tests/support/scenes.hpp"

using namespace ranav;
using namespace ranav::test;

namespace {

/// When the planner side got each scan and each trajectory.
struct Arrivals : TrialObserver {
  std::map<double, long> scan_delivered;                    // capture time -> step of on_scan
  std::map<const Trajectory*, long> trajectory_first_step;  // trajectory -> first step on_step saw it
  std::map<const Trajectory*, double> trajectory_start;
  void on_step(const World& w, const RobotState&, const Scan*, const Trajectory* traj) override {
    if (traj && trajectory_first_step.emplace(traj, w.step_index()).second)
      trajectory_start[traj] = traj->start_time();
  }
  void on_scan(const World& w, const RobotState&, const Scan& scan, const std::vector<TruthObject>&, const Perception*) override {
    scan_delivered.emplace(scan.t, w.step_index());
  }
};

/// A wall across the line 8 m ahead, so that ego replans and brakes.
Scenario braking_scene() {
  Scenario s = empty_scenario("reaction");
  s.bounds_min = Vec2(-5, -12);
  s.bounds_max = Vec2(25, 12);
  s.robot.goal = Vec2(16, 0);
  s.trials.timeout_s = 20.0;
  s.obstacles.push_back(box("wall", SemanticClass::Wall, Vec2(8, 0), Vec2(0.2, 2.5)));
  return s;
}

}  // namespace

TEST_CASE("a scan with sensor latency L reaches the planner exactly L after capture, stamped with its capture time",
          "[sim][reaction]") {
  for (double latency : {0.0, 0.05, 0.13}) {
    INFO("latency " << latency);
    Scenario s = braking_scene();
    s.sensor.latency_s = latency;
    Arrivals a;
    const TrialRecord r = run_trial(s, "ego", 0, TrialOptions{}, &a);
    REQUIRE(a.scan_delivered.size() > 20);
    const long expected = std::lround(std::ceil(latency / s.step_s - 1e-6));
    for (const auto& [t, step] : a.scan_delivered) {
      const long capture_step = std::lround(t / s.step_s);
      CHECK(std::abs(t - capture_step * s.step_s) < 1e-9);  // the time stamp is the capture time
      CHECK(capture_step % 10 == 0);                         // on the 10 Hz grid
      CHECK(step - capture_step == expected);
    }
    CHECK(r.outcome != Outcome::Error);
  }
}

TEST_CASE("a trajectory with planning latency L is not flown before L after the call that made it",
          "[sim][reaction]") {
  for (double latency : {0.0, 0.02, 0.07}) {
    INFO("latency " << latency);
    Scenario s = braking_scene();
    s.robot.planning_latency_s = latency;
    Arrivals a;
    const TrialRecord r = run_trial(s, "ego", 0, TrialOptions{}, &a);
    REQUIRE(r.outcome == Outcome::Success);
    REQUIRE(a.trajectory_first_step.size() > 5);
    const long expected = std::lround(std::ceil(latency / s.step_s - 1e-6));
    // ego's trajectories (B-splines and braking profiles) start at the time
    // of the call that made them; the controller tracks one from L later.
    // on_step comes before that step's planning call and hand-over, so it
    // first shows a trajectory one step after the controller first used it.
    for (const auto& [traj, step] : a.trajectory_first_step) {
      const long made = std::lround(a.trajectory_start[traj] / s.step_s);
      CHECK(step - made == expected + 1);
    }
    CHECK(r.replans == static_cast<int>(a.trajectory_first_step.size()));
  }
  // Meanwhile the previous trajectory is flown: the flight is not the same.
  Scenario early = braking_scene(), late = braking_scene();
  early.robot.planning_latency_s = 0.0;
  late.robot.planning_latency_s = 0.05;
  CHECK(run_trial(early, "ego", 0, TrialOptions{}).trajectory_hash !=
        run_trial(late, "ego", 0, TrialOptions{}).trajectory_hash);
}

TEST_CASE("every reaction factor changes the flight, and the same trial repeats bit for bit", "[sim][reaction]") {
  Scenario base = reference_scenario();
  CHECK(base.robot.reaction == "quadrotor");  // the default
  apply_reaction_preset("ideal", base.robot, base.sensor);
  const TrialRecord r0 = run_trial(base, "ego", 1, TrialOptions{});

  Scenario quad = base;
  apply_reaction_preset("quadrotor", quad.robot, quad.sensor);
  CHECK(quad.sensor.latency_s > 0.0);
  CHECK(quad.robot.actuation_tau_s > 0.0);
  const TrialRecord rq = run_trial(quad, "ego", 1, TrialOptions{});
  CHECK(rq.trajectory_hash != r0.trajectory_hash);
  CHECK(run_trial(quad, "ego", 1, TrialOptions{}).trajectory_hash == rq.trajectory_hash);  // deterministic

  Scenario tau = base, jerk = base, noise = base;
  tau.robot.actuation_tau_s = 0.15;
  jerk.robot.jerk_max = 20.0;
  noise.robot.tracking_noise = 0.3;
  for (const Scenario* s : {&tau, &jerk, &noise}) {
    const TrialRecord r = run_trial(*s, "straight", 1, TrialOptions{});
    CHECK(r.trajectory_hash != run_trial(base, "straight", 1, TrialOptions{}).trajectory_hash);
    CHECK(run_trial(*s, "straight", 1, TrialOptions{}).trajectory_hash == r.trajectory_hash);
  }
}
