// build/ranav: the RA-Nav Bench command line.
#include "app/cli.hpp"

int main(int argc, char** argv) { return ranav::run_cli(argc, argv); }
