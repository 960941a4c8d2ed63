#include "scenario/scenario.hpp"

#include <algorithm>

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
}

void SensorSpec::describe(ParamTable& t) {
  t.add("range", range, "maximum range (m)", 0.1, 200);
  t.add("fov_deg", fov_deg, "field of view (deg), centred on +x", 1, 360);
  t.add("resolution_deg", resolution_deg, "angle between rays (deg)", 0.01, 45);
  t.add("rate_hz", rate_hz, "scans per second", 0.1, 1000);
  t.add("range_noise", range_noise, "standard deviation of Gaussian range noise (m)", 0, 10);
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
