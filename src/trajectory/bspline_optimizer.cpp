#include "trajectory/bspline_optimizer.hpp"

#include <cmath>
#include <stdexcept>

namespace ranav {

void BsplineOptimizerParams::describe(ParamTable& t) {
  t.add("lambda_smooth", lambda_smooth, "weight of the smoothness cost Js (eq. 14)", 0, 1e9);
  t.add("lambda_collision", lambda_collision, "weight of the static collision cost Jc", 0, 1e9);
  t.add("lambda_feasibility", lambda_feasibility, "weight of the feasibility cost Jd", 0, 1e9);
  t.add("lambda_fitness", lambda_fitness, "weight of the refinement fitness cost Jfit", 0, 1e9);
  t.add("lambda_risk", lambda_risk, "weight of the dynamic risk cost Jr", 0, 1e9);
  t.add("dist0", dist0, "clearance s_f from an anchor plane in Jc [m]", 0, 100);
  t.add("C", C, "clearance from a moving object's predicted surface in Jr [m]", 0, 100);
  t.add("v_max", v_max, "velocity limit in Jd [m/s]", 1e-6, 1e3);
  t.add("a_max", a_max, "acceleration limit in Jd [m/s^2]", 1e-6, 1e4);
  t.add("smoothness_form", smoothness_form,
        "Js: 'ego' (jerk differences, no ts) or 'paper' (eq. 15, acceleration + jerk)",
        {"ego", "paper"});
  t.add("feasibility_form", feasibility_form,
        "Jd: 'ego' (per axis, quadratic excess) or 'paper' (eq. 17, cubic on |v|^2, |a|^2)",
        {"ego", "paper"});
  t.add("fitness_along_scale2", fitness_along_scale2,
        "Jfit divides the squared along-track error by this", 1e-9, 1e9);
  t.add("fitness_cross_scale2", fitness_cross_scale2,
        "Jfit divides the squared cross-track error by this", 1e-9, 1e9);
  t.add("lbfgs_memory", lbfgs_memory, "L-BFGS memory", 1, 100);
  t.add("lbfgs_max_iterations", lbfgs_max_iterations, "L-BFGS iterations per (re)start", 1, 100000);
  t.add("lbfgs_epsilon", lbfgs_epsilon,
        "absolute gradient tolerance of the rebound solve: stop when |g| <= eps", 0, 1e3);
  t.add("lbfgs_epsilon_refine", lbfgs_epsilon_refine,
        "gradient tolerance of the refinement solve", 0, 1e3);
  t.add("lbfgs_tolerance", lbfgs_tolerance,
        "'ego': stop when |g| <= eps max(1, |x - start|) (EGO's liblbfgs test, x the free control points "
        "measured from the trial's start, EGO's take-off origin); 'absolute': |g| <= eps",
        {"ego", "absolute"});
  t.add("lbfgs_max_linesearch", lbfgs_max_linesearch, "line-search trials per iteration", 1, 1000);
  t.add("lbfgs_line_search", lbfgs_line_search,
        "the strong Wolfe line search: 'nocedal_wright' (LBFGS++), 'more_thuente' (Moré-Thuente as released "
        "EGO's liblbfgs runs it) or 'more_thuente_paper' (with the paper's bound in its third case)",
        {"nocedal_wright", "more_thuente", "more_thuente_paper"});
  t.add("lbfgs_ftol", lbfgs_ftol, "sufficient-decrease constant of the strong Wolfe search", 1e-12, 0.5);
  t.add("lbfgs_wolfe", lbfgs_wolfe, "curvature constant of the strong Wolfe search", 1e-6, 1 - 1e-9);
  t.add("max_restarts", max_restarts, "restarts (rebounds) allowed per solve", 0, 1000);
}

BsplineOptimizerParams BsplineOptimizerParams::for_refinement() const {
  BsplineOptimizerParams p = *this;
  p.lbfgs_epsilon = lbfgs_epsilon_refine;
  return p;
}

LbfgsSettings BsplineOptimizerParams::lbfgs() const {
  LbfgsSettings s;
  s.memory = lbfgs_memory;
  s.max_iterations = lbfgs_max_iterations;
  s.epsilon = lbfgs_epsilon;
  s.epsilon_rel = lbfgs_tolerance == "ego" ? lbfgs_epsilon : 0.0;
  s.max_linesearch = lbfgs_max_linesearch;
  s.ftol = lbfgs_ftol;
  s.wolfe = lbfgs_wolfe;
  s.stop_at_next_evaluation = stop_at_next_evaluation;
  s.line_search = lbfgs_line_search == "more_thuente"         ? LbfgsLineSearch::MoreThuenteReleased
                  : lbfgs_line_search == "more_thuente_paper" ? LbfgsLineSearch::MoreThuentePaper
                                                              : LbfgsLineSearch::NocedalWright;
  return s;
}

CostBreakdown evaluate_cost(const ControlPoints& q, const CostTerms& terms,
                            const BsplineOptimizerParams& p, ControlPoints* grad) {
  if (!(terms.ts > 0.0)) throw std::invalid_argument("CostTerms: ts must be positive");
  CostBreakdown c;
  ControlPoints g = ControlPoints::Zero(2, q.cols());
  // Each term adds its gradient into `g`, which is scaled by the term's weight
  // before it reaches the caller.
  auto add = [&](double weight, double& slot, auto&& term) {
    g.setZero();
    slot = term(g);
    c.total += weight * slot;
    if (grad) *grad += weight * g;
  };
  if (terms.smoothness)
    add(p.lambda_smooth, c.smoothness, [&](ControlPoints& gg) {
      return smoothness_cost(q, terms.ts, parse_smoothness_form(p.smoothness_form), gg);
    });
  if (terms.collision)
    add(p.lambda_collision, c.collision,
        [&](ControlPoints& gg) { return collision_cost(q, *terms.collision, p.dist0, gg); });
  if (terms.feasibility)
    add(p.lambda_feasibility, c.feasibility, [&](ControlPoints& gg) {
      return feasibility_cost(q, terms.ts, p.v_max, p.a_max,
                              parse_feasibility_form(p.feasibility_form), gg);
    });
  if (terms.fitness)
    add(p.lambda_fitness, c.fitness, [&](ControlPoints& gg) {
      return fitness_cost(q, *terms.fitness, p.fitness_along_scale2, p.fitness_cross_scale2, gg);
    });
  if (terms.risk)
    add(p.lambda_risk, c.risk, [&](ControlPoints& gg) {
      return risk_cost(q, *terms.risk, terms.start_time, terms.ts, p.C, gg);
    });
  return c;
}

OptimizeResult optimize(ControlPoints& q, const CostTerms& terms, const BsplineOptimizerParams& p,
                        const RestartHook& hook) {
  OptimizeResult result;
  result.initial = evaluate_cost(q, terms, p, nullptr);
  const int n = static_cast<int>(q.cols());
  const int n_free = n - 2 * kBsplineDegree;
  if (n_free <= 0) {
    result.final = result.initial;
    return result;
  }
  if (!std::isfinite(result.initial.total)) {
    result.status = LbfgsStatus::NonFinite;
    result.usable = false;
    result.final = result.initial;
    return result;
  }
  // The free control points are columns kBsplineDegree..n-kBsplineDegree-1,
  // contiguous in Eigen's column-major storage.
  // The variables are the free points minus the frame origin, so that the
  // relative stopping test measures |x| from the origin (the shift is exact
  // when the origin is zero).
  const int offset = 2 * kBsplineDegree, len = 2 * n_free;
  const Vec2 o = terms.frame_origin;
  const auto to_points = [&](const Eigen::VectorXd& x, ControlPoints& dst) {
    Eigen::Map<Eigen::VectorXd>(dst.data() + offset, len) = x;
    dst.middleCols(kBsplineDegree, n_free).colwise() += o;
  };
  ControlPoints work = q;
  ControlPoints grad(2, n);
  int run_evaluations = 0;  // of the current (re)start, for EGO's gate
  LbfgsObjective objective = [&](const Eigen::VectorXd& x, Eigen::VectorXd& gx, bool& stop) {
    to_points(x, work);
    grad.setZero();
    const CostBreakdown c = evaluate_cost(work, terms, p, &grad);
    gx = Eigen::Map<const Eigen::VectorXd>(grad.data() + offset, len);
    const bool open = !p.gate_restarts || (run_evaluations > p.gate_evaluations &&
                                           c.smoothness / n_free < p.gate_smoothness);
    ++run_evaluations;
    stop = hook && result.restarts < p.max_restarts && open && hook(work);
    return c.total;
  };
  const LbfgsSettings settings = p.lbfgs();
  ControlPoints shifted = q.middleCols(kBsplineDegree, n_free).colwise() - o;
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(shifted.data(), len);
  for (;;) {
    run_evaluations = 0;
    LbfgsOutcome run = run_lbfgs(objective, x, settings);
    result.evaluations += run.evaluations;
    result.iterations += run.iterations;
    result.status = run.status;
    result.message = run.message;
    if (run.status == LbfgsStatus::EarlyStop) {
      // EGO's rebound: continue from the point that found the new obstacle.
      ++result.restarts;
      x = run.stop_x;
      continue;
    }
    if (run.status == LbfgsStatus::InvalidSettings) result.usable = false;
    break;
  }
  to_points(x, q);
  result.final = evaluate_cost(q, terms, p, nullptr);
  return result;
}

}  // namespace ranav
