// Error types that decide a command's exit code.
#pragma once
#include <stdexcept>
#include <string>

namespace ranav {

/// Bad user input (a scenario, a map, a --set, a results folder). The message
/// names the file and the place in it; commands exit with code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace ranav
