#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "trajectory/lbfgs_driver.hpp"
#include "trajectory/more_thuente_line_search.hpp"

using namespace ranav;

namespace {

const double kPi = std::acos(-1.0);

// The six test functions of Moré and Thuente (1994, Section 5) with the
// ftol (mu) and gtol (eta) the paper runs each with.
struct TestFunction {
  const char* name;
  std::function<LineSample(double)> phi;
  double ftol, gtol;
};

LineSample f1(double a) {  // -a / (a^2 + b), b = 2
  const double b = 2.0, d = a * a + b;
  return {-a / d, (a * a - b) / (d * d)};
}

LineSample f2(double a) {  // (a + b)^5 - 2 (a + b)^4, b = 0.004
  const double u = a + 0.004;
  return {std::pow(u, 5) - 2.0 * std::pow(u, 4), 5.0 * std::pow(u, 4) - 8.0 * std::pow(u, 3)};
}

LineSample f3(double a) {  // phi0(a) + 2 (1 - b) / (l pi) sin(l pi a / 2), b = 0.01, l = 39
  const double b = 0.01, l = 39.0;
  double v, g;
  if (a <= 1.0 - b) {
    v = 1.0 - a;
    g = -1.0;
  } else if (a >= 1.0 + b) {
    v = a - 1.0;
    g = 1.0;
  } else {
    v = (a - 1.0) * (a - 1.0) / (2.0 * b) + b / 2.0;
    g = (a - 1.0) / b;
  }
  return {v + 2.0 * (1.0 - b) / (l * kPi) * std::sin(l * kPi * a / 2.0),
          g + (1.0 - b) * std::cos(l * kPi * a / 2.0)};
}

// gamma(b1) sqrt((1 - a)^2 + b2^2) + gamma(b2) sqrt(a^2 + b1^2), gamma(b) = sqrt(1 + b^2) - b.
std::function<LineSample(double)> yanai(double b1, double b2) {
  return [b1, b2](double a) {
    const double g1 = std::sqrt(1.0 + b1 * b1) - b1, g2 = std::sqrt(1.0 + b2 * b2) - b2;
    const double r1 = std::sqrt((1.0 - a) * (1.0 - a) + b2 * b2), r2 = std::sqrt(a * a + b1 * b1);
    return LineSample{g1 * r1 + g2 * r2, g1 * (a - 1.0) / r1 + g2 * a / r2};
  };
}

std::vector<TestFunction> test_functions() {
  return {{"1", f1, 0.001, 0.1},
          {"2", f2, 0.1, 0.1},
          {"3", f3, 0.1, 0.1},
          {"4", yanai(0.001, 0.001), 0.001, 0.001},
          {"5", yanai(0.01, 0.001), 0.001, 0.001},
          {"6", yanai(0.001, 0.01), 0.001, 0.001}};
}

}  // namespace

TEST_CASE("Moré-Thuente meets the strong Wolfe conditions on the paper's six functions", "[lbfgs][line_search]") {
  for (const TestFunction& tf : test_functions()) {
    for (double first : {1e-3, 1e-1, 1e1, 1e3}) {
      MoreThuenteSettings s;
      s.ftol = tf.ftol;
      s.gtol = tf.gtol;
      s.liblbfgs_case3_bound = false;  // the paper's algorithm
      double last_step = -1.0;
      const LineFunction phi = [&](double a) {
        last_step = a;
        return tf.phi(a);
      };
      const LineSample zero = tf.phi(0.0);
      const MoreThuenteResult r = more_thuente_search(phi, zero, first, s);
      INFO("function " << tf.name << " from " << first << ": " << to_string(r.end) << " at " << r.step
                       << " after " << r.trials << " trials");
      REQUIRE(r.end == MoreThuenteEnd::Satisfied);
      // Both conditions, checked on the function itself.
      const LineSample at = tf.phi(r.step);
      CHECK(at.value <= zero.value + tf.ftol * r.step * zero.slope);
      CHECK(std::abs(at.slope) <= tf.gtol * std::abs(zero.slope));
      CHECK(last_step == r.step);  // the caller's point is the result's
      CHECK(r.trials <= 20);
    }
  }
}

