#include "suite/common_params.hpp"

namespace ranav {

void CommonSceneParams::describe(ParamTable& t) {
  t.add("length_min", length_min, "shortest start-goal distance L (m)", 4, 200);
  t.add("length_max", length_max, "longest start-goal distance L (m)", 4, 200);
  t.add("trials", trials, "trials.count of each scene, also the blind-flight measure's trials", 1, 1000);
  t.add("timeout_s", timeout_s, "trials.timeout_s of each scene (s)", 1, 1000);
  t.add("sensor_range", sensor_range, "LiDAR range (m)", 0.5, 100);
  t.add("line_clearance", line_clearance,
        "free distance beyond the robot radius along the start-goal segment at t = 0 (m)", 0, 10);
  t.add("speed_min", speed_min, "slowest walking speed of a starter per trial (m/s)", 0.1, 5);
  t.add("speed_max", speed_max, "fastest walking speed of a starter per trial (m/s)", 0.1, 5);
  t.add("start_delay_max", start_delay_max, "largest delay of a starter after its trigger (s)", 0, 10);
  t.add("position_jitter", position_jitter, "per-trial position jitter of a starter in x and y (m)", 0, 2);
  t.add("trigger_jitter", trigger_jitter, "per-trial trigger distance: nominal +- this (m)", 0, 5);
}

}  // namespace ranav
