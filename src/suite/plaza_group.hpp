// Family `plaza_group` (docs/suite.md): groups of standing people beside the
// track on an open plaza, of which exactly `starts` members (drawn per trial)
// walk across it, beside steady walkers crossing the plaza.
#pragma once
#include "suite/common_params.hpp"
#include "suite/family.hpp"

namespace ranav {

struct PlazaGroupParams {
  CommonSceneParams common;
  int groups_min = 2, groups_max = 3;
  int group_size_min = 3, group_size_max = 5;
  double group_offset_min = 1.5, group_offset_max = 4.0;  // m, track to a group centre
  double group_x_min = 0.25, group_x_max = 0.8;           // group centre / L
  double starts_two_p = 0.3;                              // a group of four or more has starts: 2
  double trigger_min = 3.0, trigger_max = 6.0;            // m, nominal trigger distance of the members
  double heading_jitter_max = 25.0;                       // deg, of a starting member
  int walkers_min = 2, walkers_max = 5;                   // steady walkers crossing the plaza
  int obstacles_max = 4;                                  // trees and benches
  void describe(ParamTable& t);
};

class PlazaGroup : public Family {
 public:
  std::string name() const override { return "plaza_group"; }
  void describe(ParamTable& t) override { params.describe(t); }
  nlohmann::ordered_json draft(RandomStream& rng, const std::string& scene_name) const override;
  PlazaGroupParams params;
};

}  // namespace ranav
