// The trial loop: outcomes, records, the observer, the registry.
#include <catch2/catch.hpp>
#include <cmath>

#include "sensing/lidar2d.hpp"
#include "sim/planner_registry.hpp"
#include "sim/trial.hpp"
#include "sim/trial_observer.hpp"
#include "tests/support/scenes.hpp"
#include "world/world.hpp"

using namespace ranav;
using namespace ranav::test;

TEST_CASE("the registry is sorted by name and suggests the closest name for a typo", "[sim][registry]") {
  const auto& r = planner_registry();
  REQUIRE_FALSE(r.empty());
  for (size_t i = 1; i < r.size(); ++i) CHECK(r[i - 1].name < r[i].name);
  CHECK(find_planner("straight").name == "straight");
  CHECK_THROWS_AS(find_planner("straigth"), InputError);
  CHECK_THROWS_WITH(find_planner("straigth"), Catch::Contains("did you mean 'straight'"));
  for (const PlannerInfo& p : r) {
    CHECK_FALSE(p.summary.empty());
    CHECK(p.defaults().is_object());
    CHECK(p.make(nlohmann::json::object()) != nullptr);
  }
}

TEST_CASE("a trial that cannot reach its goal in time is a timeout at timeout_s", "[sim][trial]") {
  Scenario s = empty_scenario("far");
  s.robot.goal = Vec2(45, 0);
  s.trials.timeout_s = 3.0;
  const TrialRecord r = run_trial(s, "straight", 0, TrialOptions{});
  CHECK(r.outcome == Outcome::Timeout);
  CHECK(r.flight_s == Approx(3.0).margin(1e-9));
  CHECK(r.plan_calls == 30);  // 10 Hz over [0, 3)
  CHECK(r.plan_ms_samples.size() == 30u);
  CHECK(r.plan_ms_max >= r.plan_ms_p99);
  CHECK(r.plan_ms_p99 >= r.plan_ms_p50);
  CHECK(r.trajectory_hash.size() == 16);
}

TEST_CASE("a numerical fault in a trial becomes an error outcome with a message", "[sim][trial]") {
  Scenario s = empty_scenario("nan");
  s.robot.a_max = std::nan("");  // the straight profile becomes NaN
  TrialRecord r;
  REQUIRE_NOTHROW(r = run_trial(s, "straight", 0, TrialOptions{}));
  CHECK(r.outcome == Outcome::Error);
  CHECK(r.message.find("not finite") != std::string::npos);
}

TEST_CASE("an unknown planner is an input error", "[sim][trial]") {
  CHECK_THROWS_AS(run_trial(empty_scenario(), "nope", 0, TrialOptions{}), InputError);
}

namespace {
/// Counts steps and checks that the observer sees what the record reports.
struct Counter : TrialObserver {
  long steps = 0, scans = 0;
  double last_scan_t = -1, last_t = -1;
  bool saw_trajectory = false, ended = false;
  void on_step(const World& w, const RobotState& st, const Scan* scan, const Trajectory* traj) override {
    ++steps;
    last_t = st.t;
    CHECK(st.t == w.time());
    if (scan && scan->t != last_scan_t) {
      ++scans;
      last_scan_t = scan->t;
    }
    if (traj) saw_trajectory = true;
  }
  void on_end(const TrialRecord&) override { ended = true; }
};
}  // namespace

TEST_CASE("an observer sees every step without changing the trial", "[sim][observer]") {
  const Scenario s = reference_scenario();
  Counter c;
  const TrialRecord watched = run_trial(s, "straight", 1, TrialOptions{}, &c);
  const TrialRecord plain = run_trial(s, "straight", 1, TrialOptions{});
  CHECK(watched.trajectory_hash == plain.trajectory_hash);
  CHECK(c.ended);
  CHECK(c.saw_trajectory);
  CHECK(c.last_t == Approx(watched.flight_s));
  CHECK(c.steps == std::lround(watched.flight_s / s.step_s) + 1);
  // Scans at 10 Hz from t = 0, each seen when the planner receives it (the
  // sensor latency later); the final state is observed before the loop
  // would hand over another.
  CHECK(s.sensor.latency_s > 0.0);
  CHECK(c.scans ==
        static_cast<long>(std::ceil((watched.flight_s - s.sensor.latency_s) * s.sensor.rate_hz - 1e-9)));
}

