// The 3-D view of a trial, drawn with fixed-function OpenGL in an off-screen
// context (gl_context.hpp): a ground plane with a 1 m grid, buildings, walls,
// vehicles and unknown objects extruded to their heights, trees (trunk and
// crown), people (body and head), the robot at its altitude with a ground
// marker, and the paths as tubes at flight height. One directional light and
// an ambient term.
#pragma once
#include <opencv2/core.hpp>
#include <vector>

#include "render/gl_context.hpp"
#include "render/render_params.hpp"
#include "render/trial_trace.hpp"

namespace ranav {

/// Where the 3-D camera looks from.
enum class Camera3D {
  Overview,  // the whole scenario from above and behind the start, looking along the flight
  Chase      // behind and above the robot, looking along its heading
};

/// A 3-D picture of trace frame `frame` of the first trace (obstacles, robot,
/// its tracked trajectory); the executed path of every trace is drawn up to
/// the same time (at the first trace's last frame: whole), each in its planner
/// colour (a single trace: the executed-path colour). `ctx` must be params.width_3d x params.height_3d and is made current.
cv::Mat render_3d(GlContext& ctx, const std::vector<const TrialTrace*>& traces, size_t frame, Camera3D camera,
                  const RenderParams& params);

/// The same with a context made for this one picture.
cv::Mat render_3d(const std::vector<const TrialTrace*>& traces, size_t frame, Camera3D camera,
                  const RenderParams& params);

}  // namespace ranav
