// build/ranav: the RA-Nav Bench command line.
#include "app/cli.hpp"
#include "completion/lmscnet_completer.hpp"

int main(int argc, char** argv) {
  // Learned perception (perception_mode=lmscnet) reads its model through this loader.
  ranav::completion::install_lmscnet_completer();
  return ranav::run_cli(argc, argv);
}
