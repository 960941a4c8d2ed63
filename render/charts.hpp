// Result charts (OpenCV, BGR): success rate per planner with Wilson 95 %
// whiskers, planning-time distributions as box plots, and sweep heat maps of
// the success rate over two swept keys.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "metrics/leaderboard.hpp"
#include "metrics/summary.hpp"
#include "metrics/trial_record.hpp"
#include "render/render_params.hpp"

namespace ranav {

/// One bar per summary row (scenario, planner, swept values), with its Wilson interval.
cv::Mat chart_success_rates(const std::vector<SummaryRow>& rows, const RenderParams& params);

/// Box plots of every planning call's CPU time per planner (pooled over
/// scenarios), on a log axis: box p25-p75, line p50, whiskers p5-p95, dots max.
cv::Mat chart_plan_times(const std::vector<TrialRecord>& records, const RenderParams& params);

/// The leaderboard's success per planner, overall, per family and per
/// blind-flight band, with Wilson whiskers.
cv::Mat chart_leaderboard(const Leaderboard& board, const RenderParams& params);

/// The swept keys of the rows (sorted).
std::vector<std::string> swept_keys(const std::vector<SummaryRow>& rows);

/// Success rate of `planner` on `scenario` over key_x x key_y (trials pooled
/// over any other swept key), one cell per pair of values, with n per cell.
cv::Mat chart_sweep_heatmap(const std::vector<SummaryRow>& rows, const std::string& scenario,
                            const std::string& planner, const std::string& key_x, const std::string& key_y,
                            const RenderParams& params);

}  // namespace ranav
