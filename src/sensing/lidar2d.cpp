#include "sensing/lidar2d.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "world/world.hpp"

namespace ranav {

namespace {

std::vector<Vec2> beam_directions(const Lidar2D& lidar) {
  std::vector<Vec2> out;
  out.reserve(static_cast<size_t>(lidar.ray_count()));
  for (int i = 0; i < lidar.ray_count(); ++i) out.push_back(unit(lidar.ray_angle(i)));
  return out;
}

}  // namespace

Lidar2D::Lidar2D(const SensorSpec& spec, RandomStream noise) : spec_(spec), noise_(noise) {
  if (!(spec_.range > 0.0 && spec_.resolution_deg > 0.0 && spec_.fov_deg > 0.0 && spec_.fov_deg <= 360.0 &&
        spec_.rate_hz > 0.0 && spec_.range_noise >= 0.0))
    throw InputError("/sensor: range, fov_deg (<= 360), resolution_deg and rate_hz must be positive");
  const long beams = std::lround(spec_.fov_deg / spec_.resolution_deg);
  // A full circle would repeat its first beam at +180 degrees.
  ray_count_ = static_cast<int>(std::max(1L, beams + (spec_.fov_deg < 360.0 ? 1 : 0)));
  beams_ = RayFan(beam_directions(*this));
}

double Lidar2D::ray_angle(int i) const {
  return deg2rad(-0.5 * spec_.fov_deg + static_cast<double>(i) * spec_.resolution_deg);
}

void Lidar2D::add_hidden(const World& world, const Vec2& origin, const Vec2& dir, RayHit hit,
                         std::vector<Vec2>& out) const {
  // Box2D reports no shape a ray starts inside, so each cast from the last
  // entry point, skipping that obstacle, finds the next one along the beam
  // (an obstacle re-entered after a gap is missed; the cap bounds a beam
  // through many touching shapes).
  constexpr int kMaxHiddenPerBeam = 64;
  double range = hit.range;
  for (int k = 0; k < kMaxHiddenPerBeam && range < spec_.range; ++k) {
    const Vec2 from = origin + range * dir;
    hit = world.ray_cast(from, origin + spec_.range * dir, hit.obstacle);
    if (!hit.hit) return;
    range += hit.range;
    out.push_back(origin + range * dir);
  }
}

Scan Lidar2D::scan(const World& world, double t) {
  Scan s;
  s.t = t;
  s.origin = world.robot_position();
  s.range_max = spec_.range;
  s.rays.resize(static_cast<size_t>(ray_count_));
  const std::vector<RayHit> hits = world.cast_fan(beams_, s.origin, spec_.range);
  for (int i = 0; i < ray_count_; ++i) {
    ScanRay& ray = s.rays[static_cast<size_t>(i)];
    ray.angle = ray_angle(i);
    const Vec2& dir = beams_.direction(static_cast<size_t>(i));
    const RayHit& hit = hits[static_cast<size_t>(i)];
    // One draw per beam whether it hits or not, so the noise of a beam does
    // not depend on what the other beams saw.
    const double noise = spec_.range_noise > 0.0 ? noise_.normal(0.0, spec_.range_noise) : 0.0;
    if (hit.hit) {
      ray.hit = true;
      ray.range = std::clamp(hit.range + noise, 0.0, spec_.range);
      ray.object_id = hit.obstacle;
      ray.cls = world.obstacle(hit.obstacle).cls;
      if (!spec_.occlusion) add_hidden(world, s.origin, dir, hit, s.hidden);
    } else {
      ray.range = spec_.range;
    }
    ray.point = s.origin + ray.range * dir;
  }
  return s;
}

}  // namespace ranav
