// The figures of the path-search experiment, drawn inside the figures module.
#pragma once
#include <string>

#include "pathbench/pathbench_run.hpp"

namespace ranav {

/// risk_static_5x5.png and risk_moving_2x2.png, and for the map `rep` of
/// `run` (none when -1) risk_map_gradient.png, paths_static.png and
/// paths_dynamic.png, into `dir`.
void write_pathbench_figures(const PathBenchRun& run, int rep, const std::string& dir);

}  // namespace ranav
