// Exact footprint geometry: signed distances and ray entries against closed forms.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/rng.hpp"
#include "tests/support/scenes.hpp"
#include "world/shape_geometry.hpp"

using namespace ranav;
using namespace ranav::test;

TEST_CASE("signed distance to circles, rotated boxes and polygons", "[world][geometry]") {
  const Shape c = circle("c", SemanticClass::Tree, Vec2(1, 1), 0.5).shape;
  CHECK(signed_distance(c, Vec2::Zero(), Vec2(4, 5)) == Approx(4.5));
  CHECK(signed_distance(c, Vec2::Zero(), Vec2(1, 1.2)) == Approx(-0.3));
  CHECK(signed_distance(c, Vec2(2, 0), Vec2(3, 1)) == Approx(-0.5));  // displaced onto the point

  const Shape b = box("b", SemanticClass::Building, Vec2(0, 0), Vec2(2, 1), kPi / 2).shape;  // 2 x 4 upright
  CHECK(signed_distance(b, Vec2::Zero(), Vec2(3, 0)) == Approx(2.0));
  CHECK(signed_distance(b, Vec2::Zero(), Vec2(0, 5)) == Approx(3.0));
  CHECK(signed_distance(b, Vec2::Zero(), Vec2(4, 6)) == Approx(5.0));  // corner (1, 2): (3, 4) away
  CHECK(signed_distance(b, Vec2::Zero(), Vec2(0.5, 0)) == Approx(-0.5));

  const Shape p = polygon("p", SemanticClass::Unknown, {Vec2(0, 0), Vec2(4, 0), Vec2(0, 3)}).shape;
  CHECK(signed_distance(p, Vec2::Zero(), Vec2(2, -1)) == Approx(1.0));
  CHECK(signed_distance(p, Vec2::Zero(), Vec2(-3, -4)) == Approx(5.0));
  CHECK(signed_distance(p, Vec2::Zero(), Vec2(4, 3)) == Approx(12.0 / 5.0));  // to the hypotenuse
  CHECK(signed_distance(p, Vec2::Zero(), Vec2(0.5, 1)) == Approx(-0.5));
}

TEST_CASE("ray entry distances, misses, and rays starting inside", "[world][geometry]") {
  const Shape c = circle("c", SemanticClass::Tree, Vec2(5, 0), 1.0).shape;
  CHECK(ray_entry(c, Vec2::Zero(), Vec2(0, 0), Vec2(1, 0)) == Approx(4.0).epsilon(1e-14));
  CHECK(std::isinf(ray_entry(c, Vec2::Zero(), Vec2(0, 0), Vec2(-1, 0))));
  CHECK(std::isinf(ray_entry(c, Vec2::Zero(), Vec2(0, 2), Vec2(1, 0))));
  CHECK(std::isinf(ray_entry(c, Vec2::Zero(), Vec2(5, 0), Vec2(1, 0))));  // inside

  const Shape b = box("b", SemanticClass::Building, Vec2(5, 0), Vec2(1, 1), kPi / 4).shape;
  CHECK(ray_entry(b, Vec2::Zero(), Vec2(0, 0), Vec2(1, 0)) == Approx(5.0 - std::sqrt(2.0)).epsilon(1e-14));
  const Vec2 d = Vec2(1, 1).normalized();
  CHECK(std::isinf(ray_entry(b, Vec2::Zero(), Vec2(0, 0), Vec2(0, 1))));
  CHECK(ray_entry(b, Vec2::Zero(), Vec2(5, -5), Vec2(0, 1)) == Approx(5.0 - std::sqrt(2.0)));
  CHECK(std::isfinite(ray_entry(b, Vec2::Zero(), Vec2(3, -2), d)));

  const Shape p = polygon("p", SemanticClass::Unknown, {Vec2(0, 0), Vec2(4, 0), Vec2(0, 3)}).shape;
  CHECK(ray_entry(p, Vec2::Zero(), Vec2(-2, 1), Vec2(1, 0)) == Approx(2.0));
  CHECK(ray_entry(p, Vec2::Zero(), Vec2(4, 3), Vec2(-0.6, -0.8)) == Approx(12.0 / 5.0));
  CHECK(std::isinf(ray_entry(p, Vec2::Zero(), Vec2(1, 1), Vec2(1, 0))));
  CHECK(ray_entry(p, Vec2(10, 0), Vec2(8, 1), Vec2(1, 0)) == Approx(2.0));
}

