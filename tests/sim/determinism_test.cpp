// Determinism: bit-identical trajectories, a golden hash, and the same records
// whatever the number of threads.
#include <catch2/catch.hpp>
#include <thread>

#include "metrics/trial_record.hpp"
#include "sim/trajectory_hash.hpp"
#include "sim/trial.hpp"
#include "sim/trial_observer.hpp"
#include "tests/support/scenes.hpp"

using namespace ranav;
using namespace ranav::test;

namespace {

/// The record without its timing fields (names containing "ms" or "wall").
nlohmann::json deterministic_part(const TrialRecord& r) {
  nlohmann::json j = to_json(r), out = nlohmann::json::object();
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key().find("ms") == std::string::npos && it.key().find("wall") == std::string::npos)
      out[it.key()] = it.value();
  return out;
}

/// Hashes what the world did: every obstacle's position and every scan range.
struct WorldHash : TrialObserver {
  TrajectoryHash h;
  double last_scan_t = -1;
  void on_step(const World& w, const RobotState&, const Scan* scan, const Trajectory*) override {
    for (const ObstacleState& o : w.obstacle_states()) h.add(o.p, o.v);
    if (scan && scan->t != last_scan_t) {
      last_scan_t = scan->t;
      for (const ScanRay& r : scan->rays) h.add(r.point, Vec2(r.range, r.object_id));
    }
  }
};

}  // namespace

TEST_CASE("the same trial twice gives an identical trajectory hash and record", "[sim][determinism]") {
  const Scenario s = reference_scenario();
  const TrialRecord a = run_trial(s, "straight", 2, TrialOptions{});
  const TrialRecord b = run_trial(s, "straight", 2, TrialOptions{});
  CHECK(a.trajectory_hash == b.trajectory_hash);
  CHECK(deterministic_part(a) == deterministic_part(b));
  TrialOptions other;
  other.master_seed = 2;
  // The seed changes the drawn world (and the sensor noise), not the straight flight.
  WorldHash w1, w2;
  run_trial(s, "straight", 2, TrialOptions{}, &w1);
  run_trial(s, "straight", 2, other, &w2);
  CHECK(w1.h.hex() != w2.h.hex());
}

// Golden hashes of the reference scenario, trial 0, seed 1, planner straight,
// under the default reaction (quadrotor) and under the ideal preset. They
// change whenever the simulation changes (world, sensor, controller, plant,
// integrator, draw_trial) or the compiler/flags do. After a deliberate change,
// re-bless: run `build/test_sim "[golden]" -s`, check the reason for the
// difference, and paste the "actual" values printed below into these constants.
// The ideal ones are those from before the reaction presets existed: the
// preset keeps that simulator bit for bit.
static const char* const kGoldenTrajectoryHash = "c574a364f4a0dc01";
static const char* const kGoldenWorldHash = "f2ceede1ce48e4cd";
static const char* const kGoldenIdealTrajectoryHash = "691bef85dff18515";
static const char* const kGoldenIdealWorldHash = "81673c13ea693a86";

TEST_CASE("golden hash of the reference scenario", "[sim][determinism][golden]") {
  const auto check = [](const Scenario& s, const char* trajectory_hash, const char* world_hash) {
    WorldHash w;
    const TrialRecord r = run_trial(s, "straight", 0, TrialOptions{}, &w);
    INFO(s.robot.reaction << ": actual trajectory hash " << r.trajectory_hash << ", world hash " << w.h.hex()
                          << ", outcome " << to_string(r.outcome) << ", flight " << r.flight_s);
    CHECK(r.trajectory_hash == trajectory_hash);
    CHECK(w.h.hex() == world_hash);
  };
  check(reference_scenario(), kGoldenTrajectoryHash, kGoldenWorldHash);
  Scenario ideal = reference_scenario();
  apply_reaction_preset("ideal", ideal.robot, ideal.sensor);
  check(ideal, kGoldenIdealTrajectoryHash, kGoldenIdealWorldHash);
}

TEST_CASE("trials on two threads give the same records as sequential trials", "[sim][determinism]") {
  const Scenario s = reference_scenario();
  const int n = 6;
  std::vector<nlohmann::json> sequential(n), parallel(n);
  for (int i = 0; i < n; ++i) sequential[i] = deterministic_part(run_trial(s, "straight", i, TrialOptions{}));
  std::vector<std::thread> threads;
  for (int k = 0; k < 2; ++k)
    threads.emplace_back([&, k] {
      for (int i = k; i < n; i += 2) parallel[i] = deterministic_part(run_trial(s, "straight", i, TrialOptions{}));
    });
  for (auto& t : threads) t.join();
  for (int i = 0; i < n; ++i) {
    INFO("trial " << i);
    CHECK(sequential[i] == parallel[i]);
  }
}
