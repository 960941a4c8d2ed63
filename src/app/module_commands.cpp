#include "app/module_commands.hpp"

#include <stdexcept>
#include <vector>

#include "app/runtime_module.hpp"

namespace ranav {
namespace {

const std::vector<ModuleCommand>& module_commands() {
  static const std::vector<ModuleCommand> commands{
      {"render", "ranav_render_command", "Pictures of a results folder: top-down, 3-D, video, charts"},
      {"train", "ranav_network", "Train the semantic scene completion network (LMSCNet) on an SSC dataset"},
      {"eval-ssc", "ranav_network",
       "Evaluate semantic scene completion models (and the raw scan) on an SSC dataset: ssc.csv, ssc.md"},
      {"perceive", "ranav_network",
       "Complete a recorded point cloud (KITTI .bin or PCD) with a trained SSC model and draw its semantic grid and "
       "risk map (the paper's real-world test)"},
  };
  return commands;
}

}  // namespace

const ModuleCommand& module_command(const std::string& name) {
  for (const ModuleCommand& c : module_commands())
    if (name == c.name) return c;
  throw std::logic_error("no module command " + name);
}

CommandRegistrar module_command_stub(const std::string& name, int argc, char** argv) {
  const ModuleCommand command = module_command(name);
  return [command, argc, argv](CLI::App& app, int& exit_code) {
    CLI::App* cmd = app.add_subcommand(command.name, command.description);
    cmd->set_help_flag();   // the module prints the command's own --help
    cmd->prefix_command();  // nothing is parsed here: the module parses argv whole
    cmd->callback([command, argc, argv, &exit_code] {
      using ModuleMain = int (*)(int, char**);
      const auto main = reinterpret_cast<ModuleMain>(runtime_module_entry(command.module, "ranav_module_main"));
      exit_code = main(argc, argv);
    });
  };
}

}  // namespace ranav