namespace {

// A box's ray entry by the Cyrus-Beck clip of its four sides, each side's
// plane terms as Eigen's dot products form them: the definition the box test
// is written from.
double clipped_box_entry(const Shape& b, const Vec2& origin, const Vec2& dir) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const Vec2 v = origin - b.center;
  const Vec2 o(c * v.x() + s * v.y(), -s * v.x() + c * v.y());
  const Vec2 d(c * dir.x() + s * dir.y(), -s * dir.x() + c * dir.y());
  const double inf = std::numeric_limits<double>::infinity();
  double t_in = -inf, t_out = inf;
  bool empty = false;
  const double hx = b.half_extent.x(), hy = b.half_extent.y();
  const Vec2 normals[4] = {Vec2(1, 0), Vec2(-1, 0), Vec2(0, 1), Vec2(0, -1)};
  const Vec2 points[4] = {Vec2(hx, 0), Vec2(-hx, 0), Vec2(0, hy), Vec2(0, -hy)};
  for (int k = 0; k < 4; ++k) {
    const double num = normals[k].dot(points[k] - o), den = normals[k].dot(d);
    if (den == 0.0) {
      empty = empty || num < 0.0;
      continue;
    }
    if (den < 0.0)
      t_in = std::max(t_in, num / den);
    else
      t_out = std::min(t_out, num / den);
  }
  return empty || t_in > t_out || t_in < 0.0 ? inf : t_in;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("a box's ray entry is its four-sided clip bit for bit", "[world][geometry]") {
  // Rotated boxes hit from outside, rays along the axes (a zero direction
  // component), origins on a side or a corner of an axis-aligned box (zero
  // numerators of either sign), inside and behind.
  RandomStream rng(5, "geometry", 0, "box entry");
  int rays = 0, hits = 0, differ = 0;
  for (int k = 0; k < 4000; ++k) {
    const bool aligned = k % 2 == 0;
    const Vec2 half(0.25 * (1 + static_cast<int>(rng.index(8))), 0.25 * (1 + static_cast<int>(rng.index(8))));
    const Shape b = box("b", SemanticClass::Building, Vec2::Zero(), half, aligned ? 0.0 : rng.uniform(-kPi, kPi)).shape;
    Vec2 origin(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
    const double along = 0.25 * (static_cast<int>(rng.index(33)) - 16);  // -4 to 4 m, on the 0.25 m grid
    if (aligned && k % 4 == 0) origin = Vec2(rng.index(2) ? half.x() : -half.x(), along);
    if (aligned && k % 8 == 2) origin = Vec2(along, rng.index(2) ? half.y() : -half.y());
    const double heading = k % 3 == 0 ? 0.5 * kPi * static_cast<int>(rng.index(4)) : rng.uniform(-kPi, kPi);
    const Vec2 dir = k % 3 == 0 ? Vec2(std::round(std::cos(heading)), std::round(std::sin(heading))) : unit(heading);
    const double got = ray_entry(b, Vec2::Zero(), origin, dir), want = clipped_box_entry(b, origin, dir);
    ++rays;
    hits += std::isfinite(want);
    if (!same_bits(got, want)) {
      UNSCOPED_INFO("ray " << k << ": " << got << " vs " << want);
      ++differ;
    }
  }
  INFO(rays << " rays, " << hits << " hits");
  REQUIRE(hits > 500);
  CHECK(differ == 0);
}
