// The top-down view of a trial (OpenCV, BGR images): obstacles coloured by
// class, people and vehicles marked by the paper's type (Type III ringed),
// true and perceived velocity arrows, LiDAR hits, the risk heat map of the
// perceived objects with -grad R arrows, the tracked trajectory, the executed
// path, the collision point, a scale bar, a legend and a title. World y points
// up, so image rows are flipped.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "render/render_params.hpp"
#include "render/trial_trace.hpp"

namespace ranav {

/// The mapping from world metres to image pixels of a top-down figure.
struct TopDownView {
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();  // world box shown
  double px_per_m = 30.0;
  int margin_px = 50, legend_px = 230;
  /// Pixel of a world point.
  cv::Point to_px(const Vec2& p) const;
  /// Sub-pixel position of a world point (x right, y down).
  cv::Point2d to_px_d(const Vec2& p) const;
  /// Image size.
  cv::Size size() const;
};

/// The view of a scenario's bounds at the params' scale.
TopDownView top_down_view(const Scenario& scenario, const RenderParams& params);

/// The trial at trace frame `frame`: obstacles where they were then, the
/// latest scan and perception, the trajectory being tracked, the path so far.
cv::Mat render_top_down_frame(const TrialTrace& trace, size_t frame, const RenderParams& params);

/// The whole trial: the full executed path, every tracked trajectory (earlier
/// ones faint), obstacle tracks, obstacles where they ended, the collision point.
cv::Mat render_top_down_trial(const TrialTrace& trace, const RenderParams& params);

/// Several planners on the same trial of the same scenario in one figure (the
/// paper's trajectory comparisons): obstacles at their start, each planner's
/// path and obstacle tracks in its own colour, collisions marked.
cv::Mat render_top_down_comparison(const std::vector<const TrialTrace*>& traces, const RenderParams& params);

/// "scenario | planner | trial N | outcome" for titles and file names.
std::string trace_title(const TrialTrace& trace);

}  // namespace ranav
