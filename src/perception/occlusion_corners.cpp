#include "perception/occlusion_corners.hpp"

#include <cmath>

#include "perception/scan_clustering.hpp"

namespace ranav {

void OcclusionParams::describe(ParamTable& t) {
  t.add("occlusion", enabled, "building corners bounding unseen space become risk sources");
  t.add("occlusion_weight", weight, "risk weight of an occlusion corner", 0, 1e6);
  t.add("occlusion_min_depth_jump_m", min_depth_jump_m, "range jump behind a building edge that makes it a corner (m)", 0.01, 1000);
  t.add("occlusion_include_walls", include_walls, "wall ends count as occlusion corners too");
  t.add("occlusion_probe_distance_m", probe_distance_m, "how far behind a corner the memory map is checked (m)", 0, 100);
}

namespace {

bool occluder(const ScanRay& r, const OcclusionParams& p) {
  return r.hit && (r.cls == SemanticClass::Building || (p.include_walls && r.cls == SemanticClass::Wall));
}

}  // namespace

std::vector<OcclusionCorner> detect_occlusion_corners(const Scan& scan, const OcclusionParams& p,
                                                      const LocalOccupancyMap* seen) {
  std::vector<OcclusionCorner> out;
  const int n = static_cast<int>(scan.rays.size());
  if (!p.enabled || n < 2) return out;
  const int pairs = is_full_circle_scan(scan) ? n : n - 1;
  for (int i = 0; i < pairs; ++i) {
    const ScanRay& a = scan.rays[i];
    const ScanRay& b = scan.rays[(i + 1) % n];
    for (int side = 0; side < 2; ++side) {
      const ScanRay& near = side == 0 ? a : b;
      const ScanRay& far = side == 0 ? b : a;
      if (!occluder(near, p)) continue;
      if (far.hit && far.range - near.range < p.min_depth_jump_m) continue;
      const Vec2 d = unit(near.angle);
      // Into the shadow: perpendicular to the ray, away from the far ray.
      const Vec2 perp(-d.y(), d.x());
      const Vec2 to_far = unit(far.angle);
      const Vec2 into_shadow = perp.dot(to_far) > 0 ? Vec2(-perp) : perp;
      if (seen) {
        const double cell = seen->params().resolution;
        const Vec2 probe = near.point + d * p.probe_distance_m + into_shadow * (2.0 * cell);
        if (seen->state(probe) == LocalOccupancyMap::CellState::Free) continue;
      }
      OcclusionCorner c;
      c.position = near.point;
      c.weight = p.weight;
      c.shadow_dir = d;
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace ranav
