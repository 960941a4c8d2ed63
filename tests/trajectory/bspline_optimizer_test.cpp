#include <catch2/catch.hpp>

#include <ctime>
#include <iostream>
#include <vector>

#include "trajectory/bspline_optimizer.hpp"
#include "trajectory/lbfgs_driver.hpp"

using namespace ranav;

namespace {

// 21 control points 0.4 m apart along y = 0: the EGO front end's straight
// initial guess at ctrl_pt_dist = 0.4 m.
ControlPoints straight_line(int n) {
  ControlPoints q(2, n);
  for (int i = 0; i < n; ++i) q.col(i) = Vec2(0.4 * (i - 1), 0.0);
  return q;
}

// A wall below y = 0.2 between x = 3 and x = 5: the line runs through it.
// Each control point inside gets the pair {(x_i, 0.2), +y}, as EGO's A*
// around the top of the wall would give.
AnchorPairs wall_anchors(const ControlPoints& q) {
  AnchorPairs a(q.cols());
  for (Eigen::Index i = 0; i < q.cols(); ++i)
    if (q(0, i) >= 3.0 && q(0, i) <= 5.0) a[i].push_back({Vec2(q(0, i), 0.2), Vec2(0, 1)});
  return a;
}

double min_plane_distance(const ControlPoints& q, const AnchorPairs& a) {
  double d = 1e9;
  for (Eigen::Index i = 0; i < q.cols(); ++i)
    for (const AnchorPair& p : a[i]) d = std::min(d, (Vec2(q.col(i)) - p.p).dot(p.v));
  return d;
}

}  // namespace

TEST_CASE("rebound solve clears a wall: Jc falls and dist0 is kept from the anchor plane", "[optimizer]") {
  // Jc is a soft penalty: at EGO's weights the optimum balances it against
  // Js and stops short of dist0 (about 0.76 dist0 on this wall); EGO's
  // collision retry doubles lambda_c, which brings the plane distance to dist0.
  // The absolute stopping test: this checks where the optimum lies, and EGO's
  // relative test (about 9x looser here, |x| ~ 9 m) stops short of it.
  const ControlPoints q0 = straight_line(21);
  const AnchorPairs anchors = wall_anchors(q0);
  CostTerms terms;
  terms.ts = 0.24;
  terms.collision = &anchors;
  double previous_d = -1e9;
  for (double lambda_c : {0.5, 1.0, 2.0, 4.0, 8.0}) {
    ControlPoints q = q0;
    BsplineOptimizerParams p;  // EGO defaults
    p.lambda_collision = lambda_c;
    p.lbfgs_tolerance = "absolute";
    const OptimizeResult r = optimize(q, terms, p);
    const double d = min_plane_distance(q, anchors);
    INFO("lambda_c " << lambda_c << " status " << to_string(r.status) << " evals "
                     << r.evaluations << " Jc " << r.initial.collision << " -> "
                     << r.final.collision << " min d " << d);
    CHECK(r.usable);
    CHECK(r.status == LbfgsStatus::Converged);
    CHECK(r.final.total < r.initial.total);
    CHECK(r.final.collision < 2e-3 * r.initial.collision);
    CHECK(d >= 0.7 * p.dist0);
    if (lambda_c >= 8.0) CHECK(d >= 0.9 * p.dist0);
    CHECK(d > previous_d - 1e-3);  // a larger weight keeps more clearance
    previous_d = d;
    // the fixed end points did not move
    CHECK((q.leftCols(3) - q0.leftCols(3)).norm() == 0.0);
    CHECK((q.rightCols(3) - q0.rightCols(3)).norm() == 0.0);
  }
}

TEST_CASE("each line search reaches the wall solve's optimum by its own steps", "[optimizer][line_search]") {
  const ControlPoints q0 = straight_line(21);
  const AnchorPairs anchors = wall_anchors(q0);
  CostTerms terms;
  terms.ts = 0.24;
  terms.collision = &anchors;
  std::vector<ControlPoints> optima;
  std::vector<int> evaluations;
  for (const char* search : {"nocedal_wright", "more_thuente", "more_thuente_paper"}) {
    ControlPoints q = q0;
    BsplineOptimizerParams p;
    p.lbfgs_tolerance = "absolute";
    p.lbfgs_epsilon = 1e-6;
    p.lbfgs_max_iterations = 2000;
    p.lbfgs_line_search = search;
    const OptimizeResult r = optimize(q, terms, p);
    INFO(search << ": " << to_string(r.status) << " after " << r.evaluations << " evaluations");
    CHECK(r.status == LbfgsStatus::Converged);
    optima.push_back(q);
    evaluations.push_back(r.evaluations);
  }
  // One convex problem, one optimum (to the tolerance's precision)...
  CHECK((optima[1] - optima[0]).cwiseAbs().maxCoeff() < 1e-4);
  CHECK((optima[2] - optima[0]).cwiseAbs().maxCoeff() < 1e-4);
  // ... reached by different trial steps: the setting reaches the solver.
  CHECK(evaluations[1] != evaluations[0]);
}

