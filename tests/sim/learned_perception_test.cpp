// The closed loop on learned semantics (perception_mode=lmscnet), with a
// stand-in completer so that the trial loop's part is tested without
// libtorch: 3-D scans reach the planner at the asked period and at the
// robot's altitude, and the perceived classes are the completer's, not the
// simulator's.
#include <catch2/catch.hpp>
#include <atomic>
#include <cmath>
#include <mutex>

#include "perception/scene_completer.hpp"
#include "sim/trial.hpp"
#include "sim/trial_observer.hpp"
#include "tests/support/scenes.hpp"

using namespace ranav;
using namespace ranav::test;

namespace {

/// Completes every column as one class from the first layer up, and records the frames it saw.
class OneClassCompleter : public SceneCompleter {
 public:
  explicit OneClassCompleter(uint8_t cls) : cls_(cls) {}
  const ssc::GridSpec& grid() const override { return grid_; }
  bool needs_free_space() const override { return true; }
  std::vector<uint8_t> complete(const ssc::SscFrame& frame) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    heights.push_back(frame.sensor_z);
    occupied.push_back(std::count(frame.input.begin(), frame.input.end(), uint8_t{1}));
    free_size.push_back(frame.free.size());
    std::vector<uint8_t> g(grid_.voxel_count(), ssc::Empty);
    for (int y = 0; y < grid_.ny; ++y)
      for (int x = 0; x < grid_.nx; ++x) g[grid_.index(x, y, 1)] = cls_;
    return g;
  }
  mutable std::vector<double> heights;
  mutable std::vector<long> occupied;
  mutable std::vector<size_t> free_size;

 private:
  ssc::GridSpec grid_;
  uint8_t cls_;
  mutable std::mutex mutex_;
};

struct ClassesSeen : TrialObserver {
  std::vector<SemanticClass> classes;
  void on_step(const World&, const RobotState&, const Scan*, const Trajectory*) override {}
  void on_scan(const World&, const RobotState&, const Scan&, const std::vector<TruthObject>&, const Perception* p) override {
    if (p)
      for (const auto& o : p->objects()) classes.push_back(o.cls);
  }
};

Scenario standing_person_scene() {
  Scenario s = empty_scenario("learned");
  s.robot.altitude = 1.3;
  s.obstacles.push_back(circle("person", SemanticClass::Person, Vec2(10.0, 1.0), 0.3));
  s.planner["ranav"]["perception_mode"] = "lmscnet";
  s.planner["ranav"]["lmscnet_model"] = "stand-in";
  s.planner["ranav"]["lmscnet_period_s"] = 0.5;
  return s;
}

/// Installs a loader that hands out `completer` for the scope's life (also
/// when a check throws), so that no other test meets the stand-in.
struct StandInLoader {
  explicit StandInLoader(std::shared_ptr<const SceneCompleter> completer, std::string expected_path = "") {
    set_scene_completer_loader([completer, expected_path](const std::string& path) {
      if (!expected_path.empty()) CHECK(path == expected_path);
      return completer;
    });
  }
  ~StandInLoader() { set_scene_completer_loader(nullptr); }
};

}  // namespace

TEST_CASE("learned perception gets a 3-D scan at its period and the robot's altitude, and its classes win",
          "[sim][perception]") {
  auto completer = std::make_shared<OneClassCompleter>(ssc::Tree);
  const Scenario s = standing_person_scene();
  ClassesSeen seen;
  const TrialRecord r = [&] {
    StandInLoader loader(completer, "stand-in");
    return run_trial(s, "ranav", 0, TrialOptions{}, &seen);
  }();
  INFO(r.message);
  REQUIRE(r.outcome == Outcome::Success);
  // One 3-D scan at t = 0, 0.5, 1.0, ... until the goal.
  CHECK(static_cast<double>(completer->heights.size()) == Approx(std::floor(r.flight_s / 0.5) + 1).margin(1));
  for (double z : completer->heights) CHECK(z == 1.3);
  for (long n : completer->occupied) CHECK(n > 100);  // the ground around the robot at least
  for (size_t n : completer->free_size) CHECK(n == ssc::GridSpec().voxel_count());
  // The person is perceived, and as what the completer says.
  REQUIRE_FALSE(seen.classes.empty());
  for (SemanticClass c : seen.classes) CHECK(c == SemanticClass::Tree);
}

TEST_CASE("oracle perception asks for no 3-D scan", "[sim][perception]") {
  auto completer = std::make_shared<OneClassCompleter>(ssc::Tree);
  Scenario s = standing_person_scene();
  s.planner["ranav"]["perception_mode"] = "oracle";
  ClassesSeen seen;
  const TrialRecord r = [&] {
    StandInLoader loader(completer);
    return run_trial(s, "ranav", 0, TrialOptions{}, &seen);
  }();
  CHECK(r.outcome == Outcome::Success);
  CHECK(completer->heights.empty());
  REQUIRE_FALSE(seen.classes.empty());
  for (SemanticClass c : seen.classes) CHECK(c == SemanticClass::Person);
}

namespace {

/// OneClassCompleter that says it was trained on another LiDAR.
class EightChannelCompleter : public OneClassCompleter {
 public:
  EightChannelCompleter() : OneClassCompleter(ssc::Tree) {}
  CompletionSensor sensor() const override {
    CompletionSensor s;
    s.lidar.channels = 8;
    s.lidar.h_resolution_deg = 2.0;
    return s;
  }
};

struct CloudSizes : TrialObserver {
  std::vector<size_t> rays;
  void on_step(const World&, const RobotState&, const Scan*, const Trajectory*) override {}
  void on_scan(const World&, const RobotState&, const Scan& scan, const std::vector<TruthObject>&, const Perception*) override {
    if (scan.cloud) rays.push_back(scan.cloud->rays.size());
  }
};

}  // namespace

TEST_CASE("the closed loop's 3-D LiDAR is the one the completer was trained on", "[sim][perception]") {
  auto completer = std::make_shared<EightChannelCompleter>();
  Scenario s = standing_person_scene();
  s.planner["ranav"]["lmscnet_model"] = "stand-in, 8 channels";
  CloudSizes clouds;
  const TrialRecord r = [&] {
    StandInLoader loader(completer, "stand-in, 8 channels");
    return run_trial(s, "ranav", 0, TrialOptions{}, &clouds);
  }();
  INFO(r.message);
  CHECK(r.outcome == Outcome::Success);
  REQUIRE_FALSE(clouds.rays.empty());
  for (size_t n : clouds.rays) CHECK(n == 180u * 8u);  // 360 / 2 degrees x 8 channels
  CHECK(clouds.rays.size() == completer->heights.size());
}
