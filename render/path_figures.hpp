// Figures of the path-search experiment (paper Section V-A), drawn with
// OpenCV: risk heat maps, the risk gradient as arrows, and path comparisons on
// a grid map. Grid y points up (north), so image rows are flipped. Every
// function returns a BGR image; the caller writes it.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/grid.hpp"
#include "risk/risk_grid_map.hpp"

namespace ranav {

/// How a path is stroked.
enum class LineStyle { Solid, Dashed, Dotted };

/// One path of a comparison figure.
struct FigurePath {
  std::string label;
  std::vector<Cell> cells;
  cv::Scalar bgr;
  LineStyle style = LineStyle::Solid;
  int thickness = 2;
};

/// A movable block: where it stood, and (dynamic runs) where it ended.
struct FigureBlock {
  std::vector<Cell> home;
  std::vector<Cell> final_cells;  // empty when it never moved
};

/// Sizes of the grid figures.
struct GridFigureStyle {
  int cell_px = 14;      // pixels per map cell
  int margin_px = 40;    // around the map, for axes and the title
  int legend_px = 210;   // width of the legend column on the right
};

/// Heat map of `risk` over the world box [lo, hi] (bilinear risk_at per
/// pixel, with a colour bar), `width_px` pixels wide for the box. The colour
/// scale runs from 0 to `saturate` x the largest value shown (values above
/// saturate, so that a peaked field's shape further out stays visible). When
/// `arrow` is nonzero, a white arrow from the origin shows it (e.g. a velocity).
cv::Mat draw_risk_heatmap(const RiskGridMap& risk, const Vec2& lo, const Vec2& hi, int width_px,
                          const std::string& title, double saturate = 1.0, const Vec2& arrow = Vec2::Zero());

/// Heat map of a unit-cell map's risk with red arrows along -grad R (the
/// descent direction) every `arrow_every` cells, static cells outlined black
/// and movable blocks blue.
cv::Mat draw_risk_gradient_map(const RiskGridMap& risk, const Grid2D<uint8_t>& static_cells,
                               const std::vector<FigureBlock>& blocks, int arrow_every, const std::string& title,
                               const GridFigureStyle& style = {});

/// The map (static cells black, blocks blue at home and light blue where they
/// ended, with an arrow between), start green, goal red, the paths with their
/// styles, and a legend.
cv::Mat draw_path_comparison(const Grid2D<uint8_t>& static_cells, const std::vector<FigureBlock>& blocks,
                             Cell start, Cell goal, const std::vector<FigurePath>& paths, const std::string& title,
                             const GridFigureStyle& style = {});

}  // namespace ranav
