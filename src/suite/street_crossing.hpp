// Family `street_crossing` (docs/suite.md): a street with parked vehicles on
// one or both kerbs; a person standing in a gap between vehicles, set back
// from the street, crosses when the robot comes within a trigger distance.
#pragma once
#include "suite/common_params.hpp"
#include "suite/family.hpp"

namespace ranav {

struct StreetCrossingParams {
  CommonSceneParams common;
  double kerb_offset_min = 1.0, kerb_offset_max = 2.2;  // m, track to the near cars' street-side faces
  double far_offset_min = 1.5, far_offset_max = 2.5;    // m, track to the far kerb
  double both_kerbs_p = 0.5;                             // cars along the far kerb too
  double gap_min = 0.8, gap_max = 2.0;                   // m, between parked cars
  double starter_gap_min = 1.0, starter_gap_max = 1.8;   // m, the starter's gap
  double starter_x_min = 0.4, starter_x_max = 0.75;      // the starter's gap centre / L
  double starter_depth_min = 0.2, starter_depth_max = 0.8;  // into the gap / car width
  double trigger_min = 3.0, trigger_max = 6.0;           // m, nominal trigger distance
  double heading_jitter_max = 12.0;                      // deg
  double second_starter_p = 0.25;
  double pavement_min = 2.0, pavement_max = 3.5;         // m
  int trees_max = 3, standing_max = 2, walkers_max = 2;
  void describe(ParamTable& t);
};

class StreetCrossing : public Family {
 public:
  std::string name() const override { return "street_crossing"; }
  void describe(ParamTable& t) override { params.describe(t); }
  nlohmann::ordered_json draft(RandomStream& rng, const std::string& scene_name) const override;
  StreetCrossingParams params;
};

}  // namespace ranav
