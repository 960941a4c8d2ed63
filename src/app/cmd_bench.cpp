// `ranav bench --scenarios A,B --planners P,Q ...`: every scenario x planner pair.
#include <memory>

#include "app/cli.hpp"
#include "app/render_failures_option.hpp"
#include "app/trial_args.hpp"

namespace ranav {

void register_bench(CLI::App& app, int& exit_code) {
  struct Args {
    std::string scenarios;
    std::string planners;
    TrialArgs trial;
    RenderFailuresOption render_failures;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("bench", "Run every scenario x planner pair into one results folder");
  cmd->add_option("--scenarios", args->scenarios, "Comma-separated scenario files or folders (a folder: its *.json files in name order)")->required();
  cmd->add_option("--planners", args->planners,
                  "Comma-separated planner names; plugin:PATH[:NAME] and exec:COMMAND too (docs/plugins.md)")
      ->required();
  add_trial_options(cmd, args->trial, "results/runs/bench");
  add_render_failures_option(cmd, args->render_failures);
  cmd->callback([args, &exit_code] {
    const auto variants = load_variants(split_list(args->scenarios), args->trial.sets, {});
    exit_code = run_and_report(variants, split_list(args->planners), args->trial, {{"command", "bench"}});
    if (exit_code == 0) exit_code = render_failures_if_asked(args->render_failures, args->trial.out);
  });
}

}  // namespace ranav
