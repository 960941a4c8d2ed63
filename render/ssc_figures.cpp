#include "render/ssc_figures.hpp"

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <utility>

#include "render/palette.hpp"

namespace ranav {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kWhite(255, 255, 255), kBlack(0, 0, 0);
/// Grey level of the ground layer in the occupancy view (the top layer is black).
constexpr double kGroundGrey = 210.0;

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.4) {
  cv::putText(img, s, at, kFont, scale, kBlack, 1, cv::LINE_AA);
}

/// Squares in `colour[y * nx + x]`, a frame with the grid's extent in metres
/// from the sensor, a cross at the sensor, the title and the legend rows.
cv::Mat draw_columns(const std::vector<cv::Scalar>& colour, const ssc::GridSpec& spec, const std::string& title,
                     const std::vector<std::pair<cv::Scalar, std::string>>& legend, const ColumnFigureStyle& st) {
  cv::Mat img(st.size(spec.nx, spec.ny), CV_8UC3, kWhite);
  const int m = st.margin_px, w = spec.nx * st.cell_px, h = spec.ny * st.cell_px;
  for (int y = 0; y < spec.ny; ++y)
    for (int x = 0; x < spec.nx; ++x)
      cv::rectangle(img, cv::Rect(m + x * st.cell_px, m + (spec.ny - 1 - y) * st.cell_px, st.cell_px, st.cell_px),
                    colour[static_cast<size_t>(y) * static_cast<size_t>(spec.nx) + static_cast<size_t>(x)], cv::FILLED);
  cv::rectangle(img, cv::Point(m, m), cv::Point(m + w, m + h), kBlack, 1);
  const cv::Point c(m + w / 2, m + h / 2);
  cv::drawMarker(img, c, kBlack, cv::MARKER_CROSS, 2 * st.cell_px, 2);
  char buf[32];
  for (int k = 0; k <= 2; ++k) {
    std::snprintf(buf, sizeof buf, "%g", (k - 1) * 0.5 * spec.nx * spec.voxel_m);
    text(img, buf, cv::Point(m + k * w / 2 - 10, m + h + 16));
    std::snprintf(buf, sizeof buf, "%g", (k - 1) * 0.5 * spec.ny * spec.voxel_m);
    text(img, buf, cv::Point(4, m + h - k * h / 2 + 4));
  }
  cv::putText(img, title, cv::Point(m, 25), kFont, 0.5, kBlack, 1, cv::LINE_AA);
  const int lx = m + w + 20;
  int ly = m + 10;
  for (const auto& [col, label] : legend) {
    cv::rectangle(img, cv::Point(lx, ly - 7), cv::Point(lx + 24, ly + 7), col, cv::FILLED);
    cv::rectangle(img, cv::Point(lx, ly - 7), cv::Point(lx + 24, ly + 7), kBlack, 1);
    text(img, label, cv::Point(lx + 32, ly + 5), 0.45);
    ly += 22;
  }
  cv::drawMarker(img, cv::Point(lx + 12, ly), kBlack, cv::MARKER_CROSS, 14, 2);
  text(img, "sensor", cv::Point(lx + 32, ly + 5), 0.45);
  text(img, "axes: m from the sensor", cv::Point(lx, ly + 30));
  return img;
}

void check_size(const std::vector<uint8_t>& grid, const ssc::GridSpec& spec, const char* what) {
  if (grid.size() != spec.voxel_count()) throw std::invalid_argument(std::string(what) + ": grid does not match its spec");
}

}  // namespace

std::vector<int> top_layers(const std::vector<uint8_t>& grid, const ssc::GridSpec& spec) {
  check_size(grid, spec, "top_layers");
  std::vector<int> top(static_cast<size_t>(spec.nx) * static_cast<size_t>(spec.ny), -1);
  for (int z = 0; z < spec.nz; ++z)
    for (int y = 0; y < spec.ny; ++y)
      for (int x = 0; x < spec.nx; ++x) {
        const uint8_t c = grid[spec.index(x, y, z)];
        if (c != ssc::Empty && c != ssc::kIgnore)
          top[static_cast<size_t>(y) * static_cast<size_t>(spec.nx) + static_cast<size_t>(x)] = z;
      }
  return top;
}

cv::Mat draw_semantic_top_view(const std::vector<uint8_t>& grid, const ssc::GridSpec& spec, const std::string& title,
                               const ColumnFigureStyle& style) {
  const std::vector<int> top = top_layers(grid, spec);
  std::vector<cv::Scalar> colour(top.size(), ssc_class_bgr(ssc::Empty));
  for (size_t i = 0; i < top.size(); ++i)
    if (top[i] >= 0) colour[i] = ssc_class_bgr(grid[static_cast<size_t>(top[i]) * top.size() + i]);
  std::vector<std::pair<cv::Scalar, std::string>> legend;
  for (int c = 0; c < ssc::kNumClasses; ++c)
    legend.emplace_back(ssc_class_bgr(static_cast<uint8_t>(c)), ssc::class_name(static_cast<uint8_t>(c)));
  return draw_columns(colour, spec, title, legend, style);
}

cv::Mat draw_occupancy_top_view(const std::vector<uint8_t>& occupancy, const ssc::GridSpec& spec,
                                const std::string& title, const ColumnFigureStyle& style) {
  const std::vector<int> top = top_layers(occupancy, spec);
  auto grey = [&](int z) {
    const double g = spec.nz > 1 ? kGroundGrey * (1.0 - static_cast<double>(z) / (spec.nz - 1)) : 0.0;
    return cv::Scalar(g, g, g);
  };
  std::vector<cv::Scalar> colour(top.size(), kWhite);
  for (size_t i = 0; i < top.size(); ++i)
    if (top[i] >= 0) colour[i] = grey(top[i]);
  std::vector<std::pair<cv::Scalar, std::string>> legend{{kWhite, "no point"}};
  char buf[64];
  for (int z = 0; z < spec.nz; ++z) {
    std::snprintf(buf, sizeof buf, "top at %.1f-%.1f m", spec.z_min + z * spec.voxel_m,
                  spec.z_min + (z + 1) * spec.voxel_m);
    legend.emplace_back(grey(z), buf);
  }
  return draw_columns(colour, spec, title, legend, style);
}

}  // namespace ranav