TEST_CASE("a restart hook rebounds: new anchor pairs enter mid-solve", "[optimizer]") {
  ControlPoints q = straight_line(21);
  AnchorPairs anchors(21);  // none at first
  CostTerms terms;
  terms.ts = 0.24;
  terms.collision = &anchors;
  BsplineOptimizerParams p;
  p.lbfgs_tolerance = "absolute";  // to the optimum, as in the test above
  int calls = 0;
  bool added = false;
  // The line is already smooth: only the hook's pairs make it move.
  const RestartHook hook = [&](const ControlPoints& x) {
    ++calls;
    if (!added) {
      added = true;
      anchors = wall_anchors(x);
      return true;
    }
    return false;
  };
  const OptimizeResult r = optimize(q, terms, p, hook);
  CHECK(r.restarts == 1);
  CHECK(calls > 1);
  CHECK(r.final.collision < 0.01);  // 1.675 on the straight line
  CHECK(min_plane_distance(q, anchors) >= 0.7 * p.dist0);
}

TEST_CASE("restarts stop at max_restarts and the solve still finishes", "[optimizer]") {
  ControlPoints q = straight_line(21);
  const AnchorPairs anchors = wall_anchors(q);
  CostTerms terms;
  terms.ts = 0.24;
  terms.collision = &anchors;
  BsplineOptimizerParams p;
  p.max_restarts = 3;
  const OptimizeResult r = optimize(q, terms, p, [](const ControlPoints&) { return true; });
  CHECK(r.restarts == 3);
  CHECK(r.status != LbfgsStatus::EarlyStop);
  CHECK(r.final.collision < r.initial.collision);
}

TEST_CASE("Jr keeps the trajectory clear of a crossing object's predicted track", "[optimizer]") {
  // A person walking +y at 1 m/s crosses the line x = 3 at t = 1.8 s, just
  // when the straight 1.67 m/s trajectory gets there.
  PredictedObjects objs;
  objs.objects.push_back({Vec2(3.0, -1.8), Vec2(0.0, 1.0), 0.0, 0.3});
  CostTerms terms;
  terms.ts = 0.24;
  terms.risk = &objs;
  auto min_surface_distance = [&](const ControlPoints& q) {
    const UniformBspline sp(q, terms.ts, terms.start_time);
    double d = 1e9;
    for (double t = sp.start_time(); t <= sp.end_time(); t += 0.01) {
      const PredictedObject& o = objs.objects[0];
      d = std::min(d, (sp.position(t) - (o.position + o.velocity * (t - o.observed_at))).norm() - o.radius);
    }
    return d;
  };
  ControlPoints q = straight_line(20);
  CHECK(min_surface_distance(q) < 0.05);
  BsplineOptimizerParams p;
  const OptimizeResult r = optimize(q, terms, p);
  INFO(to_string(r.status) << " Jr " << r.initial.risk << " -> " << r.final.risk);
  CHECK(r.final.risk < 1e-2 * r.initial.risk);
  CHECK(min_surface_distance(q) >= 0.8 * p.C);
}

TEST_CASE("a solve is bit-identical when repeated", "[optimizer]") {
  const AnchorPairs anchors = wall_anchors(straight_line(21));
  CostTerms terms;
  terms.ts = 0.24;
  terms.collision = &anchors;
  ControlPoints a = straight_line(21), b = straight_line(21);
  const OptimizeResult ra = optimize(a, terms, BsplineOptimizerParams{});
  const OptimizeResult rb = optimize(b, terms, BsplineOptimizerParams{});
  CHECK(ra.evaluations == rb.evaluations);
  CHECK((a.array() == b.array()).all());
}

TEST_CASE("a problem without a knot interval is refused", "[optimizer]") {
  ControlPoints q = straight_line(10);
  CostTerms terms;  // ts left unset
  CHECK_THROWS_AS(optimize(q, terms, BsplineOptimizerParams{}), std::invalid_argument);
  terms.ts = 0.24;
  AnchorPairs wrong(3);
  terms.collision = &wrong;
  CHECK_THROWS_AS(optimize(q, terms, BsplineOptimizerParams{}), std::invalid_argument);
}

