// The entry point of the runtime module ranav_figures (figures_module.hpp).
#include "app/figures/pathbench_figures.hpp"
#include "app/figures_module.hpp"
#include "render/results_folder.hpp"
#include "render/charts.hpp"
#include "render/path_figures.hpp"
#include "render/png.hpp"
#include "render/ssc_figures.hpp"

namespace ranav {
namespace {

class OpenCvFigureWriter : public FigureWriter {
 public:
  FailureRenders render_failures(const std::string& results_dir, const std::string& out_dir) const override {
    return ranav::render_failures(read_results_folder(results_dir), out_dir, RenderParams());
  }
  void success_rates(const std::vector<SummaryRow>& rows, const std::string& path) const override {
    write_png(path, chart_success_rates(rows, RenderParams()));
  }
  std::vector<PaperFigures> paper_figures(const std::string& results_dir, const std::string& out_dir) const override {
    return write_all_paper_figures(read_results_folder(results_dir), out_dir, RenderParams());
  }
  void pathbench_figures(const PathBenchRun& run, int representative, const std::string& dir) const override {
    write_pathbench_figures(run, representative, dir);
  }
  void leaderboard(const Leaderboard& board, const std::string& path) const override {
    write_png(path, chart_leaderboard(board, RenderParams()));
  }
  void perceive_figures(const PerceiveFigures& f, const std::string& dir) const override {
    const ColumnFigureStyle style;
    write_png(dir + "/semantic.png", draw_semantic_top_view(f.completed, f.grid, f.name + " | " + f.method, style));
    write_png(dir + "/input.png", draw_occupancy_top_view(f.input, f.grid, f.name + " | voxelised input", style));
    write_png(dir + "/risk.png", draw_risk_heatmap(*f.risk, f.lo, f.hi, f.grid.nx * style.cell_px,
                                                   f.name + " | risk of the completed grid"));
  }
};

}  // namespace
}  // namespace ranav

extern "C" {

const ranav::FigureWriter* ranav_figures_module(int version) {
  if (version != ranav::kFiguresModuleVersion) return nullptr;
  static const ranav::OpenCvFigureWriter writer;
  return &writer;
}

}
