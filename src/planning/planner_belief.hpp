// The planner's belief: what a local planner knows about the world, rebuilt
// from its scans only (never ground truth): an inflated occupancy grid for
// every planner and, for the RA-Nav planners, the perceived objects and
// occlusion corners of ScanTracker, from which a risk snapshot is rasterised
// when a plan needs it.
#pragma once
#include <memory>
#include <vector>

#include "common/params.hpp"
#include "perception/local_occupancy_map.hpp"
#include "perception/scan_tracker.hpp"
#include "planning/occupancy_lookup.hpp"
#include "risk/risk_grid_map.hpp"
#include "risk/risk_params.hpp"
#include "search/directional_factor.hpp"
#include "trajectory/cost_terms.hpp"

namespace ranav {

/// How the planner's maps are built.
struct PlannerBeliefParams {
  OccupancyParams map;              // mode "ego": the box is cleared and re-marked per scan
  double obstacle_inflation = 0.099;  // m added to the robot radius (EGO: one cell less 1 mm)
  // Released EGO inflates by obstacle_inflation alone (a point robot); here
  // the robot radius is added by default, because without it a 0.2 m robot
  // plans through gaps narrower than itself (docs/deviations.md).
  bool inflate_by_robot_radius = true;
  // Semantic part (RA-Nav planners only).
  ScanTrackerParams tracker;
  RiskParams risk;
  double occlusion_sigma_m = 1.0;  // m, extent of an occlusion corner's Type III source
  double risk_margin_m = 3.0;      // m, margin of the risk raster around start and target
  PlannerBeliefParams();
  /// The occupancy fields (every planner).
  void describe_occupancy(ParamTable& t);
  /// The semantic fields (RA-Nav planners).
  void describe_semantic(ParamTable& t);
};

/// The risk of the region a plan needs, on a crop of the occupancy grid.
struct RiskSnapshot {
  OccupancyGrid occupancy;                      // the crop, same geometry as `risk`
  RiskGridMap risk;
  std::vector<DynamicObstacleState> dynamic;    // Type II objects for R-A*'s G term
  PredictedObjects predicted;                   // Type II and III objects for Jr (active set empty)
};

/// The planner's belief about the world, updated from each scan.
class PlannerBelief {
 public:
  /// `semantic` turns the tracker and the risk snapshot on; the tracker's
  /// label noise (perception_mode=noisy) draws from `label_noise`.
  PlannerBelief(const PlannerBeliefParams& params, bool semantic, double robot_radius,
             RandomStream label_noise = RandomStream(0));

  /// Integrates one scan.
  void update(const Scan& scan);
  /// The inflated occupancy grid (nonzero = blocked).
  const OccupancyGrid& occupancy() const { return map_.grid(); }
  const LocalOccupancyMap& map() const { return map_; }
  bool semantic() const { return tracker_ != nullptr; }
  /// The tracker behind the perceived objects (null without the semantic part).
  const Perception* perception() const { return tracker_.get(); }
  /// 3-D scans wanted per simulated second (learned perception), else 0.
  double cloud_period_s() const { return tracker_ ? tracker_->cloud_period_s() : 0.0; }
  CompletionSensor cloud_sensor() const { return tracker_ ? tracker_->cloud_sensor() : CompletionSensor{}; }
  /// Perceived objects (empty without the semantic part).
  const std::vector<PerceivedObject>& objects() const;
  /// Rasterises the risk over the box around `a` and `b` (plus the margin).
  /// Needs the semantic part. `previous`, when given, is the snapshot of the
  /// last plan: when its raster has this one's cells and the same sources bit
  /// for bit (a retry on the same scan), that raster is moved into the new
  /// snapshot with the cells it has computed, which are the values a new
  /// raster would compute, instead of computing them again; otherwise that
  /// raster is freed first. `previous` must come from this belief (the same
  /// risk parameters); its raster is spent either way.
  RiskSnapshot risk_snapshot(const Vec2& a, const Vec2& b, RiskSnapshot* previous = nullptr) const;

 private:
  PlannerBeliefParams params_;
  LocalOccupancyMap map_;
  std::unique_ptr<ScanTracker> tracker_;
};

/// The risk source of a perceived object.
RiskSource risk_source_of(const PerceivedObject& o);

}  // namespace ranav
