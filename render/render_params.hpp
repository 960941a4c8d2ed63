// Every setting of the renderers (top-down, 3-D, video, charts), with its
// default in one place.
#pragma once
#include <string>

#include "common/params.hpp"

namespace ranav {

/// Settings of the trace recorder and of every image kind.
struct RenderParams {
  // Trace
  int trace_every_steps = 5;   // keep every n-th simulation step in a TrialTrace (first and last always)
  // Top-down
  double px_per_m = 30.0;      // image scale of the top-down view (pixels per metre)
  int margin_px = 50;          // border around the map for the title and the axes
  int legend_px = 230;         // width of the legend column
  bool show_risk = true;       // risk heat map of the perceived objects
  bool show_gradient = true;   // -grad R arrows on the heat map
  double gradient_every_m = 1.0;  // spacing of the gradient arrows (m)
  bool show_scan = true;       // LiDAR hits of the latest scan
  double arrow_s = 1.0;        // a velocity arrow shows where the object is after this long (s)
  // 3-D
  int width_3d = 960;          // 3-D image width (px)
  int height_3d = 600;         // 3-D image height (px)
  double chase_distance_m = 6.0;  // chase camera: distance behind the robot (m)
  double chase_height_m = 4.0;    // chase camera: height above the ground (m)
  double fov_deg = 50.0;          // vertical field of view of both cameras (deg)
  double tube_radius_m = 0.06;    // radius of the trajectory tubes (m)
  // Video
  double video_fps = 20.0;     // frame rate of the per-trial video (frames per second)
  int video_every_frames = 2;  // video frame every n-th trace frame
  std::string video_3d_camera = "chase";  // camera of the 3-D panel of a video: chase or overview
  // Charts
  int chart_width = 900;       // chart width (px)
  int chart_height = 520;      // chart height (px)
  void describe(ParamTable& t);
};

}  // namespace ranav
