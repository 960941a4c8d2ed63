#include "render/trial_trace.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ranav {

namespace {
/// Samples per second of simulated time when a trajectory is stored for drawing.
constexpr double kPlanSamplesPerSecond = 20.0;
/// Upper bound on the samples of one stored trajectory.
constexpr int kMaxPlanSamples = 400;

nlohmann::json vec_json(const Vec2& v) { return nlohmann::json::array({v.x(), v.y()}); }
}  // namespace

std::optional<Vec2> TrialTrace::collision_point() const {
  if (!record || record->outcome != Outcome::Collision || path.empty()) return std::nullopt;
  return path.back();
}

size_t TrialTrace::frame_at(double t) const {
  size_t best = 0;
  for (size_t i = 0; i < frames.size(); ++i)
    if (frames[i].robot.t <= t) best = i;
  return best;
}

nlohmann::json frame_to_json(const TrialTrace& trace, size_t i) {
  const TraceFrame& f = trace.frames.at(i);
  nlohmann::json j;
  j["t"] = f.robot.t;
  j["step"] = f.step;
  j["robot"] = {{"p", vec_json(f.robot.p)}, {"v", vec_json(f.robot.v)}, {"a", vec_json(f.robot.a)}};
  j["objects"] = nlohmann::json::array();
  for (const auto& o : f.objects)
    j["objects"].push_back({{"index", o.index},
                            {"id", trace.scenario.obstacles.at(static_cast<size_t>(o.index)).id},
                            {"p", vec_json(o.p)},
                            {"v", vec_json(o.v)},
                            {"moving", o.moving}});
  j["perceived"] = nlohmann::json::array();
  if (f.scan >= 0)
    for (const auto& o : trace.scans.at(static_cast<size_t>(f.scan)).perceived) j["perceived"].push_back(to_json(o));
  j["plan"] = f.plan;
  return j;
}

std::string trace_to_jsonl(const TrialTrace& trace) {
  std::ostringstream os;
  for (size_t i = 0; i < trace.frames.size(); ++i) os << frame_to_json(trace, i).dump() << "\n";
  return os.str();
}

TraceRecorder::TraceRecorder(const RenderParams& params, const ScanTrackerParams& tracker)
    : params_(params), tracker_(tracker) {}

TraceFrame TraceRecorder::make_frame(const World& world, const RobotState& state) const {
  TraceFrame f;
  f.step = world.step_index();
  f.robot = state;
  const auto& states = world.obstacle_states();
  f.objects.reserve(states.size());
  for (size_t i = 0; i < states.size(); ++i)
    f.objects.push_back({static_cast<int>(i), states[i].p, states[i].v, states[i].moving});
  f.scan = static_cast<int>(trace_.scans.size()) - 1;
  f.plan = static_cast<int>(trace_.plans.size()) - 1;
  return f;
}

void TraceRecorder::on_step(const World& world, const RobotState& state, const Scan* scan,
                            const Trajectory* trajectory) {
  if (!started_) {
    trace_.scenario = world.scenario();
    started_ = true;
  }
  trace_.path.push_back(state.p);
  if (scan && scan->t != last_scan_t_) {
    last_scan_t_ = scan->t;
    tracker_.update(*scan);
    TraceScan s;
    s.t = scan->t;
    s.origin = scan->origin;
    for (const auto& r : scan->rays)
      if (r.hit) s.hits.push_back(r.point);
    s.perceived = tracker_.objects();
    trace_.scans.push_back(std::move(s));
  }
  // Comparing with the previous pointer only is safe: the loop holds the old
  // trajectory until the new one replaces it, so the two never share an address.
  if (trajectory && (trajectory != last_traj_ || trajectory->start_time() != last_traj_start_)) {
    last_traj_ = trajectory;
    last_traj_start_ = trajectory->start_time();
    TracePlan p;
    p.start_time = trajectory->start_time();
    p.end_time = trajectory->end_time();
    const double span = std::max(0.0, p.end_time - p.start_time);
    const int n = std::clamp(static_cast<int>(std::ceil(span * kPlanSamplesPerSecond)), 1, kMaxPlanSamples);
    for (int k = 0; k <= n; ++k) p.points.push_back(trajectory->sample(p.start_time + span * k / n).p);
    trace_.plans.push_back(std::move(p));
  }
  TraceFrame f = make_frame(world, state);
  if (world.step_index() % params_.trace_every_steps == 0) {
    trace_.frames.push_back(std::move(f));
    pending_.reset();
  } else {
    pending_ = std::move(f);
  }
}

void TraceRecorder::on_end(const TrialRecord& record) {
  if (pending_) trace_.frames.push_back(std::move(*pending_));
  pending_.reset();
  trace_.planner = record.planner;
  trace_.trial = record.trial;
  trace_.record = record;
}

}  // namespace ranav
