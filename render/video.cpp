#include "render/video.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <opencv2/videoio.hpp>

#include "render/gl_context.hpp"
#include "render/png.hpp"
#include "render/scene3d.hpp"
#include "render/top_down.hpp"

namespace ranav {

std::vector<size_t> video_frames(const TrialTrace& trace, const RenderParams& params) {
  std::vector<size_t> out;
  const size_t every = static_cast<size_t>(std::max(1, params.video_every_frames));
  for (size_t i = 0; i < trace.frames.size(); i += every) out.push_back(i);
  if (!trace.frames.empty() && out.back() + 1 != trace.frames.size()) out.push_back(trace.frames.size() - 1);
  return out;
}

cv::Size video_3d_panel_size(const TrialTrace& trace, const RenderParams& params) {
  const int h = top_down_view(trace.scenario, params).size().height;
  const int w = static_cast<int>(std::lround(0.5 * h * params.width_3d / params.height_3d)) * 2;
  return {std::max(2, w), h};
}

cv::Size video_frame_size(const TrialTrace& trace, const RenderParams& params, VideoLayout layout) {
  const cv::Size top = top_down_view(trace.scenario, params).size();
  if (layout == VideoLayout::TopDown) return top;
  return {top.width + video_3d_panel_size(trace, params).width, top.height};
}

VideoResult write_trial_video(const TrialTrace& trace, const std::string& stem, const RenderParams& params,
                              VideoLayout layout, bool force_png) {
  VideoResult res;
  res.frame_size = video_frame_size(trace, params, layout);
  // One GL context for every frame: making one costs more than drawing a frame.
  std::unique_ptr<GlContext> gl;
  const Camera3D camera = params.video_3d_camera == "overview" ? Camera3D::Overview : Camera3D::Chase;
  if (layout == VideoLayout::TopDownAnd3D) {
    const cv::Size panel = video_3d_panel_size(trace, params);
    gl = make_offscreen_gl_context(panel.width, panel.height);
  }
  auto frame_image = [&](size_t i) {
    cv::Mat top = render_top_down_frame(trace, i, params);
    if (!gl) return top;
    cv::Mat both;
    cv::hconcat(top, render_3d(*gl, {&trace}, i, camera, params), both);
    return both;
  };
  const std::vector<size_t> frames = video_frames(trace, params);
  cv::VideoWriter writer;
  if (!force_png) {
    res.path = stem + ".avi";
    writer.open(res.path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), params.video_fps, res.frame_size, true);
  }
  if (writer.isOpened()) {
    for (size_t i : frames) {
      writer.write(frame_image(i));
      ++res.frames;
    }
    writer.release();
    return res;
  }
  res.png_sequence = true;
  res.path = stem + "_frames";
  std::filesystem::create_directories(res.path);
  for (size_t i : frames) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%05d.png", res.frames);
    write_png(res.path + name, frame_image(i));
    ++res.frames;
  }
  return res;
}

VideoResult write_top_down_video(const TrialTrace& trace, const std::string& stem, const RenderParams& params,
                                 bool force_png) {
  return write_trial_video(trace, stem, params, VideoLayout::TopDown, force_png);
}

}  // namespace ranav
