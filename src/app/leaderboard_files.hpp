// Writing a results folder's leaderboard (leaderboard.md, leaderboard.csv,
// leaderboard.png), shared by `ranav leaderboard` and `ranav suite`.
#pragma once
#include <map>
#include <string>

#include "metrics/leaderboard.hpp"
#include "sim/results_folder.hpp"

namespace ranav {

/// Each scenario's family and bands, from its `generator` block.
std::map<std::string, SceneInfo> scene_infos(const ResultsFolder& folder);

/// Builds the leaderboard of `folder` and writes into `out_dir`, atomically,
/// `md_name` (the Markdown between `header` and `footer`), leaderboard.csv
/// and leaderboard.png.
Leaderboard write_leaderboard(const ResultsFolder& folder, const LeaderboardParams& params, const std::string& out_dir,
                              const std::string& md_name = "leaderboard.md", const std::string& header = {},
                              const std::string& footer = {});

}  // namespace ranav
