// The figures (OpenCV's core, libpng and OSMesa) as the rest of ranav
// reaches them: the runtime module ranav_figures (runtime_module.hpp), loaded
// the first time a command draws. The module holds render/ but its videos and
// the figure code of the commands (src/app/figures/); the command render, the
// one that writes videos, is the module ranav_render_command.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "metrics/leaderboard.hpp"
#include "metrics/summary.hpp"
#include "pathbench/pathbench_run.hpp"
#include "perception/ssc/ssc_grid.hpp"
#include "render/failure_renders.hpp"
#include "render/paper_figures.hpp"
#include "risk/risk_grid_map.hpp"

namespace ranav {

/// What `ranav perceive` draws: the completed grid and the input from above,
/// and the risk map of the completed grid's obstacles over [lo, hi].
struct PerceiveFigures {
  std::string name;    // the cloud's file name, for the titles
  std::string method;  // the model's variant
  ssc::GridSpec grid;
  std::vector<uint8_t> input, completed;
  const RiskGridMap* risk = nullptr;
  Vec2 lo, hi;
};

/// The drawing that commands outside the module need. Every image is
/// written atomically, with RenderParams' defaults.
class FigureWriter {
 public:
  virtual ~FigureWriter() = default;
  /// `--render-failures` (render/failure_renders.hpp) of the results folder `results_dir`.
  virtual FailureRenders render_failures(const std::string& results_dir, const std::string& out_dir) const = 0;
  /// The success-rate chart of `rows` (render/charts.hpp) as the PNG `path`.
  virtual void success_rates(const std::vector<SummaryRow>& rows, const std::string& path) const = 0;
  /// The paper's trajectory figures of every scene of `results_dir` (render/paper_figures.hpp).
  virtual std::vector<PaperFigures> paper_figures(const std::string& results_dir,
                                                  const std::string& out_dir) const = 0;
  /// The path-search figures of `ranav pathbench` (risk fields, gradient map,
  /// planned and executed paths on the map `representative`; -1: the risk
  /// fields only) into `dir`.
  virtual void pathbench_figures(const PathBenchRun& run, int representative, const std::string& dir) const = 0;
  /// The leaderboard's chart (render/charts.hpp) as the PNG `path`.
  virtual void leaderboard(const Leaderboard& board, const std::string& path) const = 0;
  /// semantic.png, input.png and risk.png of `ranav perceive` into `dir`.
  virtual void perceive_figures(const PerceiveFigures& figures, const std::string& dir) const = 0;
};

/// Interface version: the module's entry returns nothing for another one.
constexpr int kFiguresModuleVersion = 2;

/// The C symbol of the module's entry, `const FigureWriter* entry(int version)`.
constexpr const char* kFiguresModuleEntry = "ranav_figures_module";

/// The figures module, loaded on the first call (thread-safe). Throws
/// SystemError (exit code 3) when it cannot be loaded.
const FigureWriter& figure_writer();

}  // namespace ranav
