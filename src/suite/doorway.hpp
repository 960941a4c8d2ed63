// Family `doorway` (docs/suite.md): a corridor between two rows of buildings
// with recesses (doorways); a person standing in one walks out, across the
// corridor or out and along it.
#pragma once
#include "suite/common_params.hpp"
#include "suite/family.hpp"

namespace ranav {

struct DoorwayParams {
  CommonSceneParams common;
  double half_width_min = 1.5, half_width_max = 2.5;      // m, track to each façade
  double recess_width_min = 1.0, recess_width_max = 1.6;  // m
  double recess_depth_min = 0.6, recess_depth_max = 1.2;  // m
  int recesses_min = 2, recesses_max = 4;                 // per side
  double starter_x_min = 0.35, starter_x_max = 0.8;       // the starter's recess / L
  double trigger_min = 2.5, trigger_max = 5.0;            // m, nominal trigger distance
  double trigger_sight_p = 0.3;                           // a line-of-sight trigger (4 m) is added
  double along_p = 0.5;                                   // out and along instead of across
  double heading_jitter_max = 8.0;                        // deg
  double standing_p = 0.3;                                // each other recess holds a standing person
  double walker_p = 0.5;                                  // a walker comes down the corridor
  void describe(ParamTable& t);
};

class Doorway : public Family {
 public:
  std::string name() const override { return "doorway"; }
  void describe(ParamTable& t) override { params.describe(t); }
  nlohmann::ordered_json draft(RandomStream& rng, const std::string& scene_name) const override;
  DoorwayParams params;
};

}  // namespace ranav
