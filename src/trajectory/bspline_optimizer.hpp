// Gradient-based B-spline optimisation of the back end (paper Section V-B,
// eq. 14: J = ls Js + lc Jc + ld Jd + lr Jr, plus EGO-Planner's fitness term
// for refinement). The decision variables are the control points except the
// first and last kBsplineDegree, which fix the end states.
#pragma once
#include <functional>
#include <string>

#include "common/params.hpp"
#include "trajectory/cost_terms.hpp"
#include "trajectory/lbfgs_driver.hpp"
#include "trajectory/uniform_bspline.hpp"

namespace ranav {

/// Weights, limits and solver settings. Defaults of the EGO terms are
/// EGO-Planner's released values (shared/notes/ego-planner.md); the risk
/// term's are this project's choice (the paper gives none).
struct BsplineOptimizerParams {
  double lambda_smooth = 1.0;       // EGO lambda_s
  double lambda_collision = 0.5;    // EGO lambda_c
  double lambda_feasibility = 0.1;  // EGO lambda_d
  double lambda_fitness = 1.0;      // EGO lambda_fit
  double lambda_risk = 1.0;         // paper lambda_r (not given)
  double dist0 = 0.5;               // EGO clearance s_f [m]
  double C = 1.0;                   // risk clearance from a moving object's surface [m]
  double v_max = 2.0;               // [m/s]
  double a_max = 3.0;               // [m/s^2]
  std::string smoothness_form = "ego";   // "ego": jerk only, no ts; "paper": eq. 15
  std::string feasibility_form = "ego";  // "ego": per axis; "paper": eq. 17
  double fitness_along_scale2 = 25.0;    // EGO: along-track error^2 / 25
  double fitness_cross_scale2 = 1.0;     // EGO: cross-track error^2 / 1
  int lbfgs_memory = 16;
  int lbfgs_max_iterations = 200;         // per (re)start
  double lbfgs_epsilon = 0.01;            // rebound solve (EGO)
  double lbfgs_epsilon_refine = 0.001;    // refinement solve (EGO)
  // "ego": stop when |g| <= eps max(1, |x - o|), the test of EGO's liblbfgs
  // (|g| / max(1, |x|) < eps) with x measured from CostTerms::frame_origin o
  // (EGO's odometry frame starts at the take-off point) rather than from
  // wherever a map file puts its origin; "absolute": |g| <= eps.
  std::string lbfgs_tolerance = "ego";
  int lbfgs_max_linesearch = 40;          // liblbfgs' default (EGO)
  // "nocedal_wright": LBFGS++'s bracketing-and-zoom search; "more_thuente":
  // released EGO's (its liblbfgs') Moré-Thuente search; "more_thuente_paper":
  // the same with the paper's third-case bound (LbfgsLineSearch).
  std::string lbfgs_line_search = "more_thuente";
  double lbfgs_ftol = 1e-4;
  double lbfgs_wolfe = 0.9;
  int max_restarts = 20;                  // EGO's rebound cap
  // EGO's gate on the restart test (not a --set key: the rebound's
  // `rebound_trigger` sets it): the hook is asked only once a run has made
  // more than gate_evaluations cost evaluations and the unweighted
  // smoothness per free control point is below gate_smoothness.
  bool gate_restarts = false;
  int gate_evaluations = 3;
  double gate_smoothness = 0.1;
  // When a restart request ends an L-BFGS run (LbfgsSettings, same name; not
  // a --set key: the rebound's `rebound_stop` sets it).
  bool stop_at_next_evaluation = false;

  void describe(ParamTable& t);
  /// A copy with the refinement's gradient tolerance in lbfgs_epsilon.
  BsplineOptimizerParams for_refinement() const;
  /// The L-BFGS settings derived from these fields.
  LbfgsSettings lbfgs() const;
};

/// The problem: the spline's timing and the data of each term. A term is on
/// when its flag is set or its data pointer is non-null. The pointed-to data
/// belongs to the caller and must outlive the call; a restart hook may change
/// it before returning true (EGO's rebound adds anchor pairs).
struct CostTerms {
  double ts = 0.0;  // the spline's knot interval: must be set (> 0)
  double start_time = 0.0;
  bool smoothness = true;
  bool feasibility = true;
  const AnchorPairs* collision = nullptr;
  const FitReference* fitness = nullptr;
  const PredictedObjects* risk = nullptr;
  // Where the "ego" L-BFGS tolerance measures |x| from (the trial's start).
  Vec2 frame_origin = Vec2::Zero();
};

/// Each term's unweighted value and the weighted total.
struct CostBreakdown {
  double smoothness = 0.0;
  double collision = 0.0;
  double feasibility = 0.0;
  double fitness = 0.0;
  double risk = 0.0;
  double total = 0.0;
};

/// The weighted sum (eq. 14); adds its gradient to `grad` when non-null.
/// Throws std::invalid_argument when terms.ts is not positive or a term's
/// data does not match the number of control points.
CostBreakdown evaluate_cost(const ControlPoints& q, const CostTerms& terms,
                            const BsplineOptimizerParams& p, ControlPoints* grad);

/// Called at every cost evaluation (line-search trials included, as EGO's
/// check in its cost function) with the control points being tried;
/// returning true ends this solve and restarts it from those control points
/// after the hook has updated the terms' data. The restarted solve calls the
/// hook again at once, so the hook must not report the same obstacle twice.
using RestartHook = std::function<bool(const ControlPoints& q)>;

/// How a solve ended.
struct OptimizeResult {
  LbfgsStatus status = LbfgsStatus::Converged;  // of the last (re)start
  int restarts = 0;
  int evaluations = 0;  // over all (re)starts
  int iterations = 0;   // L-BFGS iterations of the (re)starts that returned normally
  CostBreakdown initial;
  CostBreakdown final;
  std::string message;  // the library's message when it threw
  /// False when the initial control points already gave a non-finite cost or
  /// the settings were rejected; any other ending leaves the best point seen
  /// in `q`.
  bool usable = true;
};

/// Minimises the weighted cost over the free control points of `q` (all but
/// the first and last three), in place. With fewer than 7 control points
/// there is nothing to optimise and `q` is returned unchanged. After
/// `max_restarts` restarts the hook is no longer called.
OptimizeResult optimize(ControlPoints& q, const CostTerms& terms, const BsplineOptimizerParams& p,
                        const RestartHook& hook = {});

}  // namespace ranav
