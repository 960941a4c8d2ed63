// Options shared by the commands that run trials (run, bench).
#pragma once
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "app/batch.hpp"
#include "scenario/scenario.hpp"

namespace ranav {

struct TrialArgs {
  int trials = -1;
  uint64_t seed = 1;
  int jobs = 1;
  std::vector<std::string> sets;
  std::string out;
  bool resume = false;
};

/// Adds --trials, --seed, --jobs, --set, --out and --resume to `cmd`.
void add_trial_options(CLI::App* cmd, TrialArgs& args, const std::string& default_out);

/// Loads and validates every scenario with the --set overrides applied.
std::vector<Scenario> load_scenarios(const std::vector<std::string>& paths,
                                     const std::vector<std::string>& sets);

/// Runs the batch, prints the table and where the files went; returns the exit code.
int run_and_report(const std::vector<Scenario>& scenarios, const std::vector<std::string>& planners,
                   const TrialArgs& args, const std::string& command_line);

/// The command line as one string, for provenance.
std::string joined_command_line();
void set_command_line(int argc, char** argv);

}  // namespace ranav
