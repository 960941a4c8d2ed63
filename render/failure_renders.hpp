// `--render-failures` of run and bench: after a batch has written its results
// folder, a top-down PNG of the whole trial (with the collision point) for
// every trial that did not succeed. The trials are re-simulated from the
// folder (each hash checked against its record), so the records the batch
// wrote are never touched.
#pragma once
#include <string>
#include <vector>

#include "render/render_params.hpp"
#include "render/results_folder.hpp"

namespace ranav {

/// What render_failures wrote.
struct FailureRenders {
  std::vector<std::string> files;    // paths of the PNGs, in record order
  std::vector<std::string> skipped;  // SCENARIO:PLANNER:INDEX of crashed trials (re-simulating would crash again)
  double ms = 0.0;                 // wall time of re-simulating and drawing them all
};

/// The file name of a trial's failure figure: "<scenario>_<planner>_<trial>_top.png"
/// (the key `ranav render --trial` takes, colons replaced); a variant of a
/// sweep adds "_v<variant index>" after the scenario name.
std::string failure_png_name(const ResultsFolder& folder, const TrialRecord& record);

/// Writes a top-down PNG of every record of `folder` whose outcome is not
/// success (crashes excepted) into `out_dir` (created if missing). Throws DeterminismError when a
/// re-simulation does not match its record.
FailureRenders render_failures(const ResultsFolder& folder, const std::string& out_dir, const RenderParams& params);

}  // namespace ranav
