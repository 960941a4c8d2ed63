#include "scenario/scenario.hpp"

#include <algorithm>
#include "common/error.hpp"

namespace ranav {

const Group* group_of(const std::vector<Group>& groups, const std::string& id) {
  for (const Group& g : groups)
    if (std::find(g.members.begin(), g.members.end(), id) != g.members.end()) return &g;
  return nullptr;
}

bool is_starter(const Group& g, const std::string& id) {
  return std::find(g.starters.begin(), g.starters.end(), id) != g.starters.end();
}

// The ranges below are also in scenarios/schema.json; a test keeps them equal.

void RobotSpec::describe(ParamTable& t) {
  t.add("radius", radius, "collision radius (m)", 0.01, 10);
  t.add("v_max", v_max, "speed limit (m/s)", 0.01, 50);
  t.add("a_max", a_max, "acceleration limit (m/s^2)", 0.01, 100);
  t.add("altitude", altitude, "flight height (m)", 0, 1000);
  std::vector<std::string> names;
  for (const ReactionPreset& p : reaction_presets()) names.push_back(p.name);
  t.add("reaction", reaction,
        "preset of the reaction fields (sensor.latency_s and the five below); fields given override it", names);
  t.add("planning_latency_s", planning_latency_s,
        "time from a planning call until its trajectory is flown; the previous one is flown meanwhile (s)", 0, 10);
  t.add("actuation_tau_s", actuation_tau_s,
        "time constant of the first-order lag of the achieved behind the commanded acceleration (s); 0: none", 0, 10);
  t.add("jerk_max", jerk_max, "limit on the rate of change of the achieved acceleration (m/s^3); 0: none", 0, 1e6);
  t.add("tracking_noise", tracking_noise,
        "standard deviation of a disturbance acceleration the controller must reject (m/s^2); 0: none", 0, 100);
  t.add("tracking_noise_tau_s", tracking_noise_tau_s, "correlation time of that disturbance (s)", 0.001, 1000);
}

void SensorSpec::describe(ParamTable& t) {
  t.add("range", range, "maximum range (m)", 0.1, 200);
  t.add("fov_deg", fov_deg, "field of view (deg), centred on +x", 1, 360);
  t.add("resolution_deg", resolution_deg, "angle between rays (deg)", 0.01, 45);
  t.add("rate_hz", rate_hz, "scans per second", 0.1, 1000);
  t.add("range_noise", range_noise, "standard deviation of Gaussian range noise (m)", 0, 10);
  t.add("latency_s", latency_s,
        "time from the capture of a scan until the planner receives it; its time stays the capture time (s)", 0, 10);
  t.add("occlusion", occlusion,
        "a beam stops at the first obstacle; false: the obstacles behind it are reported too, to the local map "
        "only (the released EGO simulator sees through walls)");
}

const std::vector<ReactionPreset>& reaction_presets() {
  // quadrotor: a small quadrotor with a 10 Hz LiDAR (docs/reaction.md):
  // half a sweep plus driver and mapping, one trajectory-server tick plus
  // transport, the attitude loop's time constant, g times the body-rate limit.
  static const std::vector<ReactionPreset> presets = {
      {"ideal", 0.0, 0.0, 0.0, 0.0, 0.0},
      {"quadrotor", quadrotor_reaction::kSensorLatencyS, quadrotor_reaction::kPlanningLatencyS,
       quadrotor_reaction::kActuationTauS, quadrotor_reaction::kJerkMax, 0.0},
  };
  return presets;
}

void apply_reaction_preset(const std::string& name, RobotSpec& robot, SensorSpec& sensor) {
  for (const ReactionPreset& p : reaction_presets()) {
    if (p.name != name) continue;
    robot.reaction = p.name;
    sensor.latency_s = p.sensor_latency_s;
    robot.planning_latency_s = p.planning_latency_s;
    robot.actuation_tau_s = p.actuation_tau_s;
    robot.jerk_max = p.jerk_max;
    robot.tracking_noise = p.tracking_noise;
    return;
  }
  throw InputError("unknown reaction preset '" + name + "'");
}

void TrialSpec::describe(ParamTable& t) {
  t.add("count", count, "default number of trials of `ranav run`", 1, 100000);
  t.add("timeout_s", timeout_s, "simulated seconds before a trial is a timeout", 0.1, 100000);
  t.add("goal_tolerance", goal_tolerance, "success radius around the goal (m)", 0.01, 100);
  t.add("max_steps", max_steps, "steps after which a trial still flying ends as an error", 1, 100000000);
  t.add("lateral_dead_band", lateral_dead_band,
        "lateral speed (m/s) below which the record's lateral_reversals_per_10m sees no direction", 0, 100);
}

}  // namespace ranav
