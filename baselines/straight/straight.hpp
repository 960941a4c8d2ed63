// `straight`: a REFERENCE planner, not a method. It flies the straight line
// from the start to the goal with a trapezoidal speed profile under the
// robot's limits and ignores its sensor, so the world, the controller and the
// trial loop can be exercised before (and compared against) the real planners.
// It plans once and keeps that trajectory.
#pragma once
#include <memory>

#include "common/params.hpp"
#include "planning/planner.hpp"

namespace ranav {

/// Parameters of `straight`.
struct StraightParams {
  double rate_hz = 10.0;         // planning calls per second (all but the first return Keep)
  double speed_fraction = 1.0;   // cruise speed as a fraction of v_max
  double accel_fraction = 1.0;   // acceleration as a fraction of a_max
  void describe(ParamTable& t);
};

class StraightPlanner : public Planner {
 public:
  explicit StraightPlanner(const StraightParams& params = {}) : params_(params) {}
  double rate_hz() const override { return params_.rate_hz; }
  void reset(const RobotState& start, const Vec2& goal, const RobotLimits& limits) override;
  PlanResult plan(const PlannerInput& in) override;

 private:
  StraightParams params_;
  bool planned_ = false;
};

/// The registry entry of `straight`.
PlannerInfo straight_planner_info();

}  // namespace ranav
