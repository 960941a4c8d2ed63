// The closed loop on LMSCNet's semantics with the committed model: it flies,
// its perception is measured, and a trial repeats bit for bit, also on
// another thread.
#include "completion/lmscnet_completer.hpp"
#undef CHECK
#include <catch2/catch.hpp>
#include <thread>

#include "scenario/scenario_io.hpp"
#include "sim/trial.hpp"

using namespace ranav;

TEST_CASE("a trial on LMSCNet perception runs and repeats bit for bit on any thread", "[completion][closed-loop]") {
  completion::install_lmscnet_completer();
  const Scenario s = load_scenario_file(std::string(RANAV_SOURCE_DIR) + "/scenarios/scene1_urban.json",
                                        {"planner.ranav.perception_mode=lmscnet",
                                         "planner.ranav.lmscnet_model=" + std::string(RANAV_SOURCE_DIR) +
                                             "/results/models/lmscnet.pt"});
  const TrialRecord a = run_trial(s, "ranav", 3, TrialOptions{});
  INFO(a.message);
  CHECK(a.outcome != Outcome::Error);
  CHECK(a.flight_s > 1.0);
  REQUIRE(a.extra.contains("perception"));
  CHECK(a.extra["perception"]["type_samples"].get<int>() > 0);
  TrialRecord b;
  std::thread other([&] { b = run_trial(s, "ranav", 3, TrialOptions{}); });
  other.join();
  CHECK(a.trajectory_hash == b.trajectory_hash);
  CHECK(a.extra["perception"] == b.extra["perception"]);
}
