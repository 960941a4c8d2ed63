// What a planner hands to the controller: a time-parameterised reference.
#pragma once
#include <memory>

#include "common/geometry.hpp"

namespace ranav {

/// Reference position, velocity and acceleration at one time.
struct TrajectoryPoint {
  Vec2 p = Vec2::Zero();
  Vec2 v = Vec2::Zero();
  Vec2 a = Vec2::Zero();
};

/// A reference trajectory over absolute simulation time [start_time, end_time].
/// Sampling outside the interval clamps: before the start it returns the start
/// state, after the end the end position at rest.
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual double start_time() const = 0;
  virtual double end_time() const = 0;
  virtual TrajectoryPoint sample(double t) const = 0;
  /// sample(t).p without the derivatives, for callers that need none (the
  /// safety check samples the trajectory some 200 times per check).
  virtual Vec2 sample_position(double t) const { return sample(t).p; }
};

using TrajectoryPtr = std::shared_ptr<const Trajectory>;

}  // namespace ranav
