#include "sim/trial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <new>
#include <numeric>
#include <optional>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "control/plant.hpp"
#include "control/point_mass.hpp"
#include "metrics/flight_quality.hpp"
#include "scenario/randomize.hpp"
#include "sensing/lidar2d.hpp"
#include "sensing/lidar3d.hpp"
#include "sim/delay_line.hpp"
#include "sim/perception_measure.hpp"
#include "sim/planner_registry.hpp"
#include "common/thread_cpu_clock.hpp"
#include "sim/trajectory_hash.hpp"
#include "sim/trial_observer.hpp"

namespace ranav {

void TrialLoopParams::describe(ParamTable& t) {
  t.add("standing_window_s", standing_window_s,
        "a sudden-start obstacle hit less than this after it began walking counts as standing (s)", 0, 1e3);
  t.add("no_trajectory_timeout_s", no_trajectory_timeout_s,
        "failure when the planner has produced no trajectory by this time (s)", 0, 1e6);
  t.add("controller_kp", controller.kp, "position gain of the tracking controller (1/s^2)", 0, 1e4);
  t.add("controller_kd", controller.kd, "velocity gain of the tracking controller (1/s)", 0, 1e3);
  t.add("velocity_iterations", world.velocity_iterations, "Box2D velocity iterations per step", 1, 100);
  t.add("position_iterations", world.position_iterations, "Box2D position iterations per step", 1, 100);
}

namespace {

/// A rate-driven event (scan, planning call) is due at the first step whose
/// time reaches n / rate; this tolerance (in steps) absorbs rounding of n * dt.
constexpr double kScheduleTolerance = 1e-6;

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

/// Calls at a fixed rate of simulated time, on the step grid.
class Schedule {
 public:
  Schedule(double rate_hz, double dt) : period_(1.0 / rate_hz), dt_(dt) {}
  /// True (once) when the event is due at time t.
  bool due(double t) {
    if (t + kScheduleTolerance * dt_ < static_cast<double>(count_) * period_) return false;
    ++count_;
    return true;
  }

 private:
  double period_, dt_;
  long count_ = 0;
};

PlantParams plant_params(const RobotSpec& robot) {
  PlantParams p;
  p.a_max = robot.a_max;
  p.v_max = robot.v_max;
  p.actuation_tau_s = robot.actuation_tau_s;
  p.jerk_max = robot.jerk_max;
  p.tracking_noise = robot.tracking_noise;
  p.tracking_noise_tau_s = robot.tracking_noise_tau_s;
  return p;
}

/// A scan on its way to the planner, with the world's objects at its capture
/// (what the planner's perception of it is measured against).
struct CapturedScan {
  Scan scan;
  std::vector<TruthObject> truth;
};

/// The mutable state of one trial in flight.
class TrialRun {
 public:
  TrialRun(const Scenario& drawn, const std::string& planner_name, int trial, const TrialOptions& opt,
           std::unique_ptr<Planner> planner, TrialObserver* observer, TrialRecord& rec)
      : s_(drawn),
        name_(planner_name),
        opt_(opt),
        world_(drawn, opt.loop.world,
               RandomStream(opt.master_seed, drawn.name, static_cast<uint64_t>(trial), "people")),
        lidar_(drawn.sensor, RandomStream(opt.master_seed, drawn.name, static_cast<uint64_t>(trial), "sensor")),
        planner_(std::move(planner)),
        trial_(trial),
        controller_(opt.loop.controller),
        plant_(plant_params(drawn.robot),
               RandomStream(opt.master_seed, drawn.name, static_cast<uint64_t>(trial), "plant")),
        scans_in_(delay_steps(drawn.sensor.latency_s, drawn.step_s)),
        trajectories_in_(delay_steps(drawn.robot.planning_latency_s, drawn.step_s)),
        observer_(observer),
        rec_(rec),
        quality_(drawn.robot.start, drawn.robot.goal, drawn.step_s, drawn.trials.lateral_dead_band) {
    limits_.radius = drawn.robot.radius;
    limits_.v_max = drawn.robot.v_max;
    limits_.a_max = drawn.robot.a_max;
  }