TEST_CASE("released EGO's Moré-Thuente gives up where the paper's succeeds", "[lbfgs][line_search]") {
  // Function 4 from a = 0.001 with mu = eta = 0.001: the first trial is the
  // third case with no usable cubic minimum. The paper's search then steps
  // forward; liblbfgs' former bound rule (by the sign of theta) steps back to
  // the interval's lower end, and the search ends in a rounding error at the
  // first trial's step. EGO's lbfgs.hpp has that rule.
  const std::function<LineSample(double)> f4 = yanai(0.001, 0.001);
  MoreThuenteSettings s;
  s.ftol = s.gtol = 0.001;
  s.liblbfgs_case3_bound = true;
  const MoreThuenteResult released = more_thuente_search(f4, f4(0.0), 1e-3, s);
  CHECK(released.end == MoreThuenteEnd::RoundingError);
  CHECK(released.step == 1e-3);
  s.liblbfgs_case3_bound = false;
  const MoreThuenteResult paper = more_thuente_search(f4, f4(0.0), 1e-3, s);
  CHECK(paper.end == MoreThuenteEnd::Satisfied);
  CHECK(paper.step > released.step);  // forward, where liblbfgs' rule went back
}

TEST_CASE("Moré-Thuente accepts a first step that meets both conditions", "[lbfgs][line_search]") {
  // Function 1 at a = 10: phi = -0.098 is below the sufficient-decrease line
  // (-0.005) and |phi'| = 0.0094 is below gtol |phi'(0)| = 0.05.
  MoreThuenteSettings s;
  s.ftol = 0.001;
  s.gtol = 0.1;
  const MoreThuenteResult r = more_thuente_search(f1, f1(0.0), 10.0, s);
  CHECK(r.end == MoreThuenteEnd::Satisfied);
  CHECK(r.trials == 1);
  CHECK(r.step == 10.0);
}

TEST_CASE("Moré-Thuente's failures end as liblbfgs' do", "[lbfgs][line_search]") {
  MoreThuenteSettings s;
  s.ftol = 0.001;
  s.gtol = 0.1;
  int calls = 0;
  const LineFunction counted = [&](double a) {
    ++calls;
    return f1(a);
  };
  SECTION("an ascent direction: no evaluation") {
    const LineSample uphill{0.0, 0.5};
    CHECK(more_thuente_search(counted, uphill, 1.0, s).end == MoreThuenteEnd::NotDescent);
    CHECK(calls == 0);
  }
  SECTION("a step that is not positive") {
    CHECK(more_thuente_search(counted, f1(0.0), 0.0, s).end == MoreThuenteEnd::InvalidStep);
    CHECK(calls == 0);
  }
  SECTION("the trial cap is tested before the conditions, as in liblbfgs") {
    // The first step meets both conditions (see the test above), yet with one
    // trial allowed the search reports the cap.
    s.max_trials = 1;
    const MoreThuenteResult r = more_thuente_search(counted, f1(0.0), 10.0, s);
    CHECK(r.end == MoreThuenteEnd::MaximumTrials);
    CHECK(calls == 1);
  }
  SECTION("a line with no minimum runs to max_step") {
    // phi(a) = -a: the decrease never flattens, and each trial extrapolates
    // to a + 4 (a - best), the upper end of the unbracketed interval, until
    // the step is clipped to max_step.
    s.max_step = 100.0;
    std::vector<double> steps;
    const LineFunction line = [&](double a) {
      steps.push_back(a);
      return LineSample{-a, -1.0};
    };
    const MoreThuenteResult r = more_thuente_search(line, {0.0, -1.0}, 1.0, s);
    CHECK(r.end == MoreThuenteEnd::MaximumStep);
    CHECK(steps == std::vector<double>{1.0, 5.0, 21.0, 85.0, 100.0});
  }
}

TEST_CASE("L-BFGS with the Moré-Thuente search minimises Rosenbrock's function", "[lbfgs][line_search]") {
  // The case that LBFGS++ 0.1.0's own Moré-Thuente search fails after 18
  // evaluations (docs/deviations.md).
  const LbfgsObjective rosenbrock = [](const Eigen::VectorXd& x, Eigen::VectorXd& g, bool&) {
    const double a = 1.0 - x(0), b = x(1) - x(0) * x(0);
    g(0) = -2.0 * a - 400.0 * x(0) * b;
    g(1) = 200.0 * b;
    return a * a + 100.0 * b * b;
  };
  for (LbfgsLineSearch search : {LbfgsLineSearch::NocedalWright, LbfgsLineSearch::MoreThuenteReleased,
                                 LbfgsLineSearch::MoreThuentePaper}) {
    LbfgsSettings s;
    s.epsilon = 1e-8;
    s.max_linesearch = 40;
    s.line_search = search;
    Eigen::VectorXd x(2);
    x << -1.2, 1.0;
    const LbfgsOutcome out = run_lbfgs(rosenbrock, x, s);
    INFO("search " << static_cast<int>(search) << ": " << to_string(out.status) << " " << out.message
                   << " after " << out.evaluations);
    CHECK(out.status == LbfgsStatus::Converged);
    CHECK(x(0) == Approx(1.0).margin(1e-6));
    CHECK(x(1) == Approx(1.0).margin(1e-6));
  }
}
