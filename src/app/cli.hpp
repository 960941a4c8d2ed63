// The `ranav` command line: one subcommand per file in src/app/.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace ranav {

/// Adds one subcommand to `app`; the callback it stores sets `exit_code`.
using CommandRegistrar = std::function<void(CLI::App& app, int& exit_code)>;

/// ranav's command line: parses argv, runs the chosen subcommand and returns
/// the process exit code (0 ok, 1 a check failed, 2 bad input, 3 internal
/// error). The commands of the runtime modules are stubs that hand argv to
/// their module (module_commands.hpp).
int run_cli(int argc, char** argv);

/// The same with only the subcommands `registrars` add: how a runtime
/// module runs its own commands.
int run_commands(int argc, char** argv, const std::vector<CommandRegistrar>& registrars);

/// Inside a catch block: prints the exception being handled as run_commands
/// does ("ranav: ...") and returns its exit code (2 bad input, 3 otherwise).
int report_current_exception();

/// Each subcommand file defines one of these.
void register_validate(CLI::App& app, int& exit_code);
void register_run(CLI::App& app, int& exit_code);
void register_bench(CLI::App& app, int& exit_code);
void register_plantime(CLI::App& app, int& exit_code);
void register_planners(CLI::App& app, int& exit_code);
void register_params(CLI::App& app, int& exit_code);
void register_path(CLI::App& app, int& exit_code);
void register_sweep(CLI::App& app, int& exit_code);
void register_merge(CLI::App& app, int& exit_code);
void register_regress(CLI::App& app, int& exit_code);
void register_pathbench(CLI::App& app, int& exit_code);
void register_dataset(CLI::App& app, int& exit_code);
void register_reproduce(CLI::App& app, int& exit_code);
void register_crowdbench(CLI::App& app, int& exit_code);
/// Compiled into the runtime modules: render into ranav_render_command
/// (src/app/figures/), train, eval-ssc and perceive into ranav_network
/// (src/app/network/).
void register_render(CLI::App& app, int& exit_code);
void register_train(CLI::App& app, int& exit_code);
void register_eval_ssc(CLI::App& app, int& exit_code);
void register_perceive(CLI::App& app, int& exit_code);
void register_generate(CLI::App& app, int& exit_code);
void register_leaderboard(CLI::App& app, int& exit_code);
void register_suite(CLI::App& app, int& exit_code);

}  // namespace ranav