  void fly();
  /// Fills the fields that summarise the flown part (also after an error).
  void summarise();

 private:
  RobotState state() const;
  /// The CPU time (ms) of the planner call that began at thread CPU time `cpu0` (s).
  double call_ms(double cpu0) const;
  /// Ends the trial with outcome `o`.
  void end(Outcome o, std::string message = {});
  void plan(const RobotState& st);
  /// Compares the planner's perceived objects with the world's, once per scan.
  void measure_perception();
  Vec2 command(const RobotState& st);
  /// Takes a scan at `st` and sends it on its way to the planner.
  void capture(const RobotState& st, std::optional<Schedule>& clouds, std::optional<Lidar3D>& lidar3d);

  const Scenario& s_;
  std::string name_;
  const TrialOptions& opt_;
  World world_;
  Lidar2D lidar_;
  std::unique_ptr<Planner> planner_;
  int trial_;
  TrackingController controller_;
  Plant plant_;
  DelayLine<CapturedScan> scans_in_;         // sensor latency
  DelayLine<TrajectoryPtr> trajectories_in_;  // planning latency
  TrialObserver* observer_;
  TrialRecord& rec_;
  RobotLimits limits_;
  std::optional<Scan> scan_;                 // the latest scan the planner has received
  std::vector<TruthObject> scan_truth_;     // the world's objects when scan_ was taken
  TrajectoryPtr trajectory_;                // the trajectory being flown
  bool produced_ = false;                   // the planner has produced a trajectory
  Vec2 accel_ = Vec2::Zero();
  TrajectoryHash hash_;
  double path_length_ = 0.0;
  double min_clearance_ = std::numeric_limits<double>::infinity();
  std::vector<double> plan_ms_;
  std::vector<double> replan_ms_;  // the calls that ran a search or an optimisation
  std::vector<double> integrate_ms_;  // Planner::integrate, once per scan
  double integrated_scan_t_ = -std::numeric_limits<double>::infinity();
  std::string last_failure_;  // the planner's last failed call, for the record's message
  PerceptionMeasure perception_measure_;
  double measured_scan_t_ = -1.0;
  bool ended_ = false;
  FlightQuality quality_;  // how it flew, from the executed velocities
};

/// Timing samples as stored in the record: at 0.1 us, finer than the
/// clock's run-to-run noise, so that a 40-trial results file stays a few MB
/// (the statistics are computed from the unrounded samples).
std::vector<double> stored_samples(const std::vector<double>& ms) {
  std::vector<double> out(ms.size());
  std::transform(ms.begin(), ms.end(), out.begin(), [](double x) { return std::round(x * 1e4) / 1e4; });
  return out;
}

RobotState TrialRun::state() const {
  RobotState st;
  st.t = world_.time();
  st.p = world_.robot_position();
  st.v = world_.robot_velocity();
  st.a = accel_;
  return st;
}

double TrialRun::call_ms(double cpu0) const {
  const double own = (thread_cpu_seconds() - cpu0) * 1e3;
  const double elsewhere = planner_->call_cpu_ms();
  return elsewhere >= 0.0 ? elsewhere : own;
}

void TrialRun::end(Outcome o, std::string message) {
  rec_.outcome = o;
  rec_.message = std::move(message);
  ended_ = true;
}

void TrialRun::plan(const RobotState& st) {
  PlannerInput in;
  in.t = st.t;
  in.state = st;
  in.goal = s_.robot.goal;
  in.limits = limits_;
  in.scan = scan_ ? &*scan_ : nullptr;
  if (scan_ && scan_->t > integrated_scan_t_) {
    integrated_scan_t_ = scan_->t;
    const double t0 = thread_cpu_seconds();
    planner_->integrate(*scan_);
    integrate_ms_.push_back(call_ms(t0));
  }
  const double cpu0 = thread_cpu_seconds();
  PlanResult r = planner_->plan(in);
  plan_ms_.push_back(call_ms(cpu0));
  if (r.planned) replan_ms_.push_back(plan_ms_.back());
  ++rec_.plan_calls;
  measure_perception();
  switch (r.status) {
    case PlanResult::Status::Ok:
      if (r.trajectory) {
        trajectories_in_.push(world_.step_index(), std::move(r.trajectory));
        produced_ = true;
        ++rec_.replans;
      }
      break;
    case PlanResult::Status::Keep: break;
    case PlanResult::Status::Failed:
      if (!r.message.empty()) last_failure_ = r.message;
      break;
    case PlanResult::Status::Infeasible:
      end(Outcome::Failure, "planner: infeasible" + (r.message.empty() ? "" : ": " + r.message));
      break;
  }
}

void TrialRun::measure_perception() {
  const Perception* perception = planner_->perception();
  if (!perception || !scan_ || scan_->t <= measured_scan_t_) return;
  measured_scan_t_ = scan_->t;
  perception_measure_.add_frame(scan_->t, scan_truth_, perception->objects());
}

Vec2 TrialRun::command(const RobotState& st) {
  TrajectoryPoint ref;
  if (trajectory_) {
    ref = trajectory_->sample(st.t);
  } else {
    ref.p = st.p;  // no plan yet: brake and hold
  }
  if (!finite(ref.p) || !finite(ref.v) || !finite(ref.a)) {
    end(Outcome::Error, "planner trajectory is not finite at t=" + std::to_string(st.t));
    return Vec2::Zero();
  }
  const Vec2 a = controller_.acceleration(st.p, st.v, ref, limits_.a_max);
  const Vec2 v_next = plant_.next_velocity(st.v, a, s_.step_s);
  // A finite reference can still overflow the controller (a reference 1e308 m away).
  if (!finite(v_next)) {
    end(Outcome::Error, "velocity command is not finite at t=" + std::to_string(st.t));
    return Vec2::Zero();
  }
  return v_next;
}

void TrialRun::capture(const RobotState& st, std::optional<Schedule>& clouds, std::optional<Lidar3D>& lidar3d) {
  CapturedScan c{lidar_.scan(world_, st.t), {}};
  if (clouds && clouds->due(st.t))
    c.scan.cloud = std::make_shared<const Scan3D>(lidar3d->scan(world_, Vec3(st.p.x(), st.p.y(), s_.robot.altitude)));
  if (planner_->perception() || observer_) c.truth = truth_objects(world_);
  scans_in_.push(world_.step_index(), std::move(c));
}

void TrialRun::fly() {
  // Here, not at construction, so that a planner that starts something with
  // its stream (an exec planner's child) fails as the trial's outcome.
  planner_->set_random_stream(
      RandomStream(opt_.master_seed, s_.name, static_cast<uint64_t>(trial_), "planner:" + name_));
  const double dt = s_.step_s;
  const double rate = planner_->rate_hz();
  if (!(rate > 0.0) || !std::isfinite(rate)) {
    end(Outcome::Error, "planner rate_hz is not a positive number");
    return;
  }
  Schedule scans(1.0 / lidar_.period(), dt), plans(rate, dt);
  const long timeout_steps = static_cast<long>(std::ceil(s_.trials.timeout_s / dt - kScheduleTolerance));
  const long step_cap = s_.trials.max_steps;

  RobotState st = state();
  planner_->reset(st, s_.robot.goal, limits_);
  // A 3-D scan at the robot's altitude with the 2-D scan, at the period the
  // planner's perception asks for (learned semantics; the planners fly on
  // the 2-D scan either way), with the LiDAR and tree solids the network
  // was trained on.
  const double cloud_period = planner_->cloud_period_s();
  std::optional<Schedule> clouds;
  std::optional<Lidar3D> lidar3d;
  if (cloud_period > 0.0 && std::isfinite(cloud_period)) {
    clouds.emplace(1.0 / cloud_period, dt);
    const CompletionSensor sensor = planner_->cloud_sensor();
    lidar3d.emplace(sensor.lidar, sensor.tree,
                    RandomStream(opt_.master_seed, s_.name, static_cast<uint64_t>(trial_), "lidar3d"));
  }
  hash_.add(st.p, st.v);
  min_clearance_ = world_.clearance();
  for (;;) {
    st = state();
    if (observer_) observer_->on_step(world_, st, scan_ ? &*scan_ : nullptr, trajectory_.get());
    if (!finite(st.p) || !finite(st.v)) {
      end(Outcome::Error, "non-finite robot state at t=" + std::to_string(st.t));
      return;
    }
    if (const auto& hit = world_.collision()) {
      rec_.collided_with = hit->id;
      rec_.collided_class = hit->obstacle >= 0 ? to_string(hit->cls) : "bounds";
      rec_.collided_was_standing =
          hit->obstacle >= 0 && world_.was_standing(hit->obstacle, opt_.loop.standing_window_s);
      end(Outcome::Collision);
      return;
    }
    if ((st.p - s_.robot.goal).norm() <= s_.trials.goal_tolerance) {
      end(Outcome::Success);
      return;
    }
    if (world_.step_index() >= timeout_steps) {
      end(Outcome::Timeout);
      return;
    }
    // Not a timeout: the planner was not given the scenario's timeout_s, so
    // the harness, not the planner, ended the trial and its result is unknown.
    if (world_.step_index() >= step_cap) {
      end(Outcome::Error, "step cap trials.max_steps=" + std::to_string(step_cap) + " reached at t=" +
                              std::to_string(st.t) + " s, before timeout_s");
      return;
    }
    if (scans.due(st.t)) capture(st, clouds, lidar3d);
    std::optional<CapturedScan> delivered = scans_in_.take_due(world_.step_index());
    if (delivered) {
      scan_ = std::move(delivered->scan);
      scan_truth_ = std::move(delivered->truth);
    }
    if (plans.due(st.t)) plan(st);
    if (std::optional<TrajectoryPtr> next = trajectories_in_.take_due(world_.step_index())) trajectory_ = *next;
    if (delivered && observer_) observer_->on_scan(world_, st, *scan_, scan_truth_, planner_->perception());
    if (ended_) return;
    if (!produced_ && st.t >= opt_.loop.no_trajectory_timeout_s) {
      end(Outcome::Failure, "planner produced no trajectory in " +
                                std::to_string(opt_.loop.no_trajectory_timeout_s) + " s" +
                                (last_failure_.empty() ? "" : " (last failed call: " + last_failure_ + ")"));
      return;
    }
    const Vec2 v_next = command(st);
    if (ended_) return;
    world_.set_robot_velocity(v_next);
    world_.step();
    accel_ = (v_next - st.v) / dt;
    const Vec2& p = world_.robot_position();
    path_length_ += (p - st.p).norm();
    min_clearance_ = std::min(min_clearance_, world_.clearance());
    hash_.add(p, world_.robot_velocity());
    quality_.add_velocity(world_.robot_velocity());
  }
}

void TrialRun::summarise() {
  rec_.flight_s = world_.time();
  rec_.path_length_m = path_length_;
  // Finite for JSON: without obstacles in reach the clearance is capped at
  // the size of the world; an overlap counts as zero distance.
  const double cap = (s_.bounds_max - s_.bounds_min).norm();
  rec_.min_clearance_m = std::clamp(min_clearance_, 0.0, cap);
  rec_.trajectory_hash = hash_.hex();
  rec_.plan_ms_samples = stored_samples(plan_ms_);
  if (planner_->perception()) rec_.extra["perception"] = perception_measure_.summary().to_json();
  const nlohmann::json flew =
      quality_.to_json(path_length_, rec_.flight_s, s_.robot.v_max, s_.robot.a_max, s_.trials.goal_tolerance);
  for (auto it = flew.begin(); it != flew.end(); ++it) rec_.extra[it.key()] = it.value();
  if (!plan_ms_.empty()) {
    rec_.plan_ms_mean = std::accumulate(plan_ms_.begin(), plan_ms_.end(), 0.0) / static_cast<double>(plan_ms_.size());
    rec_.plan_ms_p50 = percentile(plan_ms_, 50);
    rec_.plan_ms_p90 = percentile(plan_ms_, 90);
    rec_.plan_ms_p99 = percentile(plan_ms_, 99);
    rec_.plan_ms_max = *std::max_element(plan_ms_.begin(), plan_ms_.end());
  }
  // The calls that planned, without the execution checks that only looked at
  // the trajectory: the figure the papers report as planning time.
  rec_.extra["replan_calls"] = static_cast<int>(replan_ms_.size());
  const bool any = !replan_ms_.empty();
  rec_.extra["replan_ms_mean"] =
      any ? std::accumulate(replan_ms_.begin(), replan_ms_.end(), 0.0) / static_cast<double>(replan_ms_.size()) : 0.0;
  rec_.extra["replan_ms_p50"] = percentile(replan_ms_, 50);
  rec_.extra["replan_ms_p90"] = percentile(replan_ms_, 90);
  rec_.extra["replan_ms_p99"] = percentile(replan_ms_, 99);
  rec_.extra["replan_ms_max"] = percentile(replan_ms_, 100);
  rec_.extra["replan_ms_samples"] = stored_samples(replan_ms_);
  // Mapping and perception per scan (Planner::integrate), outside plan_ms.
  rec_.extra["integrate_ms_mean"] =
      integrate_ms_.empty() ? 0.0
                            : std::accumulate(integrate_ms_.begin(), integrate_ms_.end(), 0.0) /
                                  static_cast<double>(integrate_ms_.size());
  rec_.extra["integrate_ms_p50"] = percentile(integrate_ms_, 50);
  rec_.extra["integrate_ms_p99"] = percentile(integrate_ms_, 99);
}

}  // namespace

TrialRecord run_trial(const Scenario& scenario, const std::string& planner_name, int trial_index,
                      const TrialOptions& options) {
  return run_trial(scenario, planner_name, trial_index, options, nullptr);
}

TrialRecord run_trial(const Scenario& scenario, const std::string& planner_name, int trial_index,
                      const TrialOptions& options, TrialObserver* observer) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_seconds();
  TrialRecord rec;
  rec.scenario = scenario.name;
  rec.planner = planner_name;
  rec.trial = trial_index;
  rec.seed = options.master_seed;
  if (const nlohmann::json source = planner_source(planner_name); !source.is_null())
    rec.extra["planner_source"] = source;

