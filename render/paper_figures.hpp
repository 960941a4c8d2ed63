// The paper's trajectory figures (Figs. scene1_static to scene2_dy): for one
// scene of a finished results folder, our planner and the baseline flown
// through the same trial, drawn top-down (both executed paths, legend, scale
// bar, title with scenario, trial and outcomes) and in 3-D (overview camera,
// both paths as tubes). The trial is chosen from the records by a fixed rule
// (choose_paper_trial), both planners are re-simulated from provenance.json
// (each hash checked against its record) and the figures are written under
// stable names, for `ranav reproduce`'s REPORT.md and `ranav render
// --paper-figures`.
#pragma once
#include <string>
#include <vector>

#include "metrics/trial_record.hpp"
#include "render/render_params.hpp"
#include "render/results_folder.hpp"

namespace ranav {

/// The two planners a paper figure compares.
struct PaperFigureSpec {
  std::string ours = "ranav";
  std::string baseline = "ego";
};

/// The trial a paper figure shows and the rule that chose it.
struct PaperTrialChoice {
  int trial = -1;
  std::string rule;  // e.g. "lowest trial where ranav succeeds and ego does not"
};

/// One planner of a paper figure: how its trial ended.
struct PaperFigurePlanner {
  std::string planner;
  Outcome outcome = Outcome::Error;
  std::string collided_with;  // obstacle id when it collided, else empty
  double flight_s = 0.0;      // simulated time until its trial ended
  double resimulate_ms = 0.0; // wall time of its re-simulation
};

/// What write_paper_figures wrote for one scene.
struct PaperFigures {
  std::string scenario;
  PaperTrialChoice choice;
  std::vector<PaperFigurePlanner> planners;  // ours, then the baseline
  std::string top_png;       // file name, relative to the output folder
  std::string overview_png;  // file name, relative to the output folder
  double top_ms = 0.0;       // wall time to draw and write the top-down PNG
  double overview_ms = 0.0;  // wall time to draw and write the 3-D PNG (GL context included)
  /// Both file names, top-down first.
  std::vector<std::string> files() const { return {top_png, overview_png}; }
};

/// The trial to show, from the records of `variant`. Among the trial indices
/// both planners have records for, in ascending order:
///   1. the lowest where ours succeeds and the baseline does not (the paper's point);
///   2. else the lowest where both succeed;
///   3. else the lowest (trial 0 of a complete run).
/// Throws InputError naming trials.jsonl when no index has records of both.
PaperTrialChoice choose_paper_trial(const ResultsFolder& folder, const ResultsVariant& variant,
                                    const PaperFigureSpec& spec = PaperFigureSpec());

/// "<scenario>_<ours>_vs_<baseline>_top.png" and "..._3d.png".
std::string paper_top_png_name(const std::string& scenario, const PaperFigureSpec& spec = PaperFigureSpec());
std::string paper_3d_png_name(const std::string& scenario, const PaperFigureSpec& spec = PaperFigureSpec());

/// Chooses the trial of `scenario` (an unswept variant of the folder),
/// re-simulates both planners and writes both figures into `out_dir` (created
/// if missing). Throws InputError for an unknown or swept scenario or missing
/// records, DeterminismError when a re-simulation does not match its record.
PaperFigures write_paper_figures(const ResultsFolder& folder, const std::string& scenario, const std::string& out_dir,
                                 const RenderParams& params, const PaperFigureSpec& spec = PaperFigureSpec());

/// write_paper_figures for every scenario of the folder that has records of
/// both planners, in the folder's scenario order. Throws InputError when there is none.
std::vector<PaperFigures> write_all_paper_figures(const ResultsFolder& folder, const std::string& out_dir,
                                                  const RenderParams& params,
                                                  const PaperFigureSpec& spec = PaperFigureSpec());

}  // namespace ranav