TEST_CASE("too few control points: nothing to optimise", "[optimizer]") {
  ControlPoints q = straight_line(6);
  CostTerms terms;
  terms.ts = 0.24;
  const OptimizeResult r = optimize(q, terms, BsplineOptimizerParams{});
  CHECK(r.usable);
  CHECK(r.evaluations == 0);
  CHECK((q - straight_line(6)).norm() == 0.0);
}

TEST_CASE("L-BFGS exceptions are caught and the best point is kept", "[optimizer][lbfgs]") {
  LbfgsSettings s;
  s.epsilon = s.epsilon_rel = 1e-10;

  SECTION("a gradient pointing uphill ends the run without a throw") {
    // f = |x - 1|^2 with the gradient's sign flipped: every step goes uphill.
    const LbfgsObjective f = [](const Eigen::VectorXd& x, Eigen::VectorXd& g, bool&) {
      g = -2.0 * (x.array() - 1.0).matrix();
      return (x.array() - 1.0).matrix().squaredNorm();
    };
    Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
    LbfgsOutcome out;
    REQUIRE_NOTHROW(out = run_lbfgs(f, x, s));
    INFO(to_string(out.status) << ": " << out.message);
    CHECK((out.status == LbfgsStatus::LineSearchFailed || out.status == LbfgsStatus::NotDescent ||
           out.status == LbfgsStatus::MaxIterations));
    CHECK(x.norm() == 0.0);  // the start is the best point ever seen
    CHECK(out.f_best == Approx(3.0));
  }
  SECTION("a direction that is not a descent direction") {
    // The gradient at the second point contradicts the first, so the BFGS
    // pair has negative curvature and the next direction goes uphill.
    int calls = 0;
    const LbfgsObjective f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& g, bool&) {
      ++calls;
      g = (calls == 1 ? 2.0 : -50.0) * x;
      return x.squaredNorm();
    };
    Eigen::VectorXd x = Eigen::VectorXd::Constant(2, 1.0);
    LbfgsOutcome out;
    REQUIRE_NOTHROW(out = run_lbfgs(f, x, s));
    INFO(to_string(out.status) << ": " << out.message);
    CHECK(out.status != LbfgsStatus::Converged);
    CHECK(out.f_best <= 2.0);
    CHECK(x.squaredNorm() == Approx(out.f_best));
  }
  SECTION("a line-search failure (std::runtime_error) keeps the best point") {
    // LBFGS++ throws std::runtime_error from inside minimize() when the line
    // search cannot make progress; one thrown from the objective takes the
    // same path out of minimize().
    int calls = 0;
    const LbfgsObjective f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& g, bool&) {
      if (++calls == 6) throw std::runtime_error("the line search routine failed");
      g = 2.0 * (x.array() - 2.0).matrix();
      return (x.array() - 2.0).matrix().squaredNorm() + std::pow(x(0), 4);
    };
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
    LbfgsOutcome out;
    REQUIRE_NOTHROW(out = run_lbfgs(f, x, s));
    CHECK(out.status == LbfgsStatus::LineSearchFailed);
    CHECK(out.evaluations == 5);
    CHECK(out.f_best < 8.0);  // better than the start
    CHECK(((x.array() - 2.0).matrix().squaredNorm() + std::pow(x(0), 4)) == Approx(out.f_best));
  }
  SECTION("a non-finite value ends the run at the best finite point") {
    const LbfgsObjective f = [](const Eigen::VectorXd& x, Eigen::VectorXd& g, bool&) {
      g = 2.0 * (x.array() - 2.0).matrix();
      return x(0) > 0.5 ? std::numeric_limits<double>::quiet_NaN()
                        : (x.array() - 2.0).matrix().squaredNorm();
    };
    Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
    LbfgsOutcome out;
    REQUIRE_NOTHROW(out = run_lbfgs(f, x, s));
    CHECK(out.status == LbfgsStatus::NonFinite);
    CHECK(x(0) <= 0.5);
    CHECK(std::isfinite(out.f_best));
  }
  SECTION("an early stop from inside the objective") {
    int calls = 0;
    const LbfgsObjective f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& g, bool& stop) {
      stop = ++calls == 4;
      g = 2.0 * (x.array() - 2.0).matrix();
      return (x.array() - 2.0).matrix().squaredNorm() + std::pow(x(0), 4);
    };
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
    const LbfgsOutcome out = run_lbfgs(f, x, s);
    CHECK(out.status == LbfgsStatus::EarlyStop);
    CHECK(out.evaluations == 4);
    CHECK(out.stop_x.size() == 2);
  }
  SECTION("a stop deferred to the next evaluation: the same point, or none when the run ends there") {
    // f = |x - 2|^2. The stop is asked at an evaluation whose gradient
    // passes the stopping test, which only the run's last evaluation does.
    for (bool defer : {false, true}) {
      LbfgsSettings ds = s;
      ds.epsilon = 1e-6;
      ds.epsilon_rel = 0.0;
      ds.stop_at_next_evaluation = defer;
      int calls = 0;
      const LbfgsObjective f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& g, bool& stop) {
        ++calls;
        g = 2.0 * (x.array() - 2.0).matrix();
        stop = g.norm() <= ds.epsilon;
        return (x.array() - 2.0).matrix().squaredNorm();
      };
      Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
      const LbfgsOutcome out = run_lbfgs(f, x, ds);
      INFO("deferred " << defer << ": " << to_string(out.status) << " after " << calls);
      // Deferred, the line search accepts the point and the stopping test
      // ends the run before another trial; at once, the stop ends it first.
      CHECK(out.status == (defer ? LbfgsStatus::Converged : LbfgsStatus::EarlyStop));
      CHECK(out.evaluations == calls);
      CHECK((x.array() - 2.0).abs().maxCoeff() < 1e-6);
    }
    // A stop asked mid-search ends the run before the next evaluation, at the
    // point that asked.
    for (bool defer : {false, true}) {
      LbfgsSettings ds = s;
      ds.stop_at_next_evaluation = defer;
      int calls = 0;
      Eigen::VectorXd asked;
      const LbfgsObjective f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& g, bool& stop) {
        stop = ++calls == 4;
        if (stop) asked = x;
        g = 2.0 * (x.array() - 2.0).matrix() + Eigen::VectorXd::Constant(2, 4.0 * std::pow(x(0), 3));
        g(1) = 2.0 * (x(1) - 2.0);
        return (x.array() - 2.0).matrix().squaredNorm() + std::pow(x(0), 4);
      };
      Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
      const LbfgsOutcome out = run_lbfgs(f, x, ds);
      CHECK(out.status == LbfgsStatus::EarlyStop);
      CHECK(calls == 4);
      CHECK(out.stop_x == asked);
    }
  }
  SECTION("settings the library rejects") {
    LbfgsSettings bad = s;
    bad.wolfe = 2.0;
    const LbfgsObjective f = [](const Eigen::VectorXd& x, Eigen::VectorXd& g, bool&) {
      g = 2 * x;
      return x.squaredNorm();
    };
    Eigen::VectorXd x = Eigen::VectorXd::Ones(2);
    const LbfgsOutcome out = run_lbfgs(f, x, bad);
    CHECK(out.status == LbfgsStatus::InvalidSettings);
    CHECK(x == Eigen::VectorXd::Ones(2));
  }
}

