// Running build/ranav from the tests of tests/app: one place for starting the
// binary in the source tree, scratch folders, and comparing records with
// their timing fields left out.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "metrics/results_io.hpp"

namespace ranav::test {

struct CliResult {
  int code = -1;       // exit status, -1 when killed by a signal
  std::string output;  // stdout and stderr together
};

/// Runs the shell command `command` (a program and its arguments, which may
/// start with variable assignments) from the source tree, or from `cwd`.
inline CliResult run_command(const std::string& command, const std::string& cwd = RANAV_SOURCE_DIR) {
  namespace fs = std::filesystem;
  const fs::path log = fs::temp_directory_path() / ("ranav_cli_output_" + std::to_string(::getpid()) + ".txt");
  const std::string cmd = "cd " + cwd + " && " + command + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

/// Runs `ranav <args>` from the source tree, or from the folder `cwd`.
inline CliResult run_ranav(const std::string& args, const std::string& cwd = RANAV_SOURCE_DIR) {
  return run_command(std::string(RANAV_BINARY) + " " + args, cwd);
}

/// An empty folder under the temporary directory.
inline std::filesystem::path scratch_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path p = fs::temp_directory_path() / ("ranav_test_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

/// The records of a trials.jsonl without their timing fields (names
/// containing "_ms" or "wall"), one JSON line each.
inline std::string records_without_timings(const std::filesystem::path& jsonl) {
  std::string out;
  for (const auto& r : read_trials_jsonl(jsonl.string(), false)) {
    nlohmann::json j = to_json(r);
    for (auto it = j.begin(); it != j.end();)
      it = (it.key().find("_ms") != std::string::npos || it.key().find("wall") != std::string::npos)
               ? j.erase(it)
               : std::next(it);
    out += j.dump() + "\n";
  }
  return out;
}

/// A whole text file.
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace ranav::test
