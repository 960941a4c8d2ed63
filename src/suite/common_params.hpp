// The settings every family of the suite shares (docs/suite.md, "Common to
// every family"): the flight length, the trials of a scene, the sensor, the
// per-trial draws of a starter and the clearance of the straight line.
#pragma once
#include "common/params.hpp"

namespace ranav {

struct CommonSceneParams {
  double length_min = 12.0;       // m, start-goal distance L drawn per scene
  double length_max = 16.0;
  int trials = 10;                // trials.count of a scene (and of its blind-flight measure)
  double timeout_s = 30.0;        // trials.timeout_s
  double sensor_range = 5.0;      // m, the paper scenes' LiDAR range
  double line_clearance = 0.5;    // m beyond the robot radius kept free along the start-goal segment
  double speed_min = 1.0;         // m/s, a starter's walking speed per trial
  double speed_max = 1.6;
  double start_delay_max = 0.3;   // s, a starter's delay after its trigger per trial, U[0, max]
  double position_jitter = 0.1;   // m, a starter's position per trial, U[-j, j] in x and in y
  double trigger_jitter = 0.5;    // m, a starter's trigger distance per trial, nominal +- this
  void describe(ParamTable& t);
};

}  // namespace ranav
