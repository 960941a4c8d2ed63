#include <catch2/catch.hpp>

#include "common/rng.hpp"
#include "trajectory/bspline_optimizer.hpp"
#include "trajectory/cost_terms.hpp"

using namespace ranav;

namespace {

ControlPoints random_points(RandomStream& rng, int n, double scale) {
  ControlPoints q(2, n);
  for (int i = 0; i < n; ++i) q.col(i) = Vec2(rng.uniform(-scale, scale), rng.uniform(-scale, scale));
  return q;
}

// A path of N points 0.4 m apart along x with random lateral wiggle.
ControlPoints wiggly_line(RandomStream& rng, int n, double wiggle) {
  ControlPoints q(2, n);
  for (int i = 0; i < n; ++i) q.col(i) = Vec2(0.4 * i + rng.uniform(-wiggle, wiggle), rng.uniform(-wiggle, wiggle));
  return q;
}

using Term = std::function<double(const ControlPoints&, ControlPoints&)>;

struct GradientCheck {
  double rel_error;
  double grad_norm;
  double value;
};

// Analytic gradient against central differences over every coordinate.
GradientCheck check_gradient(const ControlPoints& q, const Term& f) {
  const double h = 1e-6;
  ControlPoints g = ControlPoints::Zero(2, q.cols());
  const double value = f(q, g);
  ControlPoints fd(2, q.cols());
  ControlPoints scratch(2, q.cols());
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    for (int r = 0; r < 2; ++r) {
      ControlPoints qp = q, qm = q;
      qp(r, c) += h;
      qm(r, c) -= h;
      scratch.setZero();
      const double fp = f(qp, scratch);
      scratch.setZero();
      const double fm = f(qm, scratch);
      fd(r, c) = (fp - fm) / (2 * h);
    }
  }
  return {(g - fd).norm() / std::max(fd.norm(), 1e-300), fd.norm(), value};
}

// Every term must ADD to the gradient, never overwrite it.
void check_adds(const ControlPoints& q, const Term& f) {
  ControlPoints g0 = ControlPoints::Zero(2, q.cols());
  f(q, g0);
  ControlPoints g1 = ControlPoints::Constant(2, q.cols(), 1.5);
  f(q, g1);
  CHECK((g1 - g0 - ControlPoints::Constant(2, q.cols(), 1.5)).cwiseAbs().maxCoeff() < 1e-9);
}

constexpr double kTol = 1e-6;

}  // namespace

TEST_CASE("Js gradient matches central differences (both forms)", "[cost][gradient]") {
  RandomStream rng(21);
  for (SmoothnessForm form : {SmoothnessForm::Ego, SmoothnessForm::Paper}) {
    for (int trial = 0; trial < 5; ++trial) {
      const ControlPoints q = random_points(rng, 12, 2.0);
      const Term f = [&](const ControlPoints& x, ControlPoints& g) {
        return smoothness_cost(x, 0.3, form, g);
      };
      const GradientCheck c = check_gradient(q, f);
      CHECK(c.grad_norm > 0);
      CHECK(c.rel_error < kTol);
      check_adds(q, f);
    }
  }
  // The forms differ by the ts scaling: at ts = 1 the paper form is the EGO
  // form plus the squared second differences.
  const ControlPoints q = random_points(rng, 8, 2.0);
  ControlPoints g = ControlPoints::Zero(2, 8);
  double acc2 = 0;
  for (int i = 0; i + 2 < 8; ++i) acc2 += (q.col(i + 2) - 2 * q.col(i + 1) + q.col(i)).squaredNorm();
  CHECK(smoothness_cost(q, 1.0, SmoothnessForm::Paper, g) ==
        Approx(smoothness_cost(q, 1.0, SmoothnessForm::Ego, g) + acc2));
}

