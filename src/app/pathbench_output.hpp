// The path-search experiment written to a folder: shared by `ranav pathbench`
// and `ranav reproduce`, so that both write the same files.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "pathbench/pathbench_config.hpp"
#include "pathbench/pathbench_report.hpp"
#include "pathbench/pathbench_run.hpp"

namespace ranav {

struct PathBenchOutput {
  PathBenchRun run;
  std::vector<PlannerSummary> rows;
  int representative = -1;  // index into run.records, -1 when no map qualifies
  double experiment_s = 0.0, files_s = 0.0;  // wall time, reported only
};

/// Runs the experiment and writes pathsearch.md, pathsearch.csv,
/// pathsearch_maps.csv and the figures into `out_dir`. The files depend on
/// the configuration, seed and map count only, never on `jobs`.
PathBenchOutput write_pathbench(const PathBenchConfig& config, uint64_t seed, int maps, int jobs,
                                const std::string& out_dir, const std::string& command);

}  // namespace ranav
