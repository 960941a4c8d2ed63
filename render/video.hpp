// The per-trial video of the top-down view: Motion-JPEG in AVI through
// OpenCV's VideoWriter (a codec Debian's OpenCV always has); when the writer
// cannot be opened, a numbered sequence of PNG frames instead.
#pragma once
#include <string>
#include <vector>

#include "render/render_params.hpp"
#include "render/trial_trace.hpp"

namespace ranav {

/// What write_top_down_video wrote.
struct VideoResult {
  std::string path;        // the .avi, or the folder of PNG frames
  int frames = 0;
  bool png_sequence = false;  // true when the AVI writer could not be opened
};

/// The trace frames a video shows: every params.video_every_frames-th and the last.
std::vector<size_t> video_frames(const TrialTrace& trace, const RenderParams& params);

/// Writes `stem`.avi (MJPG, params.video_fps), or `stem`_frames/frame_NNNNN.png
/// when `force_png` is set or the AVI writer does not open. Throws
/// std::runtime_error when neither can be written.
VideoResult write_top_down_video(const TrialTrace& trace, const std::string& stem, const RenderParams& params,
                                 bool force_png = false);

}  // namespace ranav
