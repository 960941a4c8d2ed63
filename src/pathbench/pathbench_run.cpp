#include "pathbench/pathbench_run.hpp"

#include "common/error.hpp"
#include "pathbench/baseline_step_planners.hpp"
#include "pathbench/rastar_step_planner.hpp"

namespace ranav {

std::unique_ptr<StepPlanner> make_step_planner(const std::string& name, const PathBenchConfig& config) {
  if (name == "astar") return std::make_unique<AStarStepPlanner>(config.astar);
  if (name == "dstar") return std::make_unique<DStarStepPlanner>(config.dstar);
  if (name == "rastar" || name == "rastar-integrated") {
    RAStarParams p = config.rastar;
    p.mode = name == "rastar" ? "paper" : "integrated";
    return std::make_unique<RAStarStepPlanner>(name, p, config.risk, config.bench);
  }
  throw InputError("pathbench: unknown planner '" + name + "'");
}

PathBenchRun run_pathbench(const PathBenchConfig& config, uint64_t seed, int maps) {
  config.validate();
  if (maps < 1) throw InputError("pathbench: --maps must be at least 1, got " + std::to_string(maps));
  PathBenchRun run;
  run.config = config;
  run.seed = seed;
  std::vector<std::unique_ptr<StepPlanner>> statics, dynamics;
  for (const auto& n : pathbench_static_planners()) statics.push_back(make_step_planner(n, config));
  for (const auto& n : pathbench_dynamic_planners()) dynamics.push_back(make_step_planner(n, config));
  run.records.reserve(maps);
  for (int i = 0; i < maps; ++i) {
    MapRecord rec;
    rec.index = static_cast<uint64_t>(i);
    rec.map = generate_path_map(config.bench, seed, rec.index);
    for (auto& p : statics) rec.statics.push_back(run_static(rec.map, *p));
    for (auto& p : dynamics) rec.dynamics.push_back(run_dynamic(rec.map, config.bench, *p));
    run.records.push_back(std::move(rec));
  }
  return run;
}

}  // namespace ranav
