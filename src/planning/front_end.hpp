// The front end of a local planner: the initial uniform B-spline the back-end
// optimises. Two strategies share one interface:
//  - EgoFrontEnd: EGO-Planner's obstacle-blind initial path
//    (shared/notes/ego-planner.md step 1);
//  - RiskAStarFrontEnd: RA-Nav's R-A* path on the risk map from the current
//    state to the local target (paper Section V-A), optionally with its
//    control points shifted along -grad R (eq. 13, errata 16).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "common/params.hpp"
#include "planning/occupancy_lookup.hpp"
#include "planning/planner_belief.hpp"
#include "search/rastar_params.hpp"
#include "search/risk_informed_astar.hpp"
#include "trajectory/risk_initialisation.hpp"
#include "trajectory/trajectory.hpp"
#include "trajectory/uniform_bspline.hpp"

namespace ranav {

/// Sampling of the initial path (EGO's released values).
struct FrontEndParams {
  double ctrl_pt_dist = 0.4;  // m between samples of the initial path (EGO: 0.4)
  double ts_factor = 1.2;     // knot interval ts = ctrl_pt_dist / v_max x ts_factor (EGO: 1.2)
  int min_segments = 4;       // fewest samples-1 (7 control points: at least one free)
  double replan_sample_dt = 0.02;  // s between samples of the previous trajectory's remainder
  // Q0..Q2 set to reproduce the start state exactly after the least-squares
  // fit (and in refinement); EGO keeps the fit, which holds it closely only.
  bool pin_start = false;
  // A fresh plan shorter than v_max^2 / a_max lasts "trapezoid" 2 sqrt(d / a_max)
  // (rest to rest at a_max) or "released" sqrt(d / a_max), as EGO computes it.
  std::string short_plan_duration = "released";
  // A replan's initial path after the previous trajectory's remainder:
  // "straight" to the target, resampled into equal pieces of about
  // ctrl_pt_dist; or "quintic", EGO's: a quintic from the remainder's end
  // state to the target over 2 |d| / v_max, the whole resampled every
  // ctrl_pt_dist with the target appended, and a fresh polynomial instead
  // when that path has more than 3 x horizon / ctrl_pt_dist points.
  std::string replan_path = "quintic";
  // The random retry's path through its point: "two_quintics" meeting there
  // at the mean velocity, over the time of the path through the point; or
  // "min_snap", EGO's one minimum-snap polynomial, half of the straight
  // plan's time on each side (the point's velocity and acceleration free).
  std::string random_retry_path = "min_snap";
  // How a fresh plan's polynomial (the random retry's too) is sampled:
  // "intervals", an even split of its duration into ceil(T / ts) intervals
  // (at least min_segments), the target the last sample; or "released",
  // EGO's: every ts from 0 while t < T (the target itself not sampled, the
  // end acceleration the polynomial's at the last sample), ts divided by 1.5
  // until neighbouring samples are at most 1.5 ctrl_pt_dist apart and there
  // are at least 7.
  std::string fresh_sampling = "intervals";
  double planning_horizon = 7.5;  // for that limit (set from the FSM's, not a --set key)
  void describe(ParamTable& t);
};

/// Where the initial trajectory starts and ends.
struct FrontEndRequest {
  double t0 = 0.0;                       // start time of the new trajectory
  TrajectoryPoint start;                 // state at t0
  Vec2 target = Vec2::Zero();            // local target
  Vec2 target_vel = Vec2::Zero();        // velocity at the local target
  const Trajectory* previous = nullptr;  // the trajectory being replaced (null: fresh plan)
  double v_max = 2.0;
  double a_max = 3.0;
  const RiskSnapshot* risk = nullptr;    // the risk of the region (RA-Nav front ends)
  std::optional<Vec2> via;               // a fresh path passes here (EGO's random retry)
};

/// A strategy that makes the initial trajectory.
class FrontEnd {
 public:
  virtual ~FrontEnd() = default;
  /// The initial spline, its start pinned to `req.start`; nullopt when none.
  virtual std::optional<UniformBspline> initial_trajectory(const FrontEndRequest& req) = 0;
  /// True when the strategy needs `req.risk`.
  virtual bool needs_risk() const { return false; }
};

/// EGO-Planner's front end: a fresh plan is one quintic segment whose
/// duration is the trapezoidal-velocity time; a replan is the remainder of the
/// previous trajectory plus a segment to the new target (FrontEndParams::
/// replan_path), resampled every ctrl_pt_dist. Neither looks at obstacles.
class EgoFrontEnd : public FrontEnd {
 public:
  explicit EgoFrontEnd(FrontEndParams params) : params_(params) {}
  std::optional<UniformBspline> initial_trajectory(const FrontEndRequest& req) override;

 private:
  std::optional<UniformBspline> fresh(const FrontEndRequest& req, double ts_nominal) const;
  std::optional<UniformBspline> replan_straight(const FrontEndRequest& req, double ts) const;
  std::optional<UniformBspline> replan_quintic(const FrontEndRequest& req, double ts) const;

  FrontEndParams params_;
};

/// RA-Nav's front end: R-A* on the risk snapshot from the start to the local
/// target, resampled every ctrl_pt_dist and fitted; with `shift` the free
/// control points with R >= R_thresh move r_d along -grad R (eq. 13). When
/// R-A* finds no path (e.g. the start cell is inflated), EGO's front end is used.
class RiskAStarFrontEnd : public FrontEnd {
 public:
  RiskAStarFrontEnd(FrontEndParams params, RAStarParams rastar, RiskInitialisationParams init,
                    bool shift);
  std::optional<UniformBspline> initial_trajectory(const FrontEndRequest& req) override;
  bool needs_risk() const override { return true; }

 private:
  FrontEndParams params_;
  RiskInitialisationParams init_;
  bool shift_;
  RiskInformedAStar search_;
  EgoFrontEnd fallback_;
};

/// Resamples a polyline into `segments` + 1 points equally spaced in arc length.
std::vector<Vec2> resample_polyline(const std::vector<Vec2>& pts, int segments);
/// Length of a polyline.
double polyline_length(const std::vector<Vec2>& pts);
/// The trapezoidal-velocity time to cover `dist` from rest to rest.
double trapezoid_duration(double dist, double v_max, double a_max);
/// A fresh plan's duration: the trapezoidal time, or EGO's with sqrt(d / a_max) for short ones.
double fresh_plan_duration(double dist, double v_max, double a_max, const FrontEndParams& params);

}  // namespace ranav