namespace {
/// A 0.4 m thick wall of half length `half_length` across the start-goal
/// line at x = `x`, seen by a 10 m, 0.5 deg scanner.
Scenario wall_ahead(const std::string& name, double x, double half_length, const Vec2& goal) {
  Scenario s = empty_scenario(name);
  s.bounds_min = Vec2(-5, -12);
  s.bounds_max = Vec2(25, 12);
  s.sensor.range = 10.0;
  s.sensor.resolution_deg = 0.5;
  s.robot.goal = goal;
  s.obstacles.push_back(box("wall", SemanticClass::Wall, Vec2(x, 0), Vec2(0.2, half_length)));
  return s;
}
}  // namespace

TEST_CASE("mapping and perception are timed apart from planning, and the split changes no plan", "[sim][trial]") {
  const Scenario s = wall_ahead("integrate", 10.0, 3.0, Vec2(20, 0));
  for (const std::string planner : {"ego", "ranav", "astar", "dstar"}) {
    INFO(planner);
    // The trial loop calls integrate() once per scan and records its time.
    const TrialRecord r = run_trial(s, planner, 0, TrialOptions{});
    INFO(to_string(r.outcome) << ": " << r.message);
    REQUIRE(r.outcome == Outcome::Success);
    CHECK(r.extra.at("integrate_ms_mean").get<double>() > 0.0);
    CHECK(r.extra.at("replan_calls").get<int>() > 0);

    // A scan given only through PlannerInput is integrated by plan(): the
    // same plan as integrate() then plan().
    World world(s);
    Lidar2D lidar(s.sensor, RandomStream(1, s.name, 0, "sensor"));
    const Scan scan = lidar.scan(world, 0.0);
    PlannerInput in;
    in.state.p = s.robot.start;
    in.goal = s.robot.goal;
    in.limits.radius = s.robot.radius;
    in.scan = &scan;
    std::unique_ptr<Planner> split = find_planner(planner).make(nlohmann::json::object());
    std::unique_ptr<Planner> whole = find_planner(planner).make(nlohmann::json::object());
    split->reset(in.state, in.goal, in.limits);
    whole->reset(in.state, in.goal, in.limits);
    split->integrate(scan);
    const PlanResult a = split->plan(in);
    const PlanResult b = whole->plan(in);
    REQUIRE(a.trajectory);
    REQUIRE(b.trajectory);
    for (double t = 0.0; t < 2.0; t += 0.25) CHECK(a.trajectory->sample(t).p == b.trajectory->sample(t).p);
  }
}

TEST_CASE("a trial whose planner never produces a trajectory is a failure naming the planner's last reason", "[sim][trial]") {
  // The robot starts in a closed 6 m room and the goal is outside: no guide
  // path leads out, so every plan of ranav-rastar collides (with released
  // EGO's rule for runs without a guide path the plan goes on without pairs
  // instead, so the former rule is set).
  Scenario s = wall_ahead("closed_room", 3.0, 3.2, Vec2(12, 0));
  s.obstacles.push_back(box("wall_w", SemanticClass::Wall, Vec2(-3, 0), Vec2(0.2, 3.2)));
  s.obstacles.push_back(box("wall_n", SemanticClass::Wall, Vec2(0, 3), Vec2(3.2, 0.2)));
  s.obstacles.push_back(box("wall_s", SemanticClass::Wall, Vec2(0, -3), Vec2(3.2, 0.2)));
  s.planner["ranav-rastar"]["rebound_runs"] = "keep";
  const TrialRecord r = run_trial(s, "ranav-rastar", 0, TrialOptions{});
  CHECK(r.outcome == Outcome::Failure);
  CHECK_THAT(r.message, Catch::StartsWith("planner produced no trajectory in 3") &&
                            Catch::Contains("(last failed call: back end: collision after rebound)"));
}
