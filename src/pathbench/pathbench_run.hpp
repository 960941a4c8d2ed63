// The path-search experiment over N maps: every map is generated from (seed,
// map index) alone, every planner runs the static and the dynamic environment
// on it, and the results are kept per map for the statistics and the figures.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pathbench/dynamic_episode.hpp"
#include "pathbench/path_map.hpp"
#include "pathbench/pathbench_config.hpp"
#include "pathbench/step_planner.hpp"

namespace ranav {

/// The planners of the static and the dynamic environment, in report order.
inline const std::vector<std::string>& pathbench_static_planners() {
  static const std::vector<std::string> names{"rastar", "rastar-integrated", "astar"};
  return names;
}
inline const std::vector<std::string>& pathbench_dynamic_planners() {
  static const std::vector<std::string> names{"rastar", "rastar-integrated", "astar", "dstar"};
  return names;
}

/// Makes a planner by report name ("rastar" is R-A* in paper mode,
/// "rastar-integrated" in integrated mode, whatever rastar.mode says).
std::unique_ptr<StepPlanner> make_step_planner(const std::string& name, const PathBenchConfig& config);

/// One map and every planner's outcome on it.
struct MapRecord {
  uint64_t index = 0;
  PathMap map;
  std::vector<EpisodeResult> statics;   // pathbench_static_planners() order
  std::vector<EpisodeResult> dynamics;  // pathbench_dynamic_planners() order
};

/// A whole run.
struct PathBenchRun {
  PathBenchConfig config;
  uint64_t seed = 1;
  std::vector<MapRecord> records;  // map index order
};

/// Runs maps 0 .. maps-1 of `seed` on `jobs` threads; the run is the same
/// for any thread count.
PathBenchRun run_pathbench(const PathBenchConfig& config, uint64_t seed, int maps, int jobs = 1);

}  // namespace ranav
