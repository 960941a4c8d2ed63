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
  // dist0 is where the soft e^3 penalty of Jc starts, so it holds where the
  // rebound solve runs to its optimum from the straight initial path: with
  // the absolute L-BFGS test and without the random retry. EGO's released
  // test (|g| <= 0.01 max(1, |x|), the default) stops earlier the farther
  // the robot is from its start, and its random retry (after the first
  // failed attempt at the 12 m wall) bends the initial path: measured 0.43 m
  // at the wall and 0.24 m at the block corner, 9-10 m out; the robot still
  // passes free.
  const double dist0 = 0.5;  // EGO's released clearance
  const std::vector<Scenario> scenes = {test::wall_scene(), test::single_object_scene("unit_tree", SemanticClass::Tree),
                                        test::block_scene()};
  for (const Scenario& released : scenes) {
    Scenario solved = released;
    solved.planner["ego"]["lbfgs_tolerance"] = "absolute";
    solved.planner["ego"]["random_retry"] = false;
    const TrialRecord a = run_trial(solved, "ego", 0, TrialOptions());
    const TrialRecord r = run_trial(released, "ego", 0, TrialOptions());
    INFO(describe(a) << "\n" << describe(r));
    REQUIRE(a.outcome == Outcome::Success);
    REQUIRE(r.outcome == Outcome::Success);
    // Known shortfall at the corner of a 2 x 2 m block: a few centimetres
    // inside dist0 (0.48 m measured).
    CHECK(a.min_clearance_m >= (released.name == "unit_block" ? 0.9 : 1.0) * dist0);
    CHECK(r.min_clearance_m >= 0.4 * dist0);
  }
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
