// What the local planners promise in closed loop: EGO keeps dist0 from static
// obstacles, RA-Nav keeps more room from a standing person (Type III) than
// from a tree (Type I) of the same size, executed trajectories stay within
// the limits, an impossible goal ends as a failure, runs repeat bit for bit.
#include <catch2/catch.hpp>

#include <algorithm>

#include "sim/trial.hpp"
#include "sim/trial_observer.hpp"
#include "unit_scenes.hpp"

using namespace ranav;

namespace {

/// Peak executed and reference speed and acceleration over a trial.
class LimitWatcher : public TrialObserver {
 public:
  void on_step(const World&, const RobotState& st, const Scan*, const Trajectory* traj) override {
    v_exec = std::max(v_exec, st.v.norm());
    if (have_prev_) a_exec = std::max(a_exec, (st.v - prev_v_).norm() / (st.t - prev_t_));
    have_prev_ = true;
    prev_v_ = st.v;
    prev_t_ = st.t;
    if (traj) {
      const TrajectoryPoint r = traj->sample(st.t);
      v_ref = std::max(v_ref, r.v.norm());
      a_ref = std::max(a_ref, r.a.norm());
    }
  }
  double v_exec = 0, a_exec = 0, v_ref = 0, a_ref = 0;

 private:
  bool have_prev_ = false;
  Vec2 prev_v_ = Vec2::Zero();
  double prev_t_ = 0;
};

std::string describe(const TrialRecord& r) {
  return r.scenario + " " + r.planner + ": " + to_string(r.outcome) + " (" + r.message +
         ") clearance " + std::to_string(r.min_clearance_m) + " m, flight " +
         std::to_string(r.flight_s) + " s";
}

}  // namespace

TEST_CASE("ego keeps at least dist0 from static obstacles on open ground", "[ego][clearance]") {
  const double dist0 = 0.5;  // EGO's released clearance
  for (const Scenario& s : {test::wall_scene(),
                            test::single_object_scene("unit_tree", SemanticClass::Tree)}) {
    const TrialRecord r = run_trial(s, "ego", 0, TrialOptions());
    INFO(describe(r));
    REQUIRE(r.outcome == Outcome::Success);
    CHECK(r.min_clearance_m >= dist0);
  }
  // Known shortfall at the corner of a 2 x 2 m block. With EGO's released
  // L-BFGS stopping test (|g| <= 0.01 max(1, |x|), |x| some tens of metres
  // here) the rebound solve stops while the soft e^3 penalty still leaves the
  // path well inside dist0 (0.24 m measured): EGO's behaviour, kept for the
  // comparison; the robot still passes free. The absolute test solves on to
  // a few centimetres inside dist0 (0.48 m measured).
  const TrialRecord released = run_trial(test::block_scene(), "ego", 0, TrialOptions());
  INFO(describe(released));
  REQUIRE(released.outcome == Outcome::Success);
  CHECK(released.min_clearance_m >= 0.4 * dist0);
  Scenario absolute = test::block_scene();
  absolute.planner["ego"]["lbfgs_tolerance"] = "absolute";
  const TrialRecord solved = run_trial(absolute, "ego", 0, TrialOptions());
  INFO(describe(solved));
  REQUIRE(solved.outcome == Outcome::Success);
  CHECK(solved.min_clearance_m >= 0.9 * dist0);
}

TEST_CASE("ranav keeps more clearance from a standing person than from a tree of the same size",
          "[ranav][clearance]") {
  const TrialRecord person =
      run_trial(test::single_object_scene("unit_person", SemanticClass::Person), "ranav", 0, {});
  const TrialRecord tree =
      run_trial(test::single_object_scene("unit_tree", SemanticClass::Tree), "ranav", 0, {});
  INFO(describe(person) << "\n" << describe(tree));
  REQUIRE(person.outcome == Outcome::Success);
  REQUIRE(tree.outcome == Outcome::Success);
  CHECK(person.min_clearance_m > tree.min_clearance_m + 0.1);
}

TEST_CASE("executed and planned trajectories respect v_max and a_max within 5 %",
          "[ego][ranav][limits]") {
  for (const std::string planner : {"ego", "ranav-rastar", "ranav"}) {
    for (const Scenario& s : {test::wall_scene(), test::gap_scene()}) {
      LimitWatcher w;
      const TrialRecord r = run_trial(s, planner, 0, TrialOptions(), &w);
      INFO(describe(r) << " v_exec " << w.v_exec << " a_exec " << w.a_exec << " v_ref " << w.v_ref
                       << " a_ref " << w.a_ref);
      REQUIRE(r.outcome == Outcome::Success);
      CHECK(w.v_exec <= 1.05 * s.robot.v_max);
      CHECK(w.a_exec <= 1.05 * s.robot.a_max);
      CHECK(w.v_ref <= 1.05 * s.robot.v_max);
      CHECK(w.a_ref <= 1.05 * s.robot.a_max);
    }
  }
}

TEST_CASE("a goal inside a building ends the trial as a failure", "[ego][ranav][failure]") {
  for (const std::string planner : {"ego", "ranav-rastar", "ranav"}) {
    const TrialRecord r = run_trial(test::goal_in_building_scene(), planner, 0, TrialOptions());
    INFO(describe(r));
    CHECK(r.outcome == Outcome::Failure);
  }
}

TEST_CASE("a local-planner trial repeats bit for bit", "[ego][ranav][determinism]") {
  for (const std::string planner : {"ego", "ranav"}) {
    const TrialRecord a = run_trial(test::gap_scene(), planner, 0, TrialOptions());
    const TrialRecord b = run_trial(test::gap_scene(), planner, 0, TrialOptions());
    CHECK(a.trajectory_hash == b.trajectory_hash);
    CHECK(a.replans == b.replans);
  }
}
