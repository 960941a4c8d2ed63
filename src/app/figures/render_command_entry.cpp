// The entry point of the runtime module ranav_render_command: the command
// render, which alone of the figures writes videos (OpenCV's videoio).
#include "app/cli.hpp"

extern "C" int ranav_module_main(int argc, char** argv) {
  return ranav::run_commands(argc, argv, {ranav::register_render});
}
