// REPORT.md of `ranav reproduce`: every experiment of the paper with the
// paper's numbers beside ours, Wilson intervals, and one generated paragraph
// per table saying where we agree and where we differ. Everything above the
// final "Timings" section is a function of the records only, so a rerun of
// the same command on the same build reproduces it byte for byte; timings
// (planning time, wall and CPU time, memory) are kept in that last section.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "app/pathbench_output.hpp"
#include "metrics/summary.hpp"
#include "metrics/trial_record.hpp"

namespace ranav {

/// One bench run of the report: a results folder and what it holds.
struct ReportBatch {
  std::string dir;  // relative to the report's folder
  std::vector<TrialRecord> records;
  std::vector<SummaryRow> rows;
};

/// The closed-loop table rerun with confused hit labels (label noise).
struct ReportNoiseLevel {
  double confusion = 0.0;  // probability that a hit's label is confused, every class
  ReportBatch batch;
};

/// One row group of the reaction ablation: `planners` rerun on both scenes
/// with `sets` on top of the closed-loop table's configuration.
struct ReportAblation {
  std::string what;  // what the sets change, for the table
  std::vector<std::string> planners;
  std::vector<std::string> sets;
  ReportBatch batch;
};

struct ReportFigure {
  std::string path;  // relative to the report's folder
  std::string caption;
};

struct ReportStage {
  std::string name;
  double wall_s = 0.0;
};

struct ReproduceReport {
  std::string command;  // the command that reproduces the report (no --jobs: the output does not depend on it)
  uint64_t seed = 1;
  int trials = 40;
  int maps = 1000;
  std::string pathsearch_dir;  // relative to the report's folder
  const PathBenchOutput* pathsearch = nullptr;
  ReportBatch closed_loop;
  std::vector<ReportNoiseLevel> noise;
  /// The semantic planners with learned perception (perception_mode=lmscnet);
  /// empty dir when not run.
  ReportBatch learned;
  std::string learned_model;  // the model file, as given to the command
  /// The reaction preset of the closed-loop table and the ablation against it.
  std::string reaction;
  std::vector<ReportAblation> ablation;
  std::vector<ReportFigure> figures;
  // Timings: differ from run to run and go to the last section only.
  int jobs = 1;
  std::vector<ReportStage> stages;
  double total_wall_s = 0.0;
  double process_cpu_s = 0.0;  // this process and the learned-perception process
  double peak_rss_mb = 0.0;    // this process alone
  // The learned-perception trials ran in a child process (cmd_reproduce.cpp):
  // its peak, what this process held while it ran, its CPU time.
  double learned_process_peak_mb = 0.0;
  double learned_process_rss_beside_mb = 0.0;
  double learned_process_cpu_s = 0.0;
};

/// The command's peak resident memory with both processes counted: this
/// process's own peak, or the learned-perception process's peak plus what
/// this one held meanwhile (pages the two share counted twice), whichever is larger.
double command_peak_rss_mb(const ReproduceReport& report);

/// The heading that starts the timing section; everything before it is reproducible.
inline constexpr const char* kReportTimingsHeading = "## Timings (differ from run to run)";

/// REPORT.md.
std::string reproduce_report_markdown(const ReproduceReport& report);

/// How a variant's outcomes differ from the base's on the same trials of
/// `planner` on `scenario`: `won` trials succeed only in the variant, `lost`
/// only in the base, over `n` trials present in both.
struct PairedChange {
  int n = 0, won = 0, lost = 0;
};
PairedChange paired_change(const std::vector<TrialRecord>& base, const std::vector<TrialRecord>& variant,
                           const std::string& scenario, const std::string& planner);

/// Mean flight time of each planner over the trials that every one of
/// `planners` completed successfully on `scenario` (a paired comparison);
/// `n` is the number of such trials.
struct PairedFlight {
  int n = 0;
  std::vector<double> mean_s;  // per planner, in `planners` order; 0 when n = 0
};
PairedFlight paired_flight_times(const std::vector<TrialRecord>& records, const std::string& scenario,
                                 const std::vector<std::string>& planners);

}  // namespace ranav
