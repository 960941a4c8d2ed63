#include "render/video.hpp"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "render/top_down.hpp"

namespace ranav {

std::vector<size_t> video_frames(const TrialTrace& trace, const RenderParams& params) {
  std::vector<size_t> out;
  const size_t every = static_cast<size_t>(std::max(1, params.video_every_frames));
  for (size_t i = 0; i < trace.frames.size(); i += every) out.push_back(i);
  if (!trace.frames.empty() && out.back() + 1 != trace.frames.size()) out.push_back(trace.frames.size() - 1);
  return out;
}

VideoResult write_top_down_video(const TrialTrace& trace, const std::string& stem, const RenderParams& params,
                                 bool force_png) {
  VideoResult res;
  const std::vector<size_t> frames = video_frames(trace, params);
  const cv::Size size = top_down_view(trace.scenario, params).size();
  cv::VideoWriter writer;
  if (!force_png) {
    res.path = stem + ".avi";
    writer.open(res.path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), params.video_fps, size, true);
  }
  if (writer.isOpened()) {
    for (size_t i : frames) {
      writer.write(render_top_down_frame(trace, i, params));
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
    if (!cv::imwrite(res.path + name, render_top_down_frame(trace, i, params)))
      throw std::runtime_error(res.path + name + ": cannot write the frame");
    ++res.frames;
  }
  return res;
}

}  // namespace ranav
