// The commands whose code lives in a runtime module (runtime_module.hpp):
// `ranav --help` lists them from this table, and running one hands the whole
// command line to the module, which parses it with the command's own options
// (so `ranav train --help` loads the network module and prints them).
#pragma once
#include <string>

#include "app/cli.hpp"

namespace ranav {

struct ModuleCommand {
  const char* name;
  const char* module;       // runtime module holding the command: ranav_network or ranav_render_command
  const char* description;  // as `ranav --help` lists it
};

/// The module command `name` (a programmer's error, std::logic_error, when there is none).
const ModuleCommand& module_command(const std::string& name);

/// Registers the module command `name` as a stub: its arguments are not
/// parsed here but passed, with the rest of argv, to the module's
/// ranav_module_main.
CommandRegistrar module_command_stub(const std::string& name, int argc, char** argv);

}  // namespace ranav
