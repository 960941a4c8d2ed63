#include "render/render_params.hpp"

namespace ranav {

void RenderParams::describe(ParamTable& t) {
  t.add("trace_every_steps", trace_every_steps, "keep every n-th simulation step in a trace", 1, 1e6);
  t.add("px_per_m", px_per_m, "top-down scale (pixels per metre)", 1, 500);
  t.add("margin_px", margin_px, "top-down border for title and axes (px)", 0, 1000);
  t.add("legend_px", legend_px, "top-down legend width (px)", 0, 2000);
  t.add("show_risk", show_risk, "draw the risk heat map of the perceived objects");
  t.add("show_gradient", show_gradient, "draw -grad R arrows on the heat map");
  t.add("gradient_every_m", gradient_every_m, "spacing of the gradient arrows (m)", 0.05, 100);
  t.add("show_scan", show_scan, "draw the LiDAR hits of the latest scan");
  t.add("arrow_s", arrow_s, "velocity arrows show the displacement over this time (s)", 0, 100);
  t.add("width_3d", width_3d, "3-D image width (px)", 16, 8192);
  t.add("height_3d", height_3d, "3-D image height (px)", 16, 8192);
  t.add("chase_distance_m", chase_distance_m, "chase camera distance behind the robot (m)", 0.1, 1000);
  t.add("chase_height_m", chase_height_m, "chase camera height (m)", 0.1, 1000);
  t.add("fov_deg", fov_deg, "vertical field of view of the 3-D cameras (deg)", 5, 150);
  t.add("tube_radius_m", tube_radius_m, "radius of the 3-D trajectory tubes (m)", 0.001, 10);
  t.add("video_fps", video_fps, "video frame rate (1/s)", 1, 240);
  t.add("video_every_frames", video_every_frames, "video frame every n-th trace frame", 1, 1e6);
  t.add("video_3d_camera", video_3d_camera, "camera of the 3-D panel beside a video's top-down view",
        {"chase", "overview"});
  t.add("chart_width", chart_width, "chart width (px)", 100, 8192);
  t.add("chart_height", chart_height, "chart height (px)", 100, 8192);
}

}  // namespace ranav
