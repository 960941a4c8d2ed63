// The per-trial video: the top-down view, optionally with the 3-D view of the
// same moment beside it (params.video_3d_camera). Motion-JPEG in AVI through
// OpenCV's VideoWriter (a codec Debian's OpenCV always has); when the writer
// cannot be opened, a numbered sequence of PNG frames instead.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "render/render_params.hpp"
#include "render/trial_trace.hpp"

namespace ranav {

/// What a video frame shows.
enum class VideoLayout {
  TopDown,         // the top-down view
  TopDownAnd3D     // the top-down view, and the 3-D view to its right at the same height
};

/// What write_trial_video wrote.
struct VideoResult {
  std::string path;        // the .avi, or the folder of PNG frames
  int frames = 0;
  bool png_sequence = false;  // true when the AVI writer could not be opened
  cv::Size frame_size;
};

/// The trace frames a video shows: every params.video_every_frames-th and the last.
std::vector<size_t> video_frames(const TrialTrace& trace, const RenderParams& params);

/// The size of the 3-D panel beside the top-down view: the top-down height,
/// params.width_3d : params.height_3d wide (an even width, as MJPG encoders like).
cv::Size video_3d_panel_size(const TrialTrace& trace, const RenderParams& params);

/// The size of every frame of a video of `layout`.
cv::Size video_frame_size(const TrialTrace& trace, const RenderParams& params, VideoLayout layout);

/// Writes `stem`.avi (MJPG, params.video_fps), or `stem`_frames/frame_NNNNN.png
/// when `force_png` is set or the AVI writer does not open. Throws
/// std::runtime_error when neither can be written.
VideoResult write_trial_video(const TrialTrace& trace, const std::string& stem, const RenderParams& params,
                              VideoLayout layout, bool force_png = false);

/// write_trial_video of the top-down view alone.
VideoResult write_top_down_video(const TrialTrace& trace, const std::string& stem, const RenderParams& params,
                                 bool force_png = false);

}  // namespace ranav
