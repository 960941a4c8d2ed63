#include "app/trial_args.hpp"

#include <iostream>

#include "common/error.hpp"
#include "scenario/scenario_io.hpp"

namespace ranav {

namespace {
std::string g_command_line;
}

void set_command_line(int argc, char** argv) {
  g_command_line.clear();
  for (int i = 0; i < argc; ++i) g_command_line += (i ? " " : "") + std::string(argv[i]);
}
std::string joined_command_line() { return g_command_line; }

void add_trial_options(CLI::App* cmd, TrialArgs& args, const std::string& default_out) {
  args.out = default_out;
  cmd->add_option("--trials", args.trials, "Trials per scenario x planner (default: the scenario's trials.count)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--seed", args.seed, "Master seed; trial i depends only on (seed, scenario, i)")
      ->capture_default_str();
  cmd->add_option("--jobs,-j", args.jobs, "Worker threads (records are identical for any value)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--set", args.sets, "Override a scenario or planner value: key=value, e.g. robot.v_max=3 or planner.straight.k=1");
  cmd->add_option("--out", args.out, "Results folder")->capture_default_str();
  cmd->add_flag("--resume", args.resume, "Keep finished trials found in the folder and run only the rest");
}

std::vector<Scenario> load_scenarios(const std::vector<std::string>& paths,
                                     const std::vector<std::string>& sets) {
  if (paths.empty()) throw InputError("no scenario given");
  std::vector<Scenario> out;
  for (const auto& p : paths) {
    out.push_back(load_scenario_file(p, sets));
    for (size_t i = 0; i + 1 < out.size(); ++i)
      if (out[i].name == out.back().name)
        throw InputError(p + ": scenario name '" + out.back().name + "' is used twice");
  }
  return out;
}

int run_and_report(const std::vector<Scenario>& scenarios, const std::vector<std::string>& planners,
                   const TrialArgs& args, const std::string& command_line) {
  BatchOptions opt;
  opt.trials = args.trials;
  opt.jobs = args.jobs;
  opt.seed = args.seed;
  opt.out_dir = args.out;
  opt.resume = args.resume;
  opt.sets = args.sets;
  opt.command_line = command_line;
  const BatchResult res = run_batch(scenarios, planners, opt);
  std::cout << summary_text_table(res.rows);
  std::cout << res.ran << " trials run";
  if (res.skipped) std::cout << ", " << res.skipped << " already finished";
  std::cout << "; results in " << args.out << "/ (trials.jsonl, summary.csv, table.md, provenance.json)\n";
  for (const auto& r : res.rows) {
    if (r.failed_trials.empty()) continue;
    std::cout << "  " << r.scenario << " / " << r.planner << " not successful:";
    for (int t : r.failed_trials) std::cout << " " << t;
    std::cout << "\n";
  }
  return 0;
}

}  // namespace ranav
