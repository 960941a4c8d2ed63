// The deterministic world of one trial (the MuJoCo "data" of a Scenario
// "model"): a Box2D 2.4 world with zero gravity stepped at the scenario's fixed
// step. Static obstacles are static bodies, people and vehicles with a
// behaviour are kinematic bodies driven by a BehaviourDriver (social-force
// people by the accelerations of a Crowd), the robot is a dynamic body
// (gravity scale 0) with one sensor circle, so contacts are reported without
// a physical response. Box2D finds candidates (contacts, ray hits); the exact
// double-precision footprints of shape_geometry.hpp decide.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/params.hpp"
#include "common/rng.hpp"
#include "scenario/scenario.hpp"
#include "world/behaviour.hpp"

class b2World;
class b2Body;

namespace ranav {

class ContactListener;
class Crowd;
class RayFan;

/// Settings of the physics engine.
struct WorldParams {
  int velocity_iterations = 8;  // Box2D's documented default
  int position_iterations = 3;  // Box2D's documented default
  void describe(ParamTable& t);
};

/// Ground truth of one obstacle for metrics and rendering (never for planners).
struct ObstacleState {
  Vec2 p = Vec2::Zero();  // reference point (centre / centroid)
  Vec2 v = Vec2::Zero();  // mean velocity over the last step
  bool moving = false;    // driven by a behaviour (kinematic body)
  bool started = false;   // dynamic: always; sudden start: a trigger has fired
  double start_time = 0.0;       // when it started (trigger time); NaN before
  double walk_start_time = 0.0;  // start_time + start_delay; NaN before the start
  bool walking = false;          // has begun to walk
};

/// What the robot hit.
struct WorldCollision {
  int obstacle = -1;  // index into Scenario::obstacles; -1 for the bounds
  std::string id;     // obstacle id, or "bounds"
  SemanticClass cls = SemanticClass::Unknown;
};

/// The first obstacle along a ray.
struct RayHit {
  bool hit = false;
  double range = 0.0;  // distance from the ray's start to the hit (exact)
  int obstacle = -1;
};

class World {
 public:
  /// Builds the world of a concrete (already drawn) scenario; `people` is the
  /// trial's stream of the social-force fluctuations. Throws InputError for a
  /// degenerate obstacle shape.
  explicit World(const Scenario& scenario, const WorldParams& params = {},
                 const RandomStream& people = RandomStream(0));
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Scenario& scenario() const { return scenario_; }
  /// Simulation time (s): step_index() * step_s.
  double time() const { return static_cast<double>(steps_) * scenario_.step_s; }
  long step_index() const { return steps_; }

  /// Robot position, read back from Box2D after each step.
  const Vec2& robot_position() const { return robot_p_; }
  /// Robot velocity as last commanded.
  const Vec2& robot_velocity() const { return robot_v_; }
  /// Velocity the robot body keeps over the next step.
  void set_robot_velocity(const Vec2& v);

  /// Advances one fixed step: triggers (at the current time and robot
  /// position and velocity), obstacle motion (social forces from the
  /// positions at the current time), the Box2D step, then collisions and
  /// clearance.
  void step();

  size_t obstacle_count() const { return scenario_.obstacles.size(); }
  const Obstacle& obstacle(int i) const { return scenario_.obstacles[static_cast<size_t>(i)]; }
  const std::vector<ObstacleState>& obstacle_states() const { return states_; }
  /// Displacement of obstacle i from where the scenario puts it.
  Vec2 obstacle_offset(int i) const;
  /// Signed distance from the robot's disc to obstacle i (negative when overlapping).
  double clearance_to(int i) const;
  /// Minimum clearance from the robot's disc to any obstacle (+inf without obstacles).
  double clearance() const { return clearance_; }
  /// The obstacle realising clearance(), or -1.
  int nearest_obstacle() const { return nearest_; }
  /// The collision found by the last step (or at construction), if any.
  const std::optional<WorldCollision>& collision() const { return collision_; }
  /// Trigger time of a sudden-start obstacle; NaN when it has not fired or the
  /// obstacle is not a sudden start.
  double trigger_time(int i) const;
  /// True when obstacle i is a sudden start that has not walked yet, or began
  /// walking less than `window_s` ago.
  bool was_standing(int i, double window_s) const;

  /// The first obstacle on the segment from -> to (the robot and `skip_obstacle` ignored).
  RayHit ray_cast(const Vec2& from, const Vec2& to, int skip_obstacle = -1) const;
  /// ray_cast(origin, origin + range * d) for each direction d of `fan`, in
  /// its order (one sort of the nearby fixtures into the fan's sectors
  /// instead of a walk of Box2D's tree per ray).
  std::vector<RayHit> cast_fan(const RayFan& fan, const Vec2& origin, double range) const;
  /// Every obstacle whose Box2D fixture the segment from -> to touches, in
  /// ascending index (candidates for exact 3-D tests; may include grazes).
  std::vector<int> ray_candidates(const Vec2& from, const Vec2& to) const;
  /// True when no obstacle other than `skip_obstacle` blocks the segment from -> to.
  bool line_of_sight(const Vec2& from, const Vec2& to, int skip_obstacle = -1) const;

 private:
  void add_obstacle_body(int index);
  void add_robot_body();
  void refresh_contacts();
  void update_after_step();
  void detect_collision();
  void update_clearance();

  Scenario scenario_;
  WorldParams params_;
  std::unique_ptr<b2World> b2_;
  std::unique_ptr<ContactListener> listener_;
  b2Body* robot_ = nullptr;
  std::vector<b2Body*> bodies_;                     // per obstacle
  std::vector<std::optional<BehaviourDriver>> drivers_;  // per obstacle; empty when stationary
  std::unique_ptr<Crowd> crowd_;                         // null without social-force people
  std::vector<ObstacleState> states_;
  long steps_ = 0;
  Vec2 robot_p_ = Vec2::Zero();
  Vec2 robot_v_ = Vec2::Zero();
  double clearance_ = 0.0;
  int nearest_ = -1;
  std::optional<WorldCollision> collision_;
};

}  // namespace ranav
