// A risk source's identity bit for bit: what decides whether a raster computed
// for it may be reused (PlannerBelief::risk_snapshot).
#include <catch2/catch.hpp>

#include "risk/risk_source.hpp"

using namespace ranav;

TEST_CASE("same_bits tells every field apart, the two zeros included", "[risk]") {
  RiskSource a;
  a.position = Vec2(1.5, -2.0);
  a.velocity = Vec2(0.0, 1.0);
  a.cls = SemanticClass::Person;
  a.type = ObstacleType::II_Moving;
  CHECK(same_bits(a, a));
  RiskSource b = a;
  b.position.x() = std::nextafter(1.5, 2.0);
  CHECK_FALSE(same_bits(a, b));
  b = a;
  b.velocity.x() = -0.0;  // == calls it equal; the gradient's signs can differ
  CHECK(b.velocity == a.velocity);
  CHECK_FALSE(same_bits(a, b));
  b = a;
  b.half_extent.y() = 0.4;
  CHECK_FALSE(same_bits(a, b));
  b = a;
  b.yaw = 0.1;
  CHECK_FALSE(same_bits(a, b));
  b = a;
  b.cls = SemanticClass::Tree;
  CHECK_FALSE(same_bits(a, b));
  b = a;
  b.type = ObstacleType::III_TemporarilyStatic;
  CHECK_FALSE(same_bits(a, b));
  b = a;
  b.weight = 0.5;
  CHECK_FALSE(same_bits(a, b));
}
