// `ranav validate FILE... [--set key=value]...`: checks scenario files
// against the format without running anything.
#include <iostream>
#include <memory>

#include "app/cli.hpp"
#include "scenario/scenario_io.hpp"

namespace ranav {

void register_validate(CLI::App& app, int& exit_code) {
  struct Args {
    std::vector<std::string> files;
    std::vector<std::string> sets;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "Check scenario files (JSON syntax, schema, semantic rules) with the --set overrides applied; "
      "prints 'FILE: ok' or the errors, exits 0 when all are valid and 2 otherwise");
  cmd->add_option("files", args->files, "Scenario JSON files")->required();
  // One value per --set, so that `--set a=1 file.json` leaves file.json positional.
  cmd->add_option("--set", args->sets,
                  "Override a value before validating: key=value, e.g. robot.v_max=3 or "
                  "obstacles.<id>.behaviour.speed=1.5 (repeatable)")
      ->allow_extra_args(false);
  cmd->callback([args, &exit_code] {
    bool all_valid = true;
    for (const auto& f : args->files) {
      const auto messages = validate_scenario_file(f, args->sets);
      if (messages.empty()) {
        std::cout << f << ": ok\n";
        continue;
      }
      all_valid = false;
      for (const auto& m : messages) std::cerr << m << "\n";
    }
    std::cout.flush();
    exit_code = all_valid ? 0 : 2;
  });
}

}  // namespace ranav
