#include "app/cli.hpp"

#include <iostream>

#include "app/trial_args.hpp"
#include "common/error.hpp"

namespace ranav {

int run_cli(int argc, char** argv) {
  set_command_line(argc, argv);
  CLI::App app{"ranav: deterministic batch simulator and benchmark for RA-Nav (risk-aware navigation)"};
  app.require_subcommand(1);
  int exit_code = 0;
  register_validate(app, exit_code);
  register_run(app, exit_code);
  register_bench(app, exit_code);
  register_planners(app, exit_code);
  register_path(app, exit_code);
  register_sweep(app, exit_code);
  register_merge(app, exit_code);
  register_regress(app, exit_code);
  register_pathbench(app, exit_code);
  register_render(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const InputError& e) {
    std::cerr << "ranav: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ranav: internal error: " << e.what() << "\n";
    return 3;
  }
  return exit_code;
}

}  // namespace ranav
