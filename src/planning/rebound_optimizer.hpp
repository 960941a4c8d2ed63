// The back-end shared by ego, ranav-rastar and ranav: EGO-Planner's rebound
// loop (Zhou et al., RA-L 2021, Section III-B/C; shared/notes/ego-planner.md
// steps 3-4) around the B-spline optimiser of src/trajectory, with RA-Nav's
// optional dynamic-risk term Jr (paper eq. 14, 19-20 as corrected in
// shared/notes/paper-errata.md items 14-15).
//
//   rebound:  min  ls Js + lc Jc + ld Jd (+ lr Jr), restarted when a control
//             point enters an obstacle no anchor pair accounts for (<= 20
//             times); a colliding result is re-solved with lc doubled (<= 2:
//             EGO's three solves)
//   refine:   when |v| or |a| exceeds its limit by > 5 %, lengthen the
//             spline's time once (EGO's time reallocation) and min ls Js + lfit Jfit + ld Jd
//             (+ lr Jr); a collision after refinement fails the plan.
#pragma once
#include <string>
#include <vector>

#include "common/params.hpp"
#include "planning/anchor_pairs.hpp"
#include "planning/occupancy_lookup.hpp"
#include "trajectory/bspline_optimizer.hpp"
#include "trajectory/cost_terms.hpp"
#include "trajectory/uniform_bspline.hpp"

namespace ranav {

/// Parameters of the rebound loop (EGO's released defaults); the weights and
/// solver settings are the optimiser's (its v_max/a_max come from the robot).
struct ReboundParams {
  BsplineOptimizerParams optimizer;   // weights, dist0, C, forms, L-BFGS settings, max_restarts
  bool use_risk = false;              // Jr on (ranav) or off (ego, ranav-rastar)
  int max_collision_doublings = 2;    // re-solves with lambda_collision doubled after a colliding result (EGO: 2, lambda_c up to 2)
  int max_reallocations = 1;          // time-reallocation + refine rounds per plan (EGO: 1)
  // How the reallocation measures the need to stretch and how it stretches
  // (TimeReallocationParams). The check stays the curve's peak |v| and |a|: EGO's
  // per-axis hull lets a diagonal ask for up to sqrt(2) v_max, which the
  // robot here (like any airframe with a speed limit) cannot fly.
  std::string reallocation_check = "sampled_norm";
  std::string reallocation_stretch = "lengthen_interior";
  double realloc_tolerance = 0.05;    // relative excess over v_max/a_max that triggers reallocation
  double collision_sample_step = 0.05;  // m between samples of the back-end's collision check
  // The check of a solved spline, after the rebound solves and after
  // refinement: "examined" samples the examined part (to the last examined
  // control point's reach) every collision_sample_step; "released" samples
  // EGO's [0, 2/3 T) about one map cell apart along the chord, and a hit
  // within the first knot interval fails the plan at once.
  std::string post_check = "released";
  // A rebound solve that ends in a solver error (failed line search, no
  // descent direction, non-finite cost): "keep_best" goes on from the best
  // point seen; "fail_plan" fails the plan, as EGO skips the planning.
  std::string solver_error = "fail_plan";
  // When the iterate is tested for new obstacles: "released" as EGO (after
  // more than 3 evaluations of a run and once Js per free point is below 0.1;
  // a point within one cell of a known plane is not new; a colliding run
  // with no free point after it, or reaching the cap of 20 rebounds, fails
  // the plan);
  // "every_evaluation" at every evaluation, a point counting as known only
  // behind a plane, such runs dropped, and the test switched off after 20.
  std::string rebound_trigger = "released";
  // When a found obstacle ends the solve: "at_evaluation", at the evaluation
  // that finds it; "next_trial", before the next line-search trial, as EGO's
  // progress callback does, so a solve the line search and the stopping test
  // end at that very point ends converged, with the new pairs unused.
  std::string rebound_stop = "next_trial";
  // Anchor-pair memory (our addition, not in the released EGO): a replan
  // starts from the previous trajectory, which no longer collides, so it
  // gets no pairs and smoothing erodes the clearance plan after plan. With
  // memory, the pairs of the previous plan whose obstacle is still in the map
  // also act on the new control points near them.
  bool pair_memory = false;
  // Refinement pins Q0..Q2 to the start state (set from FrontEndParams::pin_start).
  bool pin_start = false;
  double pair_memory_radius = 1.0;  // m, a remembered pair acts on control points this close to its p
  void describe(ParamTable& t);
};

/// Why a back-end run ended.
enum class ReboundStatus {
  Ok,
  GuideFailed,            // no guide path around a colliding segment
  CollisionAfterRebound,  // still colliding after every lambda_collision doubling
  CollisionAfterRefine,   // the refined spline collides (EGO fails the plan)
  TooManyRebounds,        // the rebound cap was reached (released trigger)
  OpenCollisionRun,       // a colliding run reaches the polygon's end (released trigger)
  CollisionAtStart,       // the solved spline collides within its first knot interval (released check)
  SolverError             // a rebound solve ended in a solver error (solver_error = fail_plan)
};
const char* to_string(ReboundStatus s);

/// What a back-end run did.
struct ReboundResult {
  ReboundStatus status = ReboundStatus::Ok;
  int rebounds = 0;
  int doublings = 0;
  int reallocations = 0;
  int evaluations = 0;
};

/// The problem handed to the back-end besides the spline.
struct ReboundProblem {
  const OccupancyGrid* grid = nullptr;         // inflated occupancy
  const PredictedObjects* predicted = nullptr;  // moving objects for Jr (null or empty: none)
  double v_max = 2.0;
  double a_max = 3.0;
  Vec2 end_vel = Vec2::Zero();  // end velocity kept by time reallocation
  Vec2 frame_origin = Vec2::Zero();  // the trial's start (CostTerms::frame_origin)
};

/// One back-end; keeps its guide-path search buffers between calls.
class ReboundOptimizer {
 public:
  ReboundOptimizer(ReboundParams params, AnchorPairParams anchor_params);

