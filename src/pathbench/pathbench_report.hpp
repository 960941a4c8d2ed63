// Statistics and result files of the path-search experiment: one summary row
// per environment x planner, per-map records, and the Markdown report with the
// paper's numbers beside ours. Everything here is a function of the run only
// (no timings), so the same seed gives byte-identical files.
#pragma once
#include <string>
#include <vector>

#include "pathbench/pathbench_run.hpp"
#include "pathbench/sample_stats.hpp"

namespace ranav {

/// One environment x planner row.
struct PlannerSummary {
  std::string env;      // "static" | "dynamic"
  std::string planner;  // "rastar" | "rastar-integrated" | "astar" | "dstar"
  int maps = 0;
  int reached = 0;             // static: path found; dynamic: goal reached within the step cap
  SampleStats length;          // over reached maps
  SampleStats min_dist;        // over all maps with a finite distance
  int collided = 0;            // maps with at least one collision
  double collision_rate = 0.0; // collided / maps
  SampleStats length_ratio;    // per map, this / astar, over maps both reached
  SampleStats min_dist_ratio;  // per map, this / astar, over maps where astar's distance > 0
  double min_dist_ratio_of_means = 0.0;  // min_dist.mean / astar's min_dist.mean
  double steps_mean = 0.0;     // dynamic: steps per episode
  double waits_mean = 0.0;     // dynamic: steps without a path
  double expansions_mean = 0.0;
};

/// Rows in report order: static planners, then dynamic planners.
std::vector<PlannerSummary> summarize(const PathBenchRun& run);

/// Index (into run.records) of the representative map: among maps where every
/// static and dynamic run reached the goal and every dynamic run triggered a
/// block, the one whose static R-A*/A* length ratio is closest to the median
/// of those ratios (ties: lowest index); -1 when no map qualifies.
int representative_map(const PathBenchRun& run);

/// pathsearch.csv: one row per summary.
std::string summary_csv(const std::vector<PlannerSummary>& rows);
/// pathsearch_maps.csv: one row per map x environment x planner.
std::string maps_csv(const PathBenchRun& run);
/// pathsearch.md: the paper's table beside ours, the statistics, the setup.
std::string report_markdown(PathBenchRun& run, const std::vector<PlannerSummary>& rows, int representative,
                            const std::string& command_line);

}  // namespace ranav
