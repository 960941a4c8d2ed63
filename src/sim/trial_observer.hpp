// A read-only window on a running trial, for the renderer and --trace: the
// trial loop calls it and ignores it otherwise, so watching a trial cannot
// change it.
#pragma once
#include "metrics/trial_record.hpp"
#include "planning/planner.hpp"
#include "sensing/scan.hpp"
#include "sim/perception_measure.hpp"
#include "trajectory/trajectory.hpp"
#include "world/world.hpp"

namespace ranav {

class TrialObserver {
 public:
  virtual ~TrialObserver() = default;
  /// Called once per step before the controller acts, including the first
  /// and the final state. `scan` is the latest scan (null before the first),
  /// `trajectory` the one being tracked (null before the first plan).
  virtual void on_step(const World& world, const RobotState& state, const Scan* scan,
                       const Trajectory* trajectory) = 0;
  /// Called once per scan, in the step the planner receives it (its capture
  /// step plus the sensor latency), after that step's planning call (if one
  /// was due), so that `perception` (the planner's own; null for a planner
  /// without one) holds what the planner had made of the scans by then.
  /// `truth` is the world's objects when the scan was taken.
  virtual void on_scan(const World& world, const RobotState& state, const Scan& scan,
                       const std::vector<TruthObject>& truth, const Perception* perception) {}
  /// Called once with the finished record.
  virtual void on_end(const TrialRecord& record) {}
};

}  // namespace ranav
