// `--render-failures [DIR]` of run and bench: once the results folder is
// written, a top-down PNG of every trial that did not succeed (see
// render/failure_renders.hpp).
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace ranav {

struct RenderFailuresOption {
  CLI::Option* option = nullptr;  // set by add_render_failures_option
  std::string dir;                // empty: <out>/failures
};

/// Adds --render-failures [DIR] to `cmd`.
void add_render_failures_option(CLI::App* cmd, RenderFailuresOption& opt);

/// When the option was given, renders the failures of the results folder
/// `out_dir` and prints where they went. Returns the exit code: 0, or 1 when a
/// re-simulation does not match its record.
int render_failures_if_asked(const RenderFailuresOption& opt, const std::string& out_dir);

}  // namespace ranav
