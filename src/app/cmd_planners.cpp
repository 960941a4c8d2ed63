// `ranav planners`: every planner with its parameters and defaults.
#include <iostream>

#include "app/cli.hpp"
#include "sim/planner_registry.hpp"

namespace ranav {

void register_planners(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "planners", "List the planners and their parameters (set with --set planner.<name>.<key>=value)");
  cmd->callback([&exit_code] {
    for (const PlannerInfo& p : planner_registry()) {
      std::cout << p.name << ": " << p.summary << "\n";
      for (const ParamInfo& e : p.describe())
        std::cout << "  planner." << p.name << "." << e.key << " = " << e.default_value.dump()
                  << "    " << e.doc << "\n";
    }
    exit_code = 0;
  });
}

}  // namespace ranav
