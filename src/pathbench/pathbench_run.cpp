#include "pathbench/pathbench_run.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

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

PathBenchRun run_pathbench(const PathBenchConfig& config, uint64_t seed, int maps, int jobs) {
  config.validate();
  if (maps < 1) throw InputError("pathbench: --maps must be at least 1, got " + std::to_string(maps));
  if (jobs < 1) throw InputError("pathbench: --jobs must be at least 1, got " + std::to_string(jobs));
  PathBenchRun run;
  run.config = config;
  run.seed = seed;
  run.records.resize(static_cast<size_t>(maps));
  // Maps are claimed from a shared counter but each record depends on (seed,
  // map index) only and goes to its own slot, so any thread count gives the
  // same run. Every worker has its own planners: they keep search state.
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    try {
      std::vector<std::unique_ptr<StepPlanner>> statics, dynamics;
      for (const auto& n : pathbench_static_planners()) statics.push_back(make_step_planner(n, config));
      for (const auto& n : pathbench_dynamic_planners()) dynamics.push_back(make_step_planner(n, config));
      for (int i = next++; i < maps; i = next++) {
        MapRecord& rec = run.records[static_cast<size_t>(i)];
        rec.index = static_cast<uint64_t>(i);
        rec.map = generate_path_map(config.bench, seed, rec.index);
        for (auto& p : statics) rec.statics.push_back(run_static(rec.map, *p));
        for (auto& p : dynamics) rec.dynamics.push_back(run_dynamic(rec.map, config.bench, *p));
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = maps;
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < std::min(jobs, maps); ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return run;
}

}  // namespace ranav