  /// Optimises `spline` in place (its first and last three control points fixed).
  ReboundResult optimize(UniformBspline& spline, const ReboundProblem& problem);

  /// True when the spline's samples over its checked part (post_check) hit the grid.
  bool spline_collides(const UniformBspline& s, const OccupancyGrid& grid) const {
    return first_hit(s, grid) >= 0.0;
  }
  /// The time from the spline's start of the first blocked sample of the
  /// post_check, or -1 when every sample is free.
  double first_hit(const UniformBspline& s, const OccupancyGrid& grid) const;

  const ReboundParams& params() const { return params_; }

 private:
  /// Adds pairs for a colliding solve's result before the next solve (false:
  /// no guide path and the plan fails).
  bool repair_pairs(const ControlPoints& q, const OccupancyGrid& grid, int last,
                    bool released_trigger, AnchorPairs& pairs);
  /// Adds the remembered pairs that still hold to the free control points near them.
  void recall_pairs(const ControlPoints& q, const OccupancyGrid& grid, int last,
                    AnchorPairs& pairs) const;

  ReboundParams params_;
  AnchorPairBuilder anchors_;
  std::vector<AnchorPair> memory_;  // the pairs of the last successful plan
};

/// Replaces Q_0..Q_2 so that the spline starts exactly at (p, v, a): a least-
/// squares fit only approximates its end rows, and a replan must not jump.
void pin_start_state(ControlPoints& q, double ts, const Vec2& p, const Vec2& v, const Vec2& a);

/// Adds every entry of `src` whose key is not in `skip` to `dst`, its key
/// prefixed by `prefix` (a member struct's fields, without the ones its owner
/// sets itself, in the owner's flat key space).
void add_params_except(ParamTable& dst, const ParamTable& src, const std::vector<std::string>& skip,
                       const std::string& prefix = "");

}  // namespace ranav
