// World::ray_candidates: every fixture a Box2D ray touches, for sensors that
// need more than the first hit (the 3-D LiDAR sees over low obstacles).
#include <box2d/box2d.h>

#include <algorithm>

#include "world/contact_listener.hpp"
#include "world/world.hpp"

namespace ranav {

namespace {

class AllHits : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float) override {
    if (fixture->IsSensor()) return -1.0f;
    const uintptr_t tag = fixture->GetBody()->GetUserData().pointer;
    if (tag == kRobotUserData || tag == 0) return -1.0f;
    hits.push_back(static_cast<int>(tag - 1));
    return 1.0f;  // go on unclipped: every fixture along the ray
  }
  std::vector<int> hits;
};

}  // namespace

std::vector<int> World::ray_candidates(const Vec2& from, const Vec2& to) const {
  if (!((to - from).norm() > 0.0)) return {};
  AllHits cb;
  b2_->RayCast(&cb, b2Vec2(static_cast<float>(from.x()), static_cast<float>(from.y())),
               b2Vec2(static_cast<float>(to.x()), static_cast<float>(to.y())));
  std::sort(cb.hits.begin(), cb.hits.end());
  cb.hits.erase(std::unique(cb.hits.begin(), cb.hits.end()), cb.hits.end());
  return cb.hits;
}

}  // namespace ranav
