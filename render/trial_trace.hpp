// What the renderers draw, collected while a trial runs: the drawn scenario,
// the executed path at every step, and decimated frames (robot state, the
// ground truth of the obstacles, what perception made of the scans, the latest
// scan and the tracked trajectory). TraceRecorder is a TrialObserver: it only
// reads, so a trial with a recorder has the same record as one without.
// A trace serialises to JSON lines (one per frame) for `ranav render --trace`
// (`ranav run --trace` writes the per-scan trace of sim/scan_trace.hpp).
#pragma once
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "metrics/trial_record.hpp"
#include "perception/perceived_object.hpp"
#include "perception/scan_tracker.hpp"
#include "planning/planner.hpp"
#include "render/render_params.hpp"
#include "scenario/scenario.hpp"
#include "sim/trial_observer.hpp"

namespace ranav {

/// Ground truth of one obstacle in one frame.
struct TrueObjectState {
  int index = -1;  // into Scenario::obstacles
  Vec2 p = Vec2::Zero();
  Vec2 v = Vec2::Zero();
  bool moving = false;
};

/// The hits of one scan.
struct TraceScan {
  double t = 0.0;
  Vec2 origin = Vec2::Zero();
  std::vector<Vec2> hits;                 // end points of the rays that hit something
  std::vector<PerceivedObject> perceived; // the recorder's tracker after this scan
};

/// A tracked trajectory, sampled for drawing.
struct TracePlan {
  double start_time = 0.0, end_time = 0.0;
  std::vector<Vec2> points;  // sampled from start_time to end_time
};

/// One decimated step.
struct TraceFrame {
  long step = 0;
  RobotState robot;
  std::vector<TrueObjectState> objects;  // every obstacle, in scenario order
  int scan = -1;  // into TrialTrace::scans; -1 before the first scan
  int plan = -1;  // into TrialTrace::plans; -1 before the first plan
};

/// Everything the renderers need about one trial.
struct TrialTrace {
  Scenario scenario;  // the drawn (randomised) scenario of this trial
  std::string planner;
  int trial = 0;
  std::vector<Vec2> path;  // robot position at every step
  std::vector<TraceFrame> frames;
  std::vector<TraceScan> scans;
  std::vector<TracePlan> plans;
  std::optional<TrialRecord> record;
  /// Where the robot was when it collided (the last position), if it did.
  std::optional<Vec2> collision_point() const;
  /// The last frame at or before time t (the first when t is earlier).
  size_t frame_at(double t) const;
};

/// One JSON object per frame: {t, step, robot{p,v,a}, objects[{index,id,p,v,moving}],
/// perceived[...], plan}.
nlohmann::json frame_to_json(const TrialTrace& trace, size_t frame);
/// The whole trace as JSON lines.
std::string trace_to_jsonl(const TrialTrace& trace);

/// Fills a TrialTrace from the observer hook. Perceived objects come from its
/// own ScanTracker fed with the same scans (default tracker parameters; a
/// planner configured otherwise may perceive slightly differently).
class TraceRecorder : public TrialObserver {
 public:
  explicit TraceRecorder(const RenderParams& params = RenderParams(),
                         const ScanTrackerParams& tracker = ScanTrackerParams());
  void on_step(const World& world, const RobotState& state, const Scan* scan,
               const Trajectory* trajectory) override;
  void on_end(const TrialRecord& record) override;
  const TrialTrace& trace() const { return trace_; }
  TrialTrace take() { return std::move(trace_); }

 private:
  TraceFrame make_frame(const World& world, const RobotState& state) const;
  RenderParams params_;
  ScanTracker tracker_;
  TrialTrace trace_;
  bool started_ = false;
  double last_scan_t_ = -1.0;
  const Trajectory* last_traj_ = nullptr;
  double last_traj_start_ = 0.0;
  std::optional<TraceFrame> pending_;  // the latest step when it was not kept
};

}  // namespace ranav
