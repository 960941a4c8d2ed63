#include "risk/static_risk.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "common/rng.hpp"
#include "tests/risk/risk_test_util.hpp"
#include "risk/source_risk.hpp"

using namespace ranav;

TEST_CASE("static risk: analytic gradient (eq. 2) matches central differences, rotated covariance",
          "[risk]") {
  for (auto norm : {RiskNormalisation::Peak, RiskNormalisation::Density}) {
    const Eigen::Matrix2d sigma = static_covariance(Vec2(2.5, 1.0), 0.7, 1.0, 0.05);
    const StaticRisk s(2.0, Vec2(1.0, -2.0), sigma, norm);
    int checked = 0;
    for (int i = -6; i <= 6; ++i) {
      for (int j = -6; j <= 6; ++j) {
        const Vec2 p(1.0 + 0.73 * i, -2.0 + 0.61 * j);
        Vec2 g;
        const double r = s.value_and_gradient(p, &g);
        REQUIRE(r == Approx(s.value(p)).epsilon(1e-15));
        if (g.norm() < 1e-4) continue;
        const Vec2 fd = test::central_difference([&](const Vec2& q) { return s.value(q); }, p);
        CHECK(test::relative_error(fd, g) < 1e-6);
        ++checked;
      }
    }
    CHECK(checked > 100);
  }
}

TEST_CASE("static risk: covariance is rotated by the obstacle's yaw (errata item 2)", "[risk]") {
  const Eigen::Matrix2d s0 = static_covariance(Vec2(3.0, 1.0), 0.0, 1.0, 0.05);
  CHECK(s0(0, 0) == Approx(9.0));
  CHECK(s0(1, 1) == Approx(1.0));
  CHECK(s0(0, 1) == Approx(0.0).margin(1e-15));
  const Eigen::Matrix2d s90 = static_covariance(Vec2(3.0, 1.0), kPi / 2, 1.0, 0.05);
  CHECK(s90(0, 0) == Approx(1.0));
  CHECK(s90(1, 1) == Approx(9.0));
  // A source turned by 45 degrees is elongated along the diagonal.
  const StaticRisk r45(1.0, Vec2::Zero(), static_covariance(Vec2(3.0, 1.0), kPi / 4, 1.0, 0.05),
                       RiskNormalisation::Peak);
  CHECK(r45.value(Vec2(2.0, 2.0)) > r45.value(Vec2(2.0, -2.0)));
  // sigma_min keeps a point source regular.
  const Eigen::Matrix2d sp = static_covariance(Vec2::Zero(), 0.0, 1.0, 0.05);
  CHECK(sp.determinant() > 0.0);
}

TEST_CASE("static risk: peak form peaks at k whatever the size", "[risk]") {
  for (double half : {0.2, 2.5, 20.0}) {
    const StaticRisk s(3.0, Vec2(4.0, 5.0), static_covariance(Vec2(half, half), 0.3, 1.0, 0.05),
                       RiskNormalisation::Peak);
    CHECK(s.value(Vec2(4.0, 5.0)) == 3.0);
    CHECK(s.value(Vec2(4.1, 5.0)) < 3.0);
  }
}

TEST_CASE("static risk: density form integrates to k (errata item 1, (2 pi)^2)", "[risk]") {
  const double k = 2.5;
  const StaticRisk s(k, Vec2(0.3, -0.2), static_covariance(Vec2(1.5, 0.7), 0.4, 1.0, 0.05),
                     RiskNormalisation::Density);
  // Midpoint rule over +-12 sigma_max: the truncated tail is < 1e-30.
  const double h = 0.02, L = 18.0;
  double sum = 0.0;
  for (double x = -L + h / 2; x < L; x += h)
    for (double y = -L + h / 2; y < L; y += h) sum += s.value(Vec2(x, y));
  CHECK(sum * h * h == Approx(k).epsilon(1e-6));
}

TEST_CASE("static risk: the raster support box holds everything >= epsilon", "[risk]") {
  const double eps = 1e-2;
  const StaticRisk s(2.0, Vec2(1.0, 1.0), static_covariance(Vec2(2.0, 0.5), 0.5, 1.0, 0.05),
                     RiskNormalisation::Peak);
  const Vec2 h = s.support_half_extent(eps);
  for (int i = 0; i < 720; ++i) {
    const Vec2 dir = unit(i * kPi / 360);
    // On the box boundary along dir, the risk is below eps.
    const double t = std::min(std::abs(dir.x()) > 1e-12 ? h.x() / std::abs(dir.x()) : 1e300,
                              std::abs(dir.y()) > 1e-12 ? h.y() / std::abs(dir.y()) : 1e300);
    CHECK(s.value(Vec2(1.0, 1.0) + (t * (1.0 + 1e-9)) * dir) < eps);
  }
}

TEST_CASE("static risk: a Type III person weighs more than a Type I tree of the same size",
          "[risk]") {
  RiskParams params;
  RiskSource tree;
  tree.cls = SemanticClass::Tree;
  tree.type = ObstacleType::I_Static;
  tree.half_extent = Vec2(0.5, 0.5);
  RiskSource person = tree;
  person.cls = SemanticClass::Person;
  person.type = ObstacleType::III_TemporarilyStatic;
  const SourceRisk rt(tree, params), rp(person, params);
  for (double d : {0.0, 0.3, 1.0, 2.0}) CHECK(rp.value(Vec2(d, 0.0)) > rt.value(Vec2(d, 0.0)));
  // Even with equal class weights the type multiplier alone decides.
  params.k_person = params.k_tree;
  const SourceRisk rp2(person, params), rt2(tree, params);
  CHECK(rp2.value(Vec2(0.4, 0.0)) > rt2.value(Vec2(0.4, 0.0)));
  // And params that invert the order are rejected.
  params.type_III_multiplier = 0.5;
  CHECK_THROWS(params.validate());
}
