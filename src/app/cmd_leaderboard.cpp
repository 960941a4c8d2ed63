// `ranav leaderboard DIR [--reference ego] [--out DIR]`: the paired leaderboard
// of a results folder (docs/suite.md): leaderboard.md, leaderboard.csv and
// leaderboard.png.
#include <iostream>
#include <memory>

#include "app/cli.hpp"
#include "app/leaderboard_files.hpp"

namespace ranav {

void register_leaderboard(CLI::App& app, int& exit_code) {
  struct Args {
    std::string dir;
    std::string out;
    LeaderboardParams params;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "leaderboard", "Rank the planners of a results folder with paired statistics against a reference planner");
  cmd->add_option("dir", args->dir, "Results folder (a bench of several planners over the same trials)")->required();
  cmd->add_option("--reference", args->params.reference, "The planner every other is compared with")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Where the files go (default: the results folder)");
  cmd->add_option("--resamples", args->params.resamples, "Bootstrap resamples of each interval")
      ->check(CLI::Range(100, 1000000))
      ->capture_default_str();
  cmd->add_option("--bootstrap-seed", args->params.seed, "Seed of the bootstrap's stream")->capture_default_str();
  cmd->callback([args, &exit_code] {
    const ResultsFolder folder = read_results_folder(args->dir);
    const std::string out = args->out.empty() ? args->dir : args->out;
    const Leaderboard board = write_leaderboard(folder, args->params, out);
    std::cout << board.planners.size() << " planners over "
              << board.scenes << " scenes; leaderboard.md, leaderboard.csv, leaderboard.png in " << out << "/\n";
    exit_code = 0;
  });
}

}  // namespace ranav
