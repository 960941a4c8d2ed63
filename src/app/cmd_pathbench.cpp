// `ranav pathbench [--maps N] [--seed S] [--out DIR] [--set section.key=value]...`:
// the path-search experiment of the paper's Section V-A over N random maps,
// written to DIR/pathsearch.md, DIR/pathsearch.csv, DIR/pathsearch_maps.csv
// and the figures DIR/*.png. Timings go to stdout only, so the files are a
// function of the seed and the parameters.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli.hpp"
#include "app/figures_module.hpp"
#include "app/pathbench_output.hpp"
#include "common/file_io.hpp"
#include "pathbench/pathbench_report.hpp"
#include "pathbench/pathbench_run.hpp"

namespace ranav {
namespace {

struct PathBenchArgs {
  int maps = 1000;
  uint64_t seed = 1;
  int jobs = 1;
  std::string out = "results/runs/pathsearch";
  std::vector<std::string> sets;
};

}  // namespace

PathBenchOutput write_pathbench(const PathBenchConfig& config, uint64_t seed, int maps, int jobs,
                                const std::string& out_dir, const std::string& command) {
  PathBenchOutput out;
  const auto t0 = std::chrono::steady_clock::now();
  out.run = run_pathbench(config, seed, maps, jobs);
  const auto t1 = std::chrono::steady_clock::now();
  out.rows = summarize(out.run);
  out.representative = representative_map(out.run);
  ensure_directory(out_dir);
  write_file_atomic(out_dir + "/pathsearch.csv", summary_csv(out.rows));
  write_file_atomic(out_dir + "/pathsearch_maps.csv", maps_csv(out.run));
  write_file_atomic(out_dir + "/pathsearch.md", report_markdown(out.run, out.rows, out.representative, command));
  figure_writer().pathbench_figures(out.run, out.representative, out_dir);
  const auto t2 = std::chrono::steady_clock::now();
  out.experiment_s = std::chrono::duration<double>(t1 - t0).count();
  out.files_s = std::chrono::duration<double>(t2 - t1).count();
  return out;
}

void register_pathbench(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PathBenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "pathbench", "The paper's path-search experiment (Sec. V-A): R-A*, A*, D* Lite on random 50x50 maps");
  cmd->add_option("--maps", args->maps, "Number of random maps")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args->seed, "Master seed");
  cmd->add_option("--jobs", args->jobs, "Worker threads (the results are the same for any value)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", args->out, "Output folder");
  cmd->add_option("--set", args->sets,
                  "Override a parameter: section.key=value with section pathbench, risk, rastar, astar or dstar, "
                  "e.g. pathbench.density=0.15");
  cmd->callback([args, &exit_code] {
    PathBenchConfig config;
    config.apply_sets(args->sets);
    std::string command = "ranav pathbench --maps " + std::to_string(args->maps) + " --seed " + std::to_string(args->seed);
    for (const auto& s : args->sets) command += " --set " + s;

    const PathBenchOutput out = write_pathbench(config, args->seed, args->maps, args->jobs, args->out, command);
    std::printf("%-8s %-18s %8s %12s %12s %10s %12s\n", "env", "planner", "reached", "length_mean", "min_dist_mean",
                "collision", "len/A*");
    for (const auto& r : out.rows)
      std::printf("%-8s %-18s %4d/%-4d %12.3f %12.3f %9.1f%% %12.4f\n", r.env.c_str(), r.planner.c_str(), r.reached,
                  r.maps, r.length.mean, r.min_dist.mean, 100.0 * r.collision_rate, r.length_ratio.mean);
    std::printf("representative map: %d\n",
                out.representative >= 0 ? static_cast<int>(out.run.records[out.representative].index) : -1);
    std::printf("wall time: experiment %.2f s, reports and figures %.2f s\n", out.experiment_s, out.files_s);
    std::printf("wrote %s/pathsearch.{md,csv}, pathsearch_maps.csv and figures\n", args->out.c_str());
    exit_code = 0;
  });
}

}  // namespace ranav
