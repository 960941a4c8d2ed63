// Top-down figures of SSC grids, checked by content: the image size follows
// the grid and the style, and a column shows the class of its highest voxel.
#include <catch2/catch.hpp>

#include "render/palette.hpp"
#include "render/ssc_figures.hpp"

using namespace ranav;

namespace {
/// Not square, so that a swap of x and y shows.
ssc::GridSpec wide_grid() {
  ssc::GridSpec g;
  g.ny = 8;
  g.nx = 2 * g.ny;
  return g;
}
cv::Vec3b bgr(const cv::Scalar& s) {
  return {static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2])};
}
/// The centre pixel of column (x, y).
cv::Vec3b column_pixel(const cv::Mat& img, const ssc::GridSpec& g, const ColumnFigureStyle& st, int x, int y) {
  return img.at<cv::Vec3b>(st.margin_px + (g.ny - 1 - y) * st.cell_px + st.cell_px / 2,
                           st.margin_px + x * st.cell_px + st.cell_px / 2);
}
}  // namespace

TEST_CASE("a column's highest non-empty voxel decides its colour from above", "[render][ssc]") {
  const ssc::GridSpec g = wide_grid();
  std::vector<uint8_t> grid(g.voxel_count(), ssc::Empty);
  grid[g.index(2, 1, 0)] = ssc::Ground;
  grid[g.index(2, 1, 3)] = ssc::Person;
  grid[g.index(2, 1, 6)] = ssc::kIgnore;  // ignore is not content
  grid[g.index(12, 6, 0)] = ssc::Ground;
  const std::vector<int> top = top_layers(grid, g);
  REQUIRE(top.size() == 16u * 8u);
  CHECK(top[1 * 16 + 2] == 3);
  CHECK(top[6 * 16 + 12] == 0);
  CHECK(top[0] == -1);

  const ColumnFigureStyle st;
  const cv::Mat img = draw_semantic_top_view(grid, g, "test", st);
  CHECK(img.size() == st.size(16, 8));
  CHECK(img.cols == 2 * st.margin_px + 16 * st.cell_px + st.legend_px);
  CHECK(column_pixel(img, g, st, 2, 1) == bgr(ssc_class_bgr(ssc::Person)));
  CHECK(column_pixel(img, g, st, 12, 6) == bgr(ssc_class_bgr(ssc::Ground)));
  CHECK(column_pixel(img, g, st, 0, 0) == bgr(ssc_class_bgr(ssc::Empty)));
}

TEST_CASE("the occupancy view darkens with the highest occupied layer", "[render][ssc]") {
  const ssc::GridSpec g = wide_grid();
  std::vector<uint8_t> occ(g.voxel_count(), 0);
  occ[g.index(3, 3, 0)] = 1;
  occ[g.index(4, 3, 7)] = 1;
  const ColumnFigureStyle st;
  const cv::Mat img = draw_occupancy_top_view(occ, g, "test", st);
  CHECK(img.size() == st.size(16, 8));
  const cv::Vec3b ground = column_pixel(img, g, st, 3, 3), top = column_pixel(img, g, st, 4, 3),
                  none = column_pixel(img, g, st, 0, 0);
  CHECK(none == cv::Vec3b(255, 255, 255));
  CHECK(ground[0] < 255);
  CHECK(top == cv::Vec3b(0, 0, 0));
}
