// Family `crowd` (docs/suite.md): social-force walkers of a given density
// crossing an open area, across and along the track, and standing people
// near the track that start as social-force walkers.
#pragma once
#include "suite/common_params.hpp"
#include "suite/family.hpp"

namespace ranav {

struct CrowdParams {
  CommonSceneParams common;
  double density_min = 0.02, density_max = 0.08;          // walkers per m^2 of the crowd area
  int starters_min = 1, starters_max = 3;
  double starter_offset_min = 1.0, starter_offset_max = 3.0;  // m, track to a starter
  double trigger_min = 3.0, trigger_max = 6.0;                // m, nominal trigger distance
  double avoid_robot_p = 0.5;                                 // a walker sees the robot
  double walker_speed_min = 1.0, walker_speed_max = 1.4;      // m/s, desired speeds
  void describe(ParamTable& t);
};

// Not `Crowd`: that is the walkers' simulation (world/crowd.hpp), and two
// classes of one name in one program break the one-definition rule.
class CrowdFamily : public Family {
 public:
  std::string name() const override { return "crowd"; }
  void describe(ParamTable& t) override { params.describe(t); }
  nlohmann::ordered_json draft(RandomStream& rng, const std::string& scene_name) const override;
  CrowdParams params;
};

}  // namespace ranav
