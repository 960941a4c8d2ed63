// Occlusion risk, the paper's scene 2: a person may step out from behind a
// house, so the house's corners that bound space the sensor has not seen
// become risk sources.
//
// Rule (from one scan): between two neighbouring rays, the nearer one hits a
// building (or a wall, when `include_walls`) and the farther one either hits
// nothing or ends at least `min_depth_jump_m` further away. The nearer hit
// is then a silhouette point of the building, i.e. a convex corner (within
// one ray spacing), and the space behind it along the rays is hidden from
// the sensor. A corner is reported at that hit point.
// With a memory map (accumulate mode), a corner whose shadow has been seen
// before is dropped: the probe point `probe_distance_m` beyond the corner
// along the ray, two cells into the shadow, must not be observed free.
#pragma once
#include <vector>

#include "common/params.hpp"
#include "perception/local_occupancy_map.hpp"
#include "perception/perceived_object.hpp"
#include "sensing/scan.hpp"

namespace ranav {

struct OcclusionParams {
  bool enabled = false;          // on for the RA-Nav planners only (set by the planner factory)
  double weight = 1.0;           // risk weight of each corner
  double min_depth_jump_m = 1.0; // range jump that makes a silhouette (m)
  bool include_walls = false;    // wall ends count as corners too
  double probe_distance_m = 1.0; // memory check: how far behind the corner to look (m)
  void describe(ParamTable& t);
};

/// The occlusion corners of `scan` (empty when disabled). `seen`, when not
/// null, drops corners whose shadow that map has observed free.
std::vector<OcclusionCorner> detect_occlusion_corners(const Scan& scan, const OcclusionParams& p,
                                                      const LocalOccupancyMap* seen = nullptr);

}  // namespace ranav
