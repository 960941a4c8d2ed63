// World::ray_cast: Box2D's ray cast proposes fixtures in arbitrary order; the
// exact footprint gives the range, and the closest (then lowest index) wins,
// so the answer does not depend on the order of the callbacks. World::cast_fan
// proposes the fixtures of a ray's sector instead, in body order, and decides
// by the same rule.
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "world/contact_listener.hpp"
#include "world/ray_fan.hpp"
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

// A fixture child's place in a fan: listed in each sector its bounding circle
// reaches as seen from the origin.
struct FanEntry {
  b2Fixture* fixture;
  int child;
};

/// Appends to `out` the sectors (with one spare on each side) that a circle
/// of radius r around m (relative to the origin) covers; all of them when the
/// circle holds the origin.
void sectors_of_circle(const Vec2& m, double r, std::vector<int>& out) {
  const double d = m.norm();
  if (!(d > r)) {
    for (int s = 0; s < RayFan::kSectors; ++s) out.push_back(s);
    return;
  }
  const auto wrap = [](int s) { return (s % RayFan::kSectors + RayFan::kSectors) % RayFan::kSectors; };
  const double theta = std::atan2(m.y(), m.x()), alpha = std::asin(r / d);
  const int lo = RayFan::sector_of(theta - alpha) - 1, hi = RayFan::sector_of(theta + alpha) + 1;
  for (int k = 0, count = wrap(hi - lo) + 1; k < count; ++k) out.push_back(wrap(lo + k));
}

/// The obstacle fixtures within `range` of `origin`, by sector: entries
/// first[s] .. first[s + 1] are sector s's, in body order (a counting sort).
struct SectorTable {
  std::vector<int> first;
  std::vector<FanEntry> entries;
};

SectorTable sort_into_sectors(const std::vector<b2Body*>& bodies, const Vec2& origin, double range) {
  constexpr double kMargin = 0.01;  // m: float rounding of Box2D's shapes, and more
  std::vector<std::pair<int, FanEntry>> listed;
  std::vector<int> sectors;
  for (b2Body* body : bodies) {
    if (!body) continue;
    for (b2Fixture* f = body->GetFixtureList(); f; f = f->GetNext()) {
      if (f->IsSensor()) continue;  // ClosestHit skips them
      for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) {
        b2AABB box;
        f->GetShape()->ComputeAABB(&box, body->GetTransform(), c);
        const Vec2 lo(box.lowerBound.x, box.lowerBound.y), hi(box.upperBound.x, box.upperBound.y);
        const Vec2 m = 0.5 * (lo + hi) - origin;
        const double r = 0.5 * (hi - lo).norm() + kMargin;
        if (m.norm() - r > range + kMargin) continue;  // out of reach of every ray
        sectors.clear();
        sectors_of_circle(m, r, sectors);
        for (int s : sectors) listed.push_back({s, FanEntry{f, c}});
      }
    }
  }
  SectorTable t;
  t.first.assign(RayFan::kSectors + 1, 0);
  for (const auto& e : listed) ++t.first[static_cast<size_t>(e.first) + 1];
  for (int s = 0; s < RayFan::kSectors; ++s) t.first[s + 1] += t.first[s];
  t.entries.resize(listed.size());
  std::vector<int> fill(t.first.begin(), t.first.end() - 1);
  for (const auto& e : listed) t.entries[static_cast<size_t>(fill[static_cast<size_t>(e.first)]++)] = e.second;
  return t;
}

}  // namespace

std::vector<RayHit> World::cast_fan(const RayFan& fan, const Vec2& origin, double range) const {
  const SectorTable table = sort_into_sectors(bodies_, origin, range);
  // Each ray as World::ray_cast casts it, with the fixtures of its sector in
  // place of the ones Box2D's tree would propose: the same shape tests, the
  // same clipping of the ray, the same closest-then-lowest-index rule.
  std::vector<RayHit> hits(fan.size());
  const b2Vec2 p1(static_cast<float>(origin.x()), static_cast<float>(origin.y()));
  for (size_t i = 0; i < fan.size(); ++i) {
    const Vec2 to = origin + range * fan.direction(i);
    const double length = (to - origin).norm();
    if (!(length > 0.0)) continue;
    ClosestHit cb(*this, origin, (to - origin) / length, length, -1);
    b2RayCastInput in;
    in.p1 = p1;
    in.p2 = b2Vec2(static_cast<float>(to.x()), static_cast<float>(to.y()));
    in.maxFraction = 1.0f;
    const int s = fan.sector(i);
    for (int k = table.first[static_cast<size_t>(s)]; k < table.first[static_cast<size_t>(s) + 1]; ++k) {
      const FanEntry& e = table.entries[static_cast<size_t>(k)];
      b2RayCastOutput out;
      if (!e.fixture->RayCast(&out, in, e.child)) continue;
      const b2Vec2 point = (1.0f - out.fraction) * in.p1 + out.fraction * in.p2;
      const float value = cb.ReportFixture(e.fixture, point, out.normal, out.fraction);
      if (value == 0.0f) break;
      if (value > 0.0f) in.maxFraction = value;
    }
    hits[i] = cb.hit;
  }
  return hits;
}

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
