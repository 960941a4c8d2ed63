#include "search/astar.hpp"

#include <algorithm>
#include <cstdlib>

namespace ranav {

namespace {

// The length of s straight and d diagonal steps, in cells.
inline double octile_value(int64_t s, int64_t d) {
  return static_cast<double>(s) + kSqrt2 * static_cast<double>(d);
}

}  // namespace

GridPath AStarSearch::search(const Grid2D<uint8_t>& grid, Cell start, Cell goal, CellRule rule) {
  return search(GridGraph(grid, rule, params_.corner_cutting), start, goal);
}

GridPath AStarSearch::search(const GridGraph& graph, Cell start, Cell goal) {
  GridPath result;
  if (!graph.passable(start) || !graph.passable(goal)) return result;
  const Grid2D<uint8_t>& grid = graph.grid();
  nodes_.begin_search(grid.size());
  open_.clear();

  const double w = params_.heuristic_weight;
  const bool exact_f = w == 1.0;
  const uint32_t start_index = static_cast<uint32_t>(grid.index(start));
  const uint32_t goal_index = static_cast<uint32_t>(grid.index(goal));
  int index_offset[kGridMoveCount];
  grid_move_offsets(grid.width(), index_offset);
  // f from step counts (cells): h as the octile counts max - min straight, min diagonal.
  auto f_of = [&](const Steps& g, const Cell& c) {
    const int dx = std::abs(c.x - goal.x);
    const int dy = std::abs(c.y - goal.y);
    const int hd = std::min(dx, dy);
    const int hs = std::max(dx, dy) - hd;
    return exact_f ? octile_value(int64_t{g.straight} + hs, int64_t{g.diagonal} + hd)
                   : octile_value(g.straight, g.diagonal) + w * octile_value(hs, hd);
  };

  nodes_.reach(start_index, Steps{0, 0}, -1);
  open_.push(best_first_entry(f_of(Steps{0, 0}, start), 0.0, start_index));

  while (!open_.empty()) {
    const OpenEntry<uint64_t> top = open_.pop();
    auto& node = nodes_[top.index];
    const double g_node = octile_value(node.g.straight, node.g.diagonal);
    // Stale entry: the node was closed, or reached more cheaply after the
    // push (without re-queueing, the first entry stays the live one).
    if (node.closed || (params_.requeue && !carries_g(top, g_node))) continue;
    if (result.expansions >= params_.max_expansions) {
      result.status = SearchStatus::CapReached;
      return result;
    }
    node.closed = 1;
    ++result.expansions;

    if (top.index == goal_index) {
      result.status = SearchStatus::Found;
      result.cost = g_node * graph.resolution();
      result.cells = nodes_.path_to(goal_index, grid);
      return result;
    }

    const Cell c = grid.cell_of(top.index);
    const Steps g_here = node.g;
    for (int k = 0; k < kGridMoveCount; ++k) {
      if (!graph.can_move(c.x, c.y, k)) continue;
      const uint32_t ni = static_cast<uint32_t>(static_cast<int64_t>(top.index) + index_offset[k]);
      const Steps g_next{g_here.straight + (kGridMoves[k].diagonal ? 0 : 1),
                         g_here.diagonal + (kGridMoves[k].diagonal ? 1 : 0)};
      const double g = octile_value(g_next.straight, g_next.diagonal);
      if (nodes_.reached(ni)) {
        const auto& next = nodes_[ni];
        if (next.closed || g >= octile_value(next.g.straight, next.g.diagonal)) continue;
      }
      const bool open_already = nodes_.reached(ni);
      nodes_.reach(ni, g_next, static_cast<int32_t>(top.index));
      if (open_already && !params_.requeue) continue;
      const Cell nc{c.x + kGridMoves[k].dx, c.y + kGridMoves[k].dy};
      open_.push(best_first_entry(f_of(g_next, nc), g, ni));
    }
  }
  return result;
}

GridPath astar_search(const Grid2D<uint8_t>& grid, Cell start, Cell goal, CellRule rule,
                      const AStarParams& params) {
  AStarSearch search(params);
  return search.search(grid, start, goal, rule);
}

}  // namespace ranav