TEST_CASE("parameters: defaults are EGO's released values and describe() lists them", "[optimizer]") {
  BsplineOptimizerParams p;
  ParamTable t;
  p.describe(t);
  CHECK(t.find("lambda_smooth"));
  CHECK(t.find("lbfgs_memory"));
  CHECK(p.lambda_smooth == 1.0);
  CHECK(p.lambda_collision == 0.5);
  CHECK(p.lambda_feasibility == 0.1);
  CHECK(p.lambda_fitness == 1.0);
  CHECK(p.dist0 == 0.5);
  CHECK(p.lbfgs_memory == 16);
  CHECK(p.lbfgs_max_iterations == 200);
  CHECK(p.for_refinement().lbfgs_epsilon == 0.001);
  nlohmann::json j = {{"smoothness_form", "jerk"}};
  CHECK_THROWS_AS(load_params(p, j, "/planner/ego", "test.json"), InputError);
}

// Solve time of a typical rebound problem (run with: test_trajectory "[.bench]").
TEST_CASE("solve time of a typical problem", "[.bench]") {
  const ControlPoints q0 = straight_line(20);
  const AnchorPairs anchors = wall_anchors(q0);
  CostTerms terms;
  terms.ts = 0.24;
  terms.collision = &anchors;
  PredictedObjects objs;
  // crosses y = 0 at x = 1.6 m when the spline passes there (t = 0.96 s),
  // before the wall at x = 3..5
  objs.objects.push_back({Vec2(1.6, -0.96), Vec2(0.0, 1.0), 0.0, 0.3});
  const BsplineOptimizerParams p;
  for (bool with_risk : {false, true}) {
    terms.risk = with_risk ? &objs : nullptr;
    const int reps = 2000;
    int evals = 0;
    double jc = 0, jr = 0;
    LbfgsStatus status = LbfgsStatus::Converged;
    timespec a{}, b{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
    for (int k = 0; k < reps; ++k) {
      ControlPoints q = q0;
      const OptimizeResult r = optimize(q, terms, p);
      evals += r.evaluations;
      jc = r.final.collision;
      jr = r.final.risk;
      status = r.status;
    }
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
    const double us = ((b.tv_sec - a.tv_sec) * 1e6 + (b.tv_nsec - a.tv_nsec) * 1e-3) / reps;
    std::cout << (with_risk ? "Js+Jc+Jd+Jr" : "Js+Jc+Jd") << ": " << us << " us per solve, "
              << static_cast<double>(evals) / reps << " evaluations (thread CPU time), final Jc "
              << jc << " Jr " << jr << ", " << to_string(status) << "\n";
  }
}

TEST_CASE("EGO's L-BFGS tolerance is relative to |x| measured from the frame origin, so moving the scene with the origin changes nothing", "[optimizer]") {
  // The wall problem as it is, then shifted 1000 m with the frame origin
  // shifted too: the same number of evaluations and the same points, up to
  // the rounding of the shift.
  const ControlPoints q0 = straight_line(21);
  const AnchorPairs anchors = wall_anchors(q0);
  CostTerms terms;
  terms.ts = 0.24;
  terms.collision = &anchors;
  ControlPoints a = q0;
  const OptimizeResult ra = optimize(a, terms, BsplineOptimizerParams{});

  const Vec2 shift(1000.0, -1000.0);
  ControlPoints b = q0.colwise() + shift;
  AnchorPairs shifted_anchors = anchors;
  for (auto& per_point : shifted_anchors)
    for (AnchorPair& ap : per_point) ap.p += shift;
  CostTerms moved = terms;
  moved.collision = &shifted_anchors;
  moved.frame_origin = shift;
  const OptimizeResult rb = optimize(b, moved, BsplineOptimizerParams{});
  CHECK(ra.evaluations == rb.evaluations);
  CHECK(((b.colwise() - shift) - a).cwiseAbs().maxCoeff() < 1e-6);

  // With the origin left at zero, |x| is about 1400 and the test 1400 times
  // looser: the solve stops far earlier. That is the origin dependence of
  // EGO's released test that frame_origin removes.
  ControlPoints c = q0.colwise() + shift;
  CostTerms far = moved;
  far.frame_origin = Vec2::Zero();
  const OptimizeResult rc = optimize(c, far, BsplineOptimizerParams{});
  CHECK(rc.evaluations < ra.evaluations);

  // The absolute test ignores |x|: at least as many evaluations as the relative one.
  ControlPoints d = q0;
  BsplineOptimizerParams absolute;
  absolute.lbfgs_tolerance = "absolute";
  const OptimizeResult rd = optimize(d, terms, absolute);
  CHECK(rd.evaluations >= ra.evaluations);
}

TEST_CASE("EGO's gate asks the restart hook only after 3 evaluations of a smooth iterate",
          "[optimizer]") {
  // A zigzag: rough at first (Js per free point far above 0.1), smooth later.
  ControlPoints q = straight_line(21);
  for (int i = 3; i < 18; ++i) q(1, i) = (i % 2 ? 0.3 : -0.3);
  CostTerms terms;
  terms.ts = 0.24;
  BsplineOptimizerParams p;
  const int n_free = 21 - 2 * kBsplineDegree;
  int calls = 0;
  double worst = 0.0;
  const RestartHook hook = [&](const ControlPoints& x) {
    ++calls;
    ControlPoints g = ControlPoints::Zero(2, x.cols());
    worst = std::max(worst, smoothness_cost(x, terms.ts, SmoothnessForm::Ego, g) / n_free);
    return false;
  };
  ControlPoints every = q;
  const OptimizeResult r_every = optimize(every, terms, p, hook);
  CHECK(calls == r_every.evaluations);
  CHECK(worst > 0.1);
  p.gate_restarts = true;
  calls = 0;
  worst = 0.0;
  ControlPoints gated = q;
  const OptimizeResult r_gated = optimize(gated, terms, p, hook);
  REQUIRE(calls > 0);
  CHECK(calls <= r_gated.evaluations - 4);
  CHECK(worst < 0.1);
  // Asking the hook does not change the solve when it never restarts.
  CHECK((gated.array() == every.array()).all());
}
