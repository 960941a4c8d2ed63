// Top-down figures of semantic scene completion grids (`ranav perceive`):
// one square per X-Y column of the grid of ssc_grid.hpp, x to the right and
// y up (image rows flipped, as in every top-down figure), the sensor at the
// centre, a legend on the right. Every function returns a BGR image.
#pragma once
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "perception/ssc/ssc_grid.hpp"

namespace ranav {

/// Sizes of the column figures.
struct ColumnFigureStyle {
  int cell_px = 8;      // pixels per grid column
  int margin_px = 40;   // around the grid, for the title and the axis labels
  int legend_px = 190;  // width of the legend column on the right
  /// Image size for a grid of nx x ny columns.
  cv::Size size(int nx, int ny) const { return {2 * margin_px + nx * cell_px + legend_px, 2 * margin_px + ny * cell_px}; }
};

/// Per column (index y * nx + x), the layer of the highest voxel of `grid`
/// (layout of `spec`) that is neither Empty nor kIgnore; -1 when there is none.
std::vector<int> top_layers(const std::vector<uint8_t>& grid, const ssc::GridSpec& spec);

/// The semantic grid seen from above: each column in the colour
/// (ssc_class_bgr) of its highest non-empty voxel's class, with a legend of
/// every class.
cv::Mat draw_semantic_top_view(const std::vector<uint8_t>& grid, const ssc::GridSpec& spec, const std::string& title,
                               const ColumnFigureStyle& style = {});

/// A 0/1 occupancy grid (the network's input) seen from above: each column
/// shaded by its highest occupied layer, from light grey (the ground layer)
/// to black (the top layer), with a legend of the layers' heights.
cv::Mat draw_occupancy_top_view(const std::vector<uint8_t>& occupancy, const ssc::GridSpec& spec,
                                const std::string& title, const ColumnFigureStyle& style = {});

}  // namespace ranav
