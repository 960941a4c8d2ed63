#include "planning/rebound_optimizer.hpp"

#include <algorithm>
#include <cmath>

#include "trajectory/time_reallocation.hpp"

namespace ranav {

void add_params_except(ParamTable& dst, const ParamTable& src,
                       const std::vector<std::string>& skip, const std::string& prefix) {
  for (const ParamInfo& e : src.entries()) {
    if (std::find(skip.begin(), skip.end(), e.key) != skip.end()) continue;
    const std::string key = prefix + e.key;
    switch (e.kind) {
      case ParamInfo::Kind::Double: dst.add(key, *static_cast<double*>(e.ptr), e.doc, e.lo, e.hi); break;
      case ParamInfo::Kind::Int: dst.add(key, *static_cast<int*>(e.ptr), e.doc, e.lo, e.hi); break;
      case ParamInfo::Kind::Bool: dst.add(key, *static_cast<bool*>(e.ptr), e.doc); break;
      case ParamInfo::Kind::String:
        dst.add(key, *static_cast<std::string*>(e.ptr), e.doc, e.choices);
        break;
    }
  }
}

void ReboundParams::describe(ParamTable& t) {
  ParamTable opt;
  optimizer.describe(opt);
  add_params_except(t, opt, {"v_max", "a_max"});  // the robot's limits, from the scenario
  t.add("max_collision_doublings", max_collision_doublings,
        "re-solves with lambda_collision doubled after a colliding result (EGO: 2, three solves "
        "with lambda_c up to 2)", 0, 100);
  t.add("max_reallocations", max_reallocations, "time-reallocation rounds per plan (EGO: 1)", 0, 100);
  t.add("reallocation_check", reallocation_check,
        "what triggers time reallocation: the curve's peak |v| and |a|, or EGO's per-axis control hull "
        "(EGO: hull_per_axis)", {"sampled_norm", "hull_per_axis"});
  t.add("reallocation_stretch", reallocation_stretch,
        "how time is stretched: EGO's lengthenTime (the first knots kept, the interior stretched) or "
        "every interval alike (EGO: lengthen_interior)", {"lengthen_interior", "uniform"});
  t.add("realloc_tolerance", realloc_tolerance,
        "relative excess over v_max/a_max that triggers time reallocation (EGO: 0.05)", 0, 10);
  t.add("collision_sample_step", collision_sample_step,
        "spacing of the back-end's collision check [m]", 1e-3, 1);
  t.add("post_check", post_check,
        "the collision check of a solved spline: its examined part every collision_sample_step, or "
        "EGO's [0, 2/3 T) a cell apart, failing at once on a hit in the first interval (EGO: released)",
        {"examined", "released"});
  t.add("solver_error", solver_error,
        "a rebound solve ending in a solver error: go on from the best point, or fail the plan "
        "(EGO: fail_plan)", {"keep_best", "fail_plan"});
  t.add("rebound_trigger", rebound_trigger,
        "when the iterate is tested for new obstacles: as released (gated, one-cell tolerance, "
        "failures) or at every evaluation (EGO: released)", {"released", "every_evaluation"});
  t.add("rebound_stop", rebound_stop,
        "when a found obstacle ends the solve: at the evaluation that finds it, or before the next "
        "line-search trial, so that a solve converging there ends (EGO: next_trial)",
        {"at_evaluation", "next_trial"});
  t.add("pair_memory", pair_memory,
        "keep the previous plan's anchor pairs while their obstacle is mapped (not in released EGO)");
  t.add("pair_memory_radius", pair_memory_radius,
        "a remembered pair acts on control points within this distance of its p [m]", 0, 100);
}

const char* to_string(ReboundStatus s) {
  switch (s) {
    case ReboundStatus::Ok: return "ok";
    case ReboundStatus::GuideFailed: return "no guide path";
    case ReboundStatus::CollisionAfterRebound: return "collision after rebound";
    case ReboundStatus::CollisionAfterRefine: return "collision after refinement";
    case ReboundStatus::TooManyRebounds: return "too many rebounds";
    case ReboundStatus::OpenCollisionRun: return "collision run reaches the end";
    case ReboundStatus::CollisionAtStart: return "collision in the first knot interval";
    case ReboundStatus::SolverError: return "solver error";
  }
  return "?";
}

void pin_start_state(ControlPoints& q, double ts, const Vec2& p, const Vec2& v, const Vec2& a) {
  // p = (Q0 + 4Q1 + Q2)/6, v = (Q2 - Q0)/(2ts), a = (Q0 - 2Q1 + Q2)/ts^2
  const Vec2 q1 = p - a * (ts * ts / 6.0);
  const Vec2 sum = a * (ts * ts) + 2.0 * q1;
  const Vec2 diff = 2.0 * ts * v;
  q.col(0) = 0.5 * (sum - diff);
  q.col(1) = q1;
  q.col(2) = 0.5 * (sum + diff);
}

ReboundOptimizer::ReboundOptimizer(ReboundParams params, AnchorPairParams anchor_params)
    : params_(params), anchors_(anchor_params) {}

double ReboundOptimizer::first_hit(const UniformBspline& s, const OccupancyGrid& grid) const {
  if (params_.post_check == "released") {
    // EGO's step: the duration over the chord's length in cells.
    const double T = s.end_time() - s.start_time();
    const double chord = (s.position(s.end_time()) - s.position(s.start_time())).norm();
    const double dt = T / std::max(1.0, chord / grid.resolution());
    double t = 0.0;
    do {
      if (is_blocked(grid, s.position(s.start_time() + t))) return t;
      t += dt;
    } while (t < T * 2.0 / 3.0);
    return -1.0;
  }
  const int n = s.num_control_points();
  // The examined part ends where the last examined control point's influence ends.
  const int last = anchors_.last_checked(n);
  const double t_end = std::min(s.end_time(), s.start_time() + (last + 1) * s.ts());
  const double v = std::max(s.max_velocity_hull(), 1e-3);
  const double dt = params_.collision_sample_step / v;
  const int steps = static_cast<int>(std::ceil((t_end - s.start_time()) / dt));
  for (int k = 0; k <= steps; ++k) {
    const double t = std::min(t_end, s.start_time() + k * dt);
    if (is_blocked(grid, s.position(t))) return t - s.start_time();
  }
  return -1.0;
}

namespace {

bool is_solver_error(LbfgsStatus s) {
  return s == LbfgsStatus::LineSearchFailed || s == LbfgsStatus::NotDescent ||
         s == LbfgsStatus::NonFinite || s == LbfgsStatus::InvalidSettings;
}

/// Control points that lie in an obstacle none of their pairs accounts for
/// (behind no pair's plane): EGO's "new obstacle" test of the rebound.
/// Released EGO also counts a point within one cell in front of a plane as known.
std::vector<char> newly_colliding(const ControlPoints& q, const OccupancyGrid& grid,
                                  const AnchorPairs& pairs, int first, int last, bool released,
                                  bool& any) {
  std::vector<char> mask(q.cols(), 0);
  any = false;
  for (int i = first; i <= last; ++i) {
    if (!is_blocked(grid, q.col(i))) continue;
    bool known = false;
    for (const AnchorPair& ap : pairs[i]) {
      const double d = (q.col(i) - ap.p).dot(ap.v);
      if (released ? d < grid.resolution() : d <= 0.0) known = true;
    }
    if (!known) {
      mask[i] = 1;
      any = true;
    }
  }
  return mask;
}

}  // namespace

bool ReboundOptimizer::repair_pairs(const ControlPoints& q, const OccupancyGrid& grid, int last,
                                    bool released_trigger, AnchorPairs& pairs) {
  // Released EGO segments the colliding result anew, as its first build.
  if (anchors_.params().new_pairs == "released") return anchors_.build(q, grid, pairs);
  bool any = false;
  const std::vector<char> mask =
      newly_colliding(q, grid, pairs, anchors_.first_rebound_checked(), last, released_trigger, any);
  return !any || anchors_.build(q, grid, pairs, nullptr, &mask);
}

void ReboundOptimizer::recall_pairs(const ControlPoints& q, const OccupancyGrid& grid, int last,
                                    AnchorPairs& pairs) const {
  const double r2 = params_.pair_memory_radius * params_.pair_memory_radius;
  const double dist0 = params_.optimizer.dist0;
  for (const AnchorPair& m : memory_) {
    // The obstacle cell the pair was taken from must still be mapped.
    if (!is_blocked(grid, m.p - m.v * grid.resolution())) continue;
    for (int i = kBsplineDegree; i <= last; ++i) {
      if ((q.col(i) - m.p).squaredNorm() > r2) continue;
      if ((q.col(i) - m.p).dot(m.v) >= dist0) continue;
      pairs[i].push_back(m);
    }
  }
}

ReboundResult ReboundOptimizer::optimize(UniformBspline& spline, const ReboundProblem& problem) {
  ReboundResult res;
  const OccupancyGrid& grid = *problem.grid;
  const double ts = spline.ts();
  const double t0 = spline.start_time();
  ControlPoints q = spline.control_points();
  const int n = static_cast<int>(q.cols());
  if (n <= 2 * kBsplineDegree) return res;  // nothing to optimise
  const int last = anchors_.last_checked(n);

  BsplineOptimizerParams op = params_.optimizer;
  op.v_max = problem.v_max;
  op.a_max = problem.a_max;
  const bool released = params_.rebound_trigger == "released";
  op.gate_restarts = released;
  op.stop_at_next_evaluation = params_.rebound_stop == "next_trial";
  const bool risk_on = params_.use_risk && problem.predicted && !problem.predicted->objects.empty();

  AnchorPairs pairs(n);
  if (!anchors_.build(q, grid, pairs)) {
    res.status = ReboundStatus::GuideFailed;
    return res;
  }
  if (params_.pair_memory) recall_pairs(q, grid, last, pairs);
  CostTerms terms;
  terms.ts = ts;
  terms.start_time = t0;
  terms.collision = &pairs;
  terms.risk = risk_on ? problem.predicted : nullptr;
  terms.frame_origin = problem.frame_origin;

  // Rebound: new pairs and a restart whenever the iterate enters an obstacle
  // no pair accounts for.
  bool guide_failed = false, open_run = false;
  const RestartHook hook = [&](const ControlPoints& qe) {
    bool any = false;
    const std::vector<char> mask =
        newly_colliding(qe, grid, pairs, anchors_.first_rebound_checked(), last, released, any);
    if (!any) return false;
    int added = 0;
    if (!anchors_.build(qe, grid, pairs, &added, &mask, &open_run)) guide_failed = true;
    return added > 0;
  };
  for (;;) {
    op.max_restarts = params_.optimizer.max_restarts - res.rebounds;
    const OptimizeResult r = ranav::optimize(q, terms, op, hook);
    res.rebounds += r.restarts;
    res.evaluations += r.evaluations;
    if (guide_failed) {
      res.status = ReboundStatus::GuideFailed;
      return res;
    }
    if (released && (open_run || res.rebounds >= params_.optimizer.max_restarts)) {
      res.status = open_run ? ReboundStatus::OpenCollisionRun : ReboundStatus::TooManyRebounds;
      return res;
    }
    if (params_.solver_error == "fail_plan" && is_solver_error(r.status)) {
      res.status = ReboundStatus::SolverError;
      return res;
    }
    const double hit = first_hit(UniformBspline(q, ts, t0), grid);
    if (hit < 0.0) break;
    if (params_.post_check == "released" && hit <= ts) {
      res.status = ReboundStatus::CollisionAtStart;
      return res;
    }
    if (res.doublings >= params_.max_collision_doublings) {
      res.status = ReboundStatus::CollisionAfterRebound;
      spline = UniformBspline(q, ts, t0);
      return res;
    }
    ++res.doublings;
    op.lambda_collision *= 2.0;
    if (!repair_pairs(q, grid, last, released, pairs)) {
      res.status = ReboundStatus::GuideFailed;
      return res;
    }
  }
  spline = UniformBspline(q, ts, t0);

  // Refinement with time reallocation (EGO step 4).
  TimeReallocationParams tp;
  tp.v_max = problem.v_max;
  tp.a_max = problem.a_max;
  tp.tolerance = params_.realloc_tolerance;
  tp.check = params_.reallocation_check;
  tp.stretch = params_.reallocation_stretch;
  const TrajectoryPoint start = spline.sample(t0);
  BoundaryDerivatives bd;
  bd.start_vel = start.v;
  bd.start_acc = start.a;
  bd.end_vel = problem.end_vel;
  const BsplineOptimizerParams refine = op.for_refinement();
  for (int round = 0; round < params_.max_reallocations; ++round) {
    const TimeReallocation tr = reallocate_time(spline, tp, &bd);
    if (!tr.stretched) break;
    ++res.reallocations;
    ControlPoints qr = spline.control_points();
    if (params_.pin_start) pin_start_state(qr, spline.ts(), start.p, start.v, start.a);
    const FitReference ref{UniformBspline(qr, spline.ts(), t0).knot_points()};
    CostTerms rt;
    rt.ts = spline.ts();
    rt.frame_origin = problem.frame_origin;
    rt.start_time = t0;
    rt.fitness = &ref;
    rt.risk = terms.risk;
    const OptimizeResult r = ranav::optimize(qr, rt, refine);
    res.evaluations += r.evaluations;
    spline = UniformBspline(qr, rt.ts, t0);
  }
  if (res.reallocations > 0 && spline_collides(spline, grid)) {
    res.status = ReboundStatus::CollisionAfterRefine;
    return res;
  }
  if (params_.pair_memory) {
    memory_.clear();
    for (const auto& ps : pairs)
      for (const AnchorPair& ap : ps) {
        const bool dup = std::any_of(memory_.begin(), memory_.end(), [&](const AnchorPair& m) {
          return (m.p - ap.p).squaredNorm() < 1e-12 && (m.v - ap.v).squaredNorm() < 1e-12;
        });
        if (!dup) memory_.push_back(ap);
      }
  }
  return res;
}

}  // namespace ranav