TEST_CASE("Jc gradient matches central differences in all three regions", "[cost][gradient]") {
  RandomStream rng(22);
  const double dist0 = 0.5;
  for (int trial = 0; trial < 10; ++trial) {
    const ControlPoints q = wiggly_line(rng, 10, 0.3);
    AnchorPairs anchors(10);
    int regions[3] = {0, 0, 0};
    for (int i = 0; i < 10; ++i) {
      for (int j = 0; j < 3; ++j) {
        const Vec2 v = unit(rng.uniform(-kPi, kPi));
        const Vec2 tangent(-v.y(), v.x());
        // d in (0.55, 1) -> e < 0; d in (0.05, 0.45) -> 0 < e <= dist0;
        // d in (-1, -0.05) -> e > dist0 (the quadratic extension)
        const double d = j == 0 ? rng.uniform(0.55, 1.0)
                                : (j == 1 ? rng.uniform(0.05, 0.45) : rng.uniform(-1.0, -0.05));
        anchors[i].push_back({Vec2(q.col(i)) - d * v + rng.uniform(-1, 1) * tangent, v});
        const double e = dist0 - d;
        ++regions[e <= 0 ? 0 : (e <= dist0 ? 1 : 2)];
      }
    }
    REQUIRE(regions[0] == 10);
    REQUIRE(regions[1] == 10);
    REQUIRE(regions[2] == 10);
    const Term f = [&](const ControlPoints& x, ControlPoints& g) {
      return collision_cost(x, anchors, dist0, g);
    };
    const GradientCheck c = check_gradient(q, f);
    CHECK(c.grad_norm > 0);
    CHECK(c.rel_error < kTol);
    check_adds(q, f);
  }
}

TEST_CASE("Jc values: zero outside, e^3 near, C2 quadratic beyond dist0", "[cost]") {
  const double s = 0.5;
  ControlPoints q = ControlPoints::Zero(2, 1);
  AnchorPairs anchors(1, {AnchorPair{Vec2(0, 0), Vec2(0, 1)}});
  ControlPoints g = ControlPoints::Zero(2, 1);
  auto cost_at = [&](double y) {
    q(1, 0) = y;
    g.setZero();
    return collision_cost(q, anchors, s, g);
  };
  CHECK(cost_at(0.6) == 0.0);
  CHECK(cost_at(0.3) == Approx(0.2 * 0.2 * 0.2));
  const double e = 0.9;  // d = -0.4, inside the obstacle
  CHECK(cost_at(-0.4) == Approx(3 * s * e * e - 3 * s * s * e + s * s * s));
  // value, slope and curvature agree at e = dist0 (d = 0)
  const double h = 1e-4;
  // both pieces follow the same Taylor expansion s^3 + 3 s^2 (e - s) + 3 s (e - s)^2
  CHECK(cost_at(h) == Approx(s * s * s - 3 * s * s * h + 3 * s * h * h).epsilon(1e-9));
  CHECK(cost_at(-h) == Approx(s * s * s + 3 * s * s * h + 3 * s * h * h).epsilon(1e-9));
  const double slope_in = (cost_at(-h) - cost_at(-2 * h)) / h;
  const double slope_out = (cost_at(2 * h) - cost_at(h)) / h;
  CHECK(slope_in == Approx(slope_out).epsilon(2e-3));
}

TEST_CASE("Jd gradient matches central differences (both forms)", "[cost][gradient]") {
  RandomStream rng(23);
  for (FeasibilityForm form : {FeasibilityForm::Ego, FeasibilityForm::Paper}) {
    for (int trial = 0; trial < 10; ++trial) {
      // 0.4 m per 0.24 s is 1.7 m/s; the wiggle pushes some points over
      // 2 m/s and 3 m/s^2 and leaves others under.
      const ControlPoints q = wiggly_line(rng, 12, 0.15);
      const Term f = [&](const ControlPoints& x, ControlPoints& g) {
        return feasibility_cost(x, 0.24, 2.0, 3.0, form, g);
      };
      const GradientCheck c = check_gradient(q, f);
      CHECK(c.value > 0);
      CHECK(c.rel_error < kTol);
      check_adds(q, f);
    }
  }
  // Within the limits both forms are zero.
  ControlPoints slow(2, 6);
  for (int i = 0; i < 6; ++i) slow.col(i) = Vec2(0.1 * i, 0);
  ControlPoints g = ControlPoints::Zero(2, 6);
  CHECK(feasibility_cost(slow, 0.24, 2.0, 3.0, FeasibilityForm::Ego, g) == 0.0);
  CHECK(feasibility_cost(slow, 0.24, 2.0, 3.0, FeasibilityForm::Paper, g) == 0.0);
}

