// A planner that throws, returns a NaN trajectory or makes the controller's
// command overflow ends only the chosen trial, as `error` with a message; the
// step cap ends a trial as `error`; the fault_* keys are checked like any
// planner parameter. (The modes that kill the process are tested through
// `ranav sweep --isolate` in tests/app.)
#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "sim/fault_injection.hpp"
#include "sim/planner_registry.hpp"
#include "sim/trial.hpp"
#include "tests/support/scenes.hpp"

using namespace ranav;
using namespace ranav::test;

namespace {
Scenario faulty(const std::string& mode, int trial) {
  Scenario s = reference_scenario();
  s.planner["straight"] = {{"fault_mode", mode}, {"fault_trial", trial}};
  return s;
}
}  // namespace

TEST_CASE("a throwing, NaN or overflowing planner ends its trial as error with a message", "[sim][fault]") {
  const std::pair<const char*, const char*> cases[] = {
      {"throw", "exception: fault injection: the planner throws"},
      {"nan", "planner trajectory is not finite at t=0"},
      {"overflow", "velocity command is not finite at t=0"},
  };
  for (const auto& [mode, message] : cases) {
    CAPTURE(mode);
    TrialRecord r;
    REQUIRE_NOTHROW(r = run_trial(faulty(mode, 2), "straight", 2, TrialOptions{}));
    CHECK(r.outcome == Outcome::Error);
    CHECK(r.message.rfind(message, 0) == 0);
    // A throw ends the trial at the first planning call, before the first
    // step; a bad trajectory when it is first flown, the planning latency later.
    const double latency = faulty(mode, 2).robot.planning_latency_s;
    CHECK(latency > 0.0);
    CHECK(r.flight_s == Approx(std::string(mode) == "throw" ? 0.0 : latency).margin(1e-12));
    // Every other trial is the plain planner's, bit for bit.
    CHECK(run_trial(faulty(mode, 2), "straight", 1, TrialOptions{}).trajectory_hash ==
          run_trial(reference_scenario(), "straight", 1, TrialOptions{}).trajectory_hash);
  }
}

TEST_CASE("a trial still flying at trials.max_steps is an error, not a timeout", "[sim][fault]") {
  Scenario s = reference_scenario();
  s.trials.max_steps = 50;  // 0.5 s of the 60 s timeout
  const TrialRecord r = run_trial(s, "straight", 0, TrialOptions{});
  CHECK(r.outcome == Outcome::Error);
  CHECK(r.message.find("trials.max_steps=50") != std::string::npos);
  CHECK(r.flight_s == Approx(0.5).margin(1e-9));
  // A cap above the timeout's steps changes nothing.
  s.trials.max_steps = 1000000;
  CHECK(run_trial(s, "straight", 0, TrialOptions{}).trajectory_hash ==
        run_trial(reference_scenario(), "straight", 0, TrialOptions{}).trajectory_hash);
}

TEST_CASE("fault_* keys are checked and taken out before the planner sees its parameters", "[sim][fault]") {
  nlohmann::json params = {{"fault_mode", "segfault"}, {"fault_trial", 3}, {"rate_hz", 5.0}};
  const FaultInjection f = take_fault_injection(params, "planner.straight");
  CHECK(f.mode == "segfault");
  CHECK(f.trial == 3);
  CHECK(params == nlohmann::json{{"rate_hz", 5.0}});

  nlohmann::json typo = {{"fault_mdoe", "nan"}};
  CHECK_THROWS_WITH(take_fault_injection(typo, "planner.straight"), Catch::Contains("did you mean 'fault_mode'"));
  nlohmann::json bad = {{"fault_mode", "explode"}};
  CHECK_THROWS_AS(take_fault_injection(bad, "planner.straight"), InputError);
  // Off by default: without fault_* keys the planner is the registry's own.
  CHECK(make_planner("straight", nlohmann::json::object(), 0) != nullptr);
  CHECK_THROWS_AS(make_planner("straight", {{"fault_trial", -2}}, 0), InputError);
}
