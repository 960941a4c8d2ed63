#include "risk/dynamic_risk.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "common/rng.hpp"
#include "tests/risk/risk_test_util.hpp"

using namespace ranav;

TEST_CASE("dynamic risk: corrected gradient (errata item 5) matches central differences",
          "[risk]") {
  const DynamicRisk d(1.5, Vec2(2.0, 1.0), Vec2(1.2, -0.8), 0.7, 0.4);
  RandomStream rng(42);
  int checked = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec2 p(rng.uniform(-4.0, 8.0), rng.uniform(-5.0, 7.0));
    const double n = (p - d.center()).norm();
    if (std::abs(n - 0.4) < 1e-3) continue;  // the kink of the clamp
    Vec2 g;
    d.value_and_gradient(p, &g);
    const Vec2 fd = test::central_difference([&](const Vec2& q) { return d.value(q); }, p, 1e-6);
    CHECK(test::relative_error(fd, g) < 1e-6);
    ++checked;
  }
  CHECK(checked > 390);
}

TEST_CASE("dynamic risk: the printed eq. 5 is wrong, the corrected one is not", "[risk]") {
  const Vec2 mu(0.0, 0.0), v(1.0, 0.5);
  const double k1 = 0.8;
  const DynamicRisk d(1.0, mu, v, k1, 0.1);
  const Vec2 p(1.7, -0.9), r = p - mu;
  Vec2 g;
  const double R = d.value_and_gradient(p, &g);
  const Vec2 printed = -(R / r.norm()) * (2.0 * r - k1 * v + k1 * v.dot(r) * r);
  const Vec2 fd = test::central_difference([&](const Vec2& q) { return d.value(q); }, p);
  CHECK(test::relative_error(fd, g) < 1e-6);
  CHECK(test::relative_error(fd, printed) > 1e-2);
}

TEST_CASE("dynamic risk: larger in front of a moving obstacle than behind it", "[risk]") {
  const Vec2 v(1.0, 0.0);
  const DynamicRisk d(1.0, Vec2::Zero(), v, 0.5, 0.3);
  for (double dist : {0.5, 1.0, 2.0, 5.0}) {
    const double front = d.value(Vec2(dist, 0.0));
    const double behind = d.value(Vec2(-dist, 0.0));
    const double side = d.value(Vec2(0.0, dist));
    CHECK(front > side);
    CHECK(side > behind);
    // Along v the factor is exp(k1 |v|), against it exp(-k1 |v|) (errata item 4).
    CHECK(front / behind == Approx(std::exp(2.0 * 0.5 * 1.0)));
  }
  // A faster obstacle is riskier in front of it.
  const DynamicRisk fast(1.0, Vec2::Zero(), 2.0 * v, 0.5, 0.3);
  CHECK(fast.value(Vec2(1.0, 0.0)) > d.value(Vec2(1.0, 0.0)));
}

TEST_CASE("dynamic risk: clamped core is finite and continuous (errata item 4)", "[risk]") {
  const double r_min = 0.5;
  const DynamicRisk d(2.0, Vec2(1.0, 1.0), Vec2(0.3, 0.4), 1.0, r_min);
  const double at_centre = d.value(Vec2(1.0, 1.0));
  CHECK(std::isfinite(at_centre));
  CHECK(at_centre == Approx(2.0 / (r_min * r_min)));
  for (int i = 0; i < 16; ++i) {
    const Vec2 dir = unit(i * kPi / 8);
    const double in = d.value(Vec2(1.0, 1.0) + (r_min - 1e-9) * dir);
    const double out = d.value(Vec2(1.0, 1.0) + (r_min + 1e-9) * dir);
    CHECK(in == Approx(out).epsilon(1e-7));
  }
}

TEST_CASE("dynamic risk: below epsilon outside its support radius", "[risk]") {
  const double eps = 1e-2;
  const DynamicRisk d(1.0, Vec2::Zero(), Vec2(1.5, 0.0), 0.5, 0.3);
  const double rad = d.support_radius(eps);
  REQUIRE(rad > 0.0);
  for (int i = 0; i < 64; ++i) CHECK(d.value((rad * (1.0 + 1e-9)) * unit(i * kPi / 32)) < eps);
  const DynamicRisk tiny(1e-6, Vec2::Zero(), Vec2::Zero(), 0.5, 1.0);
  CHECK(tiny.support_radius(eps) < 0.0);
}
