// Watching and describing closed-loop trials in tests: the peak speed and
// acceleration a trial flew and planned, a one-line account of a record
// for the INFO of a failed check, and records made by hand.
#pragma once
#include <algorithm>
#include <string>

#include "metrics/trial_record.hpp"
#include "sim/trial_observer.hpp"

namespace ranav::test {

/// A record with only its key and outcome set, for tests of what reads
/// records (summaries, leaderboards, reports).
inline TrialRecord outcome_record(const std::string& scenario, const std::string& planner, int trial,
                                  Outcome outcome) {
  TrialRecord r;
  r.scenario = scenario;
  r.planner = planner;
  r.trial = trial;
  r.outcome = outcome;
  return r;
}

/// The largest speed and acceleration over a trial, of the flown states
/// (acceleration as the difference of consecutive velocities over their
/// time step) and of the reference being tracked at each step.
class MotionLimitObserver : public TrialObserver {
 public:
  void on_step(const World&, const RobotState& st, const Scan*, const Trajectory* traj) override {
    v_flown = std::max(v_flown, st.v.norm());
    if (have_prev_ && st.t > prev_t_) a_flown = std::max(a_flown, ((st.v - prev_v_) / (st.t - prev_t_)).norm());
    prev_v_ = st.v;
    prev_t_ = st.t;
    have_prev_ = true;
    if (traj) {
      const TrajectoryPoint ref = traj->sample(st.t);
      v_ref = std::max(v_ref, ref.v.norm());
      a_ref = std::max(a_ref, ref.a.norm());
    }
  }
  double v_flown = 0.0, a_flown = 0.0, v_ref = 0.0, a_ref = 0.0;

  std::string describe() const {
    return "v flown " + std::to_string(v_flown) + " ref " + std::to_string(v_ref) + ", a flown " +
           std::to_string(a_flown) + " ref " + std::to_string(a_ref);
  }

 private:
  Vec2 prev_v_ = Vec2::Zero();
  double prev_t_ = 0.0;
  bool have_prev_ = false;
};

/// "<scenario> <planner>: <outcome> '<message>'" with what it hit, its
/// flight, clearance, replans and planning times.
inline std::string describe_record(const TrialRecord& r) {
  return r.scenario + " " + r.planner + ": " + to_string(r.outcome) + " '" + r.message + "'" +
         (r.collided_with.empty() ? "" : " hit '" + r.collided_with + "'") + ", flight " +
         std::to_string(r.flight_s) + " s, clearance " + std::to_string(r.min_clearance_m) + " m, replans " +
         std::to_string(r.replans) + "/" + std::to_string(r.plan_calls) + ", plan p50 " +
         std::to_string(r.plan_ms_p50) + " ms, p99 " + std::to_string(r.plan_ms_p99) + " ms";
}

}  // namespace ranav::test
