// build/ranav: the RA-Nav Bench command line.
#include "app/cli.hpp"
#include "app/network_module.hpp"

int main(int argc, char** argv) {
  // Learned perception (perception_mode=lmscnet) reads its model through the
  // network module, loaded only then.
  ranav::install_network_completer_loader();
  return ranav::run_cli(argc, argv);
}