TEST_CASE("Jd EGO form is per axis with the velocity excess over ts^2", "[cost]") {
  // Constant velocity (3, 0) m/s: one axis 1 m/s over, no acceleration.
  const double ts = 0.2;
  ControlPoints q(2, 5);
  for (int i = 0; i < 5; ++i) q.col(i) = Vec2(3.0 * ts * i, 1.0);
  ControlPoints g = ControlPoints::Zero(2, 5);
  CHECK(feasibility_cost(q, ts, 2.0, 3.0, FeasibilityForm::Ego, g) == Approx(4 * 1.0 / (ts * ts)));
  // Diagonal 2.5 m/s is within 2 m/s per axis: EGO does not penalise it,
  // the paper's |v| form does.
  for (int i = 0; i < 5; ++i) q.col(i) = Vec2(2.5 * ts * i, 2.5 * ts * i) / std::sqrt(2.0);
  CHECK(feasibility_cost(q, ts, 2.0, 3.0, FeasibilityForm::Ego, g) == 0.0);
  CHECK(feasibility_cost(q, ts, 2.0, 3.0, FeasibilityForm::Paper, g) > 0.0);
}

TEST_CASE("Jfit gradient matches central differences, along-track weighs less", "[cost][gradient]") {
  RandomStream rng(24);
  for (int trial = 0; trial < 10; ++trial) {
    const ControlPoints ref_q = wiggly_line(rng, 12, 0.2);
    const FitReference ref{UniformBspline(ref_q, 0.3).knot_points()};
    const ControlPoints q = ref_q + random_points(rng, 12, 0.3);
    const Term f = [&](const ControlPoints& x, ControlPoints& g) {
      return fitness_cost(x, ref, 25.0, 1.0, g);
    };
    const GradientCheck c = check_gradient(q, f);
    CHECK(c.grad_norm > 0);
    CHECK(c.rel_error < kTol);
    check_adds(q, f);
  }
  // A straight reference along x: the same offset costs 25x less along it.
  ControlPoints line(2, 8);
  for (int i = 0; i < 8; ++i) line.col(i) = Vec2(0.4 * i, 0);
  const FitReference ref{UniformBspline(line, 0.3).knot_points()};
  ControlPoints g = ControlPoints::Zero(2, 8);
  ControlPoints along = line, across = line;
  along.row(0).array() += 0.1;
  across.row(1).array() += 0.1;
  CHECK(fitness_cost(line, ref, 25, 1, g) == Approx(0.0).margin(1e-20));
  CHECK(fitness_cost(across, ref, 25, 1, g) == Approx(25 * fitness_cost(along, ref, 25, 1, g)));
}

