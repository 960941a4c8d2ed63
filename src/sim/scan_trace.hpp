// The per-frame trace of `ranav run --trace`: one JSON line per LiDAR scan
// with the robot's state, the world's true objects and the objects (and
// occlusion corners) the planner's perception held after that step's
// planning call. A frame per scan, not per step, because perception changes
// only when a scan arrives; the robot's state between scans is the
// trajectory the records already describe. ScanTraceRecorder is a
// TrialObserver, so recording cannot change the trial.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "sim/trial_observer.hpp"

namespace ranav {

/// One frame: {frame, t, step, robot{p, v}, objects[...], perceived[...],
/// occlusion_corners[...]}, the last two only for a planner with a perception. A true
/// object is {index, id, class, type, p, v, moving, height, shape}, with
/// `type` its true obstacle type and `shape` its footprint where it is now
/// ({kind: circle, radius} | {kind: box, half_extent, yaw} | {kind: polygon,
/// vertices}), plus `motion: "social_force"` for a social-force person and
/// `group` (its id) and `group_starter` (drawn to start in this trial) for a
/// group member; a perceived object is to_json(PerceivedObject); a corner is
/// {p, weight, shadow_dir}.
/// `truth` is the world's objects at the scan's capture (the planner receives
/// a scan a sensor latency later, and `step` and `robot` are of that step).
nlohmann::json scan_frame_json(long frame, const World& world, const RobotState& state, const Scan& scan,
                               const std::vector<TruthObject>& truth, const Perception* perception);

/// Collects the frames of one trial as JSON lines.
class ScanTraceRecorder : public TrialObserver {
 public:
  void on_step(const World& world, const RobotState& state, const Scan* scan,
               const Trajectory* trajectory) override {}
  void on_scan(const World& world, const RobotState& state, const Scan& scan,
               const std::vector<TruthObject>& truth, const Perception* perception) override;
  /// The frames so far, one JSON object a line.
  const std::string& jsonl() const { return jsonl_; }
  long frames() const { return frames_; }

 private:
  std::string jsonl_;
  long frames_ = 0;
};

}  // namespace ranav
