// The scenario model: what a world is, immutable during a trial (the MuJoCo
// "model"). A scenario file may carry a `randomize` block; draw_trial() turns
// it into the concrete scenario of one trial. The format is documented in
// docs/scenario-format.md, docs/pedestrians.md (social force, headings,
// groups) and scenarios/schema.json.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/params.hpp"
#include "common/semantic_types.hpp"
#include "scenario/social_force_params.hpp"

namespace ranav {

/// Shape of an obstacle's footprint in the x-y plane.
struct Shape {
  enum class Kind { Box, Circle, Polygon };
  Kind kind = Kind::Circle;
  Vec2 center = Vec2::Zero();       // box and circle: centre; polygon: centroid of its vertices
  Vec2 half_extent = Vec2::Zero();  // box: half length along its own x and y
  double yaw = 0.0;                 // box: rotation (rad), from JSON `yaw_deg`
  double radius = 0.0;              // circle
  std::vector<Vec2> vertices;       // polygon, world frame, counter-clockwise, convex
};

/// What makes a sudden-start obstacle start. Any one trigger firing starts it.
struct Trigger {
  enum class Kind { Distance, Time, LineOfSight };
  Kind kind = Kind::Distance;
  double distance = 0.0;  // Distance: robot within this many metres of the obstacle's centre
  double time = 0.0;      // Time: simulation time >= this (s)
  double max_range = 1e9; // LineOfSight: only when the robot is also within this range (m)
};

/// How an obstacle moves once it moves.
struct Motion {
  /// Script: exactly along the path at `speed`. SocialForce: driven toward the
  /// next waypoint (or along the heading) at the desired speed `speed`,
  /// repelled by people, obstacles and (with avoid_robot) the robot.
  enum class Model { Script, SocialForce } model = Model::Script;
  std::vector<Vec2> waypoints;  // visited in order from the start position; empty = use heading
  /// How the heading is decided when there are no waypoints: Fixed is `heading`
  /// itself; TowardRobot and Intercept are decided at the start (t = 0 or the
  /// trigger), and `heading` is then added to the decided direction (jitter).
  enum class HeadingMode { Fixed, TowardRobot, Intercept } heading_mode = HeadingMode::Fixed;
  double heading = 0.0;         // rad, used when waypoints is empty
  double speed = 0.0;           // m/s (the desired speed of a social-force person)
  enum class End { Stop, Loop } end = End::Stop;  // at the last waypoint (loop returns to the first)
  double start_delay = 0.0;     // s between the start (t = 0 or the trigger) and walking
  SocialForceParams social;     // SocialForce: the scenario's block with the obstacle's overrides
};

/// Behaviour of an obstacle over a trial.
struct Behaviour {
  enum class Kind { Stationary, Dynamic, SuddenStart };
  Kind kind = Kind::Stationary;
  Motion motion;                  // Dynamic and SuddenStart
  std::vector<Trigger> triggers;  // SuddenStart only, at least one
};

/// One obstacle. Static classes (building, wall, tree) are always Stationary.
struct Obstacle {
  std::string id;  // unique within the scenario
  SemanticClass cls = SemanticClass::Unknown;
  Shape shape;
  double height = 1.0;  // m, extruded from the ground (kept for 3-D sensing and rendering)
  Behaviour behaviour;
};

/// The `quadrotor` reaction preset (docs/reaction.md, with the sources of
/// each value): the default of every scenario.
namespace quadrotor_reaction {
inline constexpr double kSensorLatencyS = 0.06;    // half a 10 Hz sweep, driver and mapping
inline constexpr double kPlanningLatencyS = 0.02;  // one trajectory-server tick and transport
inline constexpr double kActuationTauS = 0.15;     // the attitude loop's time constant
inline constexpr double kJerkMax = 37.7;           // g times the roll and pitch rate limit
}  // namespace quadrotor_reaction

/// The robot and its limits (point mass in the plane at a fixed altitude),
/// and how fast it reacts (docs/reaction.md): the latency between a planning
/// call and the flight of its trajectory, the lag of the achieved behind the
/// commanded acceleration, and an optional disturbance that the tracking
/// controller must reject. `reaction` names a preset of these fields and of
/// SensorSpec::latency_s (reaction_presets()); fields written in the file
/// override it.
struct RobotSpec {
  Vec2 start = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  double radius = 0.2;    // m, collision radius
  double v_max = 2.0;     // m/s
  double a_max = 3.0;     // m/s^2
  double altitude = 1.0;  // m, flight height
  std::string reaction = "quadrotor";  // preset: ideal | quadrotor
  // s from a planning call until its trajectory is flown
  double planning_latency_s = quadrotor_reaction::kPlanningLatencyS;
  // s, time constant of the first-order lag (0: none)
  double actuation_tau_s = quadrotor_reaction::kActuationTauS;
  // m/s^3, limit on the achieved acceleration's rate (0: none)
  double jerk_max = quadrotor_reaction::kJerkMax;
  double tracking_noise = 0.0;      // m/s^2, standard deviation of the disturbance acceleration (0: none)
  double tracking_noise_tau_s = 0.5;  // s, correlation time of that disturbance
  void describe(ParamTable& t);
};

/// The 2-D LiDAR on the robot. Angles are in the world frame (the robot does
/// not yaw); the scan starts at -fov/2 and has round(fov / resolution) rays
/// (one more when the field of view is less than 360 degrees).
struct SensorSpec {
  double range = 10.0;          // m
  double fov_deg = 360.0;       // deg
  double resolution_deg = 0.5;  // deg between rays
  double rate_hz = 10.0;        // scans per second
  double range_noise = 0.0;     // m, standard deviation of Gaussian range noise
  // s from the capture of a scan until the planner receives it
  double latency_s = quadrotor_reaction::kSensorLatencyS;
  // A beam stops at the first obstacle. false: it also reports every
  // obstacle behind (Scan::hidden), as the released EGO-Planner simulator's
  // cloud, which sees through walls.
  bool occlusion = true;
  void describe(ParamTable& t);
};

/// A named set of the reaction fields of RobotSpec and SensorSpec.
struct ReactionPreset {
  std::string name;
  double sensor_latency_s = 0.0;
  double planning_latency_s = 0.0;
  double actuation_tau_s = 0.0;
  double jerk_max = 0.0;
  double tracking_noise = 0.0;
};

/// The presets, `ideal` (all zero: scans reach the planner the step they are
/// taken, a trajectory is flown the step it is made, the achieved
/// acceleration is the commanded one) first. Their values and sources are
/// in docs/reaction.md.
const std::vector<ReactionPreset>& reaction_presets();

/// Sets robot.reaction to `name` and the fields of that preset; throws
/// InputError for an unknown name.
void apply_reaction_preset(const std::string& name, RobotSpec& robot, SensorSpec& sensor);

/// Trial settings of a scenario.
struct TrialSpec {
  int count = 10;               // default number of trials of `ranav run`
  double timeout_s = 60.0;      // simulated seconds before a trial is a timeout
  double goal_tolerance = 0.3;  // m, success radius around the goal
  /// Per-trial step cap: a trial still flying after this many steps ends as
  /// `error` (the harness stopped it early; its result is unknown), so that a
  /// file asking for timeout_s / step_s = 10^9 steps cannot run for days.
  int max_steps = 1000000;
  /// Lateral speed (m/s, across the start-goal line) inside which the
  /// record's lateral reversals see no direction: a reversal is a change of
  /// sign between speeds outside it. 5 % of the paper scenes' v_max, so
  /// that the tracking controller's settling is not counted as a slalom.
  double lateral_dead_band = 0.1;
  void describe(ParamTable& t);
};

/// One `randomize` entry: a named field of one obstacle drawn per trial.
struct Randomization {
  std::string obstacle;  // obstacle id
  /// trigger_distance | trigger_time | speed | heading_deg (absolute) |
  /// heading_jitter_deg (added) | start_delay | position_jitter (added to x and y,
  /// drawn independently)
  std::string field;
  enum class Dist { Uniform, Normal, Choice } dist = Dist::Uniform;
  double a = 0.0, b = 0.0;      // uniform [a, b); normal mean a, sd b
  std::vector<double> choices;  // choice
};

/// A named set of sudden-start obstacles of which exactly `starts` start in a
/// trial (drawn per trial); the others stand still for the whole trial.
struct Group {
  std::string id;
  std::vector<std::string> members;  // obstacle ids
  int starts = 1;
  /// The members drawn to start in this trial, in member order (empty in the
  /// scenario as read; filled by draw_trial).
  std::vector<std::string> starters;
};

/// The group obstacle `id` belongs to, or null.
const Group* group_of(const std::vector<Group>& groups, const std::string& id);
/// True when `id` is one of the drawn starters of `g`.
bool is_starter(const Group& g, const std::string& id);

/// A whole scenario.
struct Scenario {
  int version = 1;
  std::string name;     // defaults to the file stem
  std::string description;
  Vec2 bounds_min = Vec2(-50, -50), bounds_max = Vec2(50, 50);  // robot leaving them = collision with "bounds"
  double step_s = 0.01;  // fixed simulation step
  RobotSpec robot;
  SensorSpec sensor;
  TrialSpec trials;
  std::vector<Obstacle> obstacles;
  std::vector<Randomization> randomize;
  std::vector<Group> groups;
  SocialForceParams social_force;  // the top-level block: defaults of every social-force person
  nlohmann::json planner = nlohmann::json::object();  // planner.<name>.<key> overrides
  /// How `ranav generate` made the scene (docs/suite.md), as written; null in
  /// hand-made scenes. Read by reports, never by the simulation.
  nlohmann::json generator;
  nlohmann::json source;  // the resolved JSON document (after --set), for provenance
};

}  // namespace ranav