  // Input faults (unknown planner, bad parameters, a bad scenario) throw.
  const Scenario drawn = draw_trial(scenario, options.master_seed, trial_index);
  nlohmann::json params = nlohmann::json::object();
  if (drawn.planner.is_object() && drawn.planner.contains(planner_name)) params = drawn.planner[planner_name];
  std::unique_ptr<Planner> planner = make_planner(planner_name, params, trial_index);
  TrialRun run(drawn, planner_name, trial_index, options, std::move(planner), observer, rec);

  // From here on every fault is the trial's outcome.
  try {
    run.fly();
  } catch (const std::bad_alloc&) {
    rec.outcome = Outcome::Error;
    rec.message = kOutOfMemoryMessage;
  } catch (const std::exception& e) {
    rec.outcome = Outcome::Error;
    rec.message = std::string("exception: ") + e.what();
  } catch (...) {
    rec.outcome = Outcome::Error;
    rec.message = "unknown exception";
  }
  run.summarise();
  // Which members of each group started (only scenarios with groups carry the field).
  for (const Group& g : drawn.groups) rec.extra["group_starters"][g.id] = g.starters;
  rec.sim_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  // The whole trial's thread CPU time (world, sensing, planning, control): with
  // flight_s it gives simulated seconds per CPU second. A timing ("_ms").
  rec.extra["trial_cpu_ms"] = (thread_cpu_seconds() - cpu0) * 1e3;
  if (observer) observer->on_end(rec);
  return rec;
}

}  // namespace ranav
