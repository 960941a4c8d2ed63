// World::ray_cast: Box2D's ray cast proposes fixtures in arbitrary order; the
// exact footprint gives the range, and the closest (then lowest index) wins,
// so the answer does not depend on the order of the callbacks.
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "world/contact_listener.hpp"
#include "world/shape_geometry.hpp"
#include "world/world.hpp"

namespace ranav {

namespace {

/// Extra length (m) kept beyond a reported hit when clipping the ray, so a
/// footprint whose single-precision hit lies a hair behind still gets compared
/// exactly.
constexpr double kClipMargin = 1e-3;

class ClosestHit : public b2RayCastCallback {
 public:
  ClosestHit(const World& world, const Vec2& from, const Vec2& dir, double length, int skip)
      : world_(world), from_(from), dir_(dir), length_(length), skip_(skip) {}

  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (fixture->IsSensor()) return -1.0f;
    const uintptr_t tag = fixture->GetBody()->GetUserData().pointer;
    if (tag == kRobotUserData || tag == 0) return -1.0f;
    const int i = static_cast<int>(tag - 1);
    if (i == skip_) return -1.0f;
    const double range = ray_entry(world_.obstacle(i).shape, world_.obstacle_offset(i), from_, dir_);
    if (!(range <= length_)) return -1.0f;  // Box2D grazed what the exact footprint misses
    if (!hit.hit || range < hit.range || (range == hit.range && i < hit.obstacle)) {
      hit.hit = true;
      hit.range = range;
      hit.obstacle = i;
    }
    clip_ = std::min(clip_, std::min(1.0f, fraction + static_cast<float>(kClipMargin / length_)));
    return clip_;
  }

  RayHit hit;

 private:
  const World& world_;
  Vec2 from_, dir_;
  double length_;
  int skip_;
  float clip_ = 1.0f;
};

}  // namespace

RayHit World::ray_cast(const Vec2& from, const Vec2& to, int skip_obstacle) const {
  const double length = (to - from).norm();
  if (!(length > 0.0)) return {};
  ClosestHit cb(*this, from, (to - from) / length, length, skip_obstacle);
  b2_->RayCast(&cb, b2Vec2(static_cast<float>(from.x()), static_cast<float>(from.y())),
               b2Vec2(static_cast<float>(to.x()), static_cast<float>(to.y())));
  return cb.hit;
}

bool World::line_of_sight(const Vec2& from, const Vec2& to, int skip_obstacle) const {
  return !ray_cast(from, to, skip_obstacle).hit;
}

}  // namespace ranav