TEST_CASE("Jr gradient matches central differences, predicted positions at t_i", "[cost][gradient]") {
  RandomStream rng(25);
  const double ts = 0.25, t0 = 10.0, clearance = 1.0;
  for (int trial = 0; trial < 10; ++trial) {
    PredictedObjects objs;
    for (int j = 0; j < 2; ++j) {
      objs.objects.push_back({Vec2(rng.uniform(0, 4), rng.uniform(-1, 1)),
                              Vec2(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)),
                              t0 - rng.uniform(0, 0.3), 0.3});
    }
    // Control points scattered around the first object's predicted track.
    ControlPoints q(2, 12);
    for (int i = 0; i < 12; ++i) {
      const PredictedObject& o = objs.objects[0];
      const Vec2 pj = o.position + o.velocity * (control_point_time(i, t0, ts) - o.observed_at);
      q.col(i) = pj + rng.uniform(0.35, 1.6) * unit(rng.uniform(-kPi, kPi));
    }
    objs.active.assign(12, 1);
    objs.active[5] = 0;
    const Term f = [&](const ControlPoints& x, ControlPoints& g) {
      return risk_cost(x, objs, t0, ts, clearance, g);
    };
    const GradientCheck c = check_gradient(q, f);
    CHECK(c.value > 0);
    CHECK(c.rel_error < kTol);
    check_adds(q, f);
    // an inactive control point gets no gradient
    ControlPoints g = ControlPoints::Zero(2, 12);
    risk_cost(q, objs, t0, ts, clearance, g);
    CHECK(g.col(5).norm() == 0.0);
  }
  // The penalty follows the object: a point 0.5 m from where a 1 m/s object
  // will be at t_3 = t0 + 2 ts is penalised as g(C - (0.5 - r)).
  PredictedObjects one;
  one.objects.push_back({Vec2(0, 0), Vec2(1, 0), t0, 0.2});
  ControlPoints q = ControlPoints::Constant(2, 6, 100.0);
  q.col(3) = Vec2(2 * ts, 0.5);
  ControlPoints g = ControlPoints::Zero(2, 6);
  const double e = clearance - (0.5 - 0.2);
  CHECK(risk_cost(q, one, t0, ts, clearance, g) == Approx(e * e * e));
  CHECK(g.col(3).x() == Approx(0.0).margin(1e-12));
  CHECK(g.col(3).y() < 0.0);  // pushing away from the predicted position lowers the cost
}

TEST_CASE("weighted sum (eq. 14) gradient matches central differences", "[cost][gradient]") {
  RandomStream rng(26);
  for (const char* form : {"ego", "paper"}) {
    BsplineOptimizerParams p;
    p.smoothness_form = form;
    p.feasibility_form = form;
    p.lambda_smooth = 1.3;
    p.lambda_collision = 0.7;
    p.lambda_feasibility = 0.2;
    p.lambda_fitness = 0.9;
    p.lambda_risk = 1.7;
    for (int trial = 0; trial < 5; ++trial) {
      const ControlPoints q = wiggly_line(rng, 14, 0.2);
      AnchorPairs anchors(14);
      for (int i = 4; i < 9; ++i)
        anchors[i].push_back({Vec2(q.col(i)) + Vec2(0, rng.uniform(-0.5, 0.5)), Vec2(0, 1)});
      const FitReference ref{UniformBspline(wiggly_line(rng, 14, 0.1), 0.24).knot_points()};
      PredictedObjects objs;
      objs.objects.push_back({Vec2(q.col(7)) + Vec2(0.3, 0.4), Vec2(-0.5, 0.2), 0.0, 0.3});
      CostTerms terms;
      terms.ts = 0.24;
      terms.start_time = 0.0;
      terms.collision = &anchors;
      terms.fitness = &ref;
      terms.risk = &objs;
      const Term f = [&](const ControlPoints& x, ControlPoints& g) {
        return evaluate_cost(x, terms, p, &g).total;
      };
      const GradientCheck c = check_gradient(q, f);
      CHECK(c.rel_error < kTol);
      check_adds(q, f);
      const CostBreakdown b = evaluate_cost(q, terms, p, nullptr);
      CHECK(b.smoothness > 0);
      CHECK(b.collision > 0);
      CHECK(b.fitness > 0);
      CHECK(b.risk > 0);
      CHECK(b.total == Approx(1.3 * b.smoothness + 0.7 * b.collision + 0.2 * b.feasibility +
                              0.9 * b.fitness + 1.7 * b.risk));
    }
  }
}
