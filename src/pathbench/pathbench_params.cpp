#include "pathbench/pathbench_params.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace ranav {

void PathBenchParams::describe(ParamTable& t) {
  t.add("width", width, "map width (cells)", 8, 4096);
  t.add("height", height, "map height (cells)", 8, 4096);
  t.add("density", density, "fraction of all cells that are static obstacle cells", 0, 0.6);
  t.add("corner_margin", corner_margin, "distance of the start/goal squares from the map corners (cells)", 0, 1000);
  t.add("corner_size", corner_size, "side of the start (lower-left) and goal (upper-right) squares (cells)", 1, 1000);
  t.add("clear_radius", clear_radius, "Chebyshev radius kept free of obstacles around start and goal", 0, 100);
  t.add("movable_min", movable_min, "fewest movable high-risk blocks per map", 0, 20);
  t.add("movable_max", movable_max, "most movable high-risk blocks per map", 0, 20);
  t.add("block_size", block_size, "side of a movable block (cells)", 1, 20);
  t.add("corridor_t_lo", corridor_t_lo, "block centre: lowest fraction along the start-goal line", 0, 1);
  t.add("corridor_t_hi", corridor_t_hi, "block centre: highest fraction along the start-goal line", 0, 1);
  t.add("corridor_offset", corridor_offset, "block centre: largest offset normal to the start-goal line (cells)", 0, 100);
  t.add("block_gap", block_gap, "least Chebyshev gap between two movable blocks (cells)", 0, 100);
  t.add("placement_attempts", placement_attempts, "draws per block before it is dropped", 1, 10000);
  t.add("movable_class", movable_class, "semantic class of the movable blocks", {"person", "vehicle"});
  t.add("static_class", static_class, "semantic class of the static cells", {"building", "wall", "tree"});
  t.add("map_attempts", map_attempts, "redraws of an unsolvable map before giving up", 1, 100000);
  t.add("d_safe", d_safe, "trigger distance: agent cell centre to a block cell centre (cells)", 0, 1000);
  t.add("velocity_x", velocity_x, "x velocity of a triggered block (cells/step)", -10, 10);
  t.add("velocity_y", velocity_y, "y velocity of a triggered block (cells/step)", -10, 10);
  t.add("step_cap", step_cap, "steps before a dynamic episode is cut off", 1, 1000000);
}

void PathBenchParams::validate() const {
  if (movable_min > movable_max)
    throw InputError("pathbench: movable_min (" + std::to_string(movable_min) + ") exceeds movable_max (" +
                     std::to_string(movable_max) + ")");
  if (corridor_t_lo > corridor_t_hi)
    throw InputError("pathbench: corridor_t_lo exceeds corridor_t_hi");
  if (2 * (corner_margin + corner_size) > std::min(width, height))
    throw InputError("pathbench: the start and goal squares (corner_margin + corner_size = " +
                     std::to_string(corner_margin + corner_size) + ") do not fit twice in a " +
                     std::to_string(width) + " x " + std::to_string(height) + " map");
}

}  // namespace ranav
