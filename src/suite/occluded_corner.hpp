// Family `occluded_corner` (docs/suite.md): a person behind a building
// corner (a side street) or behind a courtyard wall (in line with its gate)
// steps out across the track on a distance or line-of-sight trigger.
#pragma once
#include "suite/common_params.hpp"
#include "suite/family.hpp"

namespace ranav {

struct OccludedCornerParams {
  CommonSceneParams common;
  double gate_p = 0.5;                                  // courtyard gate instead of a side street
  double face_offset_min = 1.0, face_offset_max = 2.5;  // m, track to the building face or wall
  double corner_x_min = 0.35, corner_x_max = 0.65;      // corner or gate centre / L
  double street_width_min = 2.5, street_width_max = 4.5;  // m, side street
  double gate_width_min = 1.2, gate_width_max = 2.5;    // m
  double setback_min = 0.6, setback_max = 2.0;          // m behind the face
  double inset_min = 0.4, inset_max = 1.2;              // m from the corner along the track (side street)
  double trigger_min = 3.5, trigger_max = 7.0;          // m, nominal trigger distance
  double sight_range_min = 3.0, sight_range_max = 6.0;  // m, line-of-sight trigger's max_range
  double trigger_distance_p = 0.4;                      // distance trigger only
  double trigger_sight_p = 0.3;                         // line of sight only (the rest: both)
  double heading_jitter_max = 10.0;                     // deg
  int trees_max = 3, standing_max = 2, walkers_max = 1;
  void describe(ParamTable& t);
};

class OccludedCorner : public Family {
 public:
  std::string name() const override { return "occluded_corner"; }
  void describe(ParamTable& t) override { params.describe(t); }
  nlohmann::ordered_json draft(RandomStream& rng, const std::string& scene_name) const override;
  OccludedCornerParams params;
};

}  // namespace ranav
