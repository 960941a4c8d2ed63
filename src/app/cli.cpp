#include "app/cli.hpp"

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "app/module_commands.hpp"
#include "app/trial_args.hpp"
#include "common/error.hpp"
#include "common/params.hpp"

namespace ranav {

int run_commands(int argc, char** argv, const std::vector<CommandRegistrar>& registrars) {
  set_command_line(argc, argv);
  CLI::App app{"ranav: deterministic batch simulator and benchmark for RA-Nav (risk-aware navigation)"};
  app.require_subcommand(1);
  int exit_code = 0;
  for (const CommandRegistrar& r : registrars) r(app, exit_code);
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::cerr << "ranav: unknown command '" << argv[1] << "'" << did_you_mean_hint(argv[1], names)
                << "; see ranav --help\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (...) {
    return report_current_exception();
  }
  return exit_code;
}

int report_current_exception() {
  try {
    throw;
  } catch (const InputError& e) {
    std::cerr << "ranav: " << e.what() << "\n";
    return 2;
  } catch (const SystemError& e) {
    std::cerr << "ranav: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "ranav: internal error: " << e.what() << "\n";
    return 3;
  } catch (...) {
    std::cerr << "ranav: internal error: an exception that is no std::exception\n";
    return 3;
  }
}

int run_cli(int argc, char** argv) {
  const auto stub = [argc, argv](const char* name) { return module_command_stub(name, argc, argv); };
  return run_commands(argc, argv,
                      {register_validate, register_run, register_bench, register_plantime, register_planners,
                       register_params, register_path, register_sweep, register_merge, register_regress,
                       register_pathbench, stub("render"), register_dataset, stub("train"), stub("eval-ssc"),
                       stub("perceive"), register_reproduce, register_crowdbench, register_generate,
                       register_leaderboard, register_suite});
}

}  // namespace ranav
