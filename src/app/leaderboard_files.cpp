#include "app/leaderboard_files.hpp"

#include <filesystem>

#include "app/figures_module.hpp"
#include "common/file_io.hpp"
#include "metrics/results_io.hpp"
#include "suite/family.hpp"

namespace ranav {

std::map<std::string, SceneInfo> scene_infos(const ResultsFolder& folder) {
  std::map<std::string, SceneInfo> out;
  for (const auto& v : folder.variants) {
    SceneInfo info;
    const nlohmann::json& g = v.scenario.generator;
    if (g.is_object()) {
      info.family = g.value("family", info.family);
      const nlohmann::json m = g.value("measures", nlohmann::json::object());
      info.band = m.value("band", info.band);
      info.margin_band = m.value("margin_band", info.margin_band);
    }
    out[v.scenario.name] = info;
  }
  return out;
}

Leaderboard write_leaderboard(const ResultsFolder& folder, const LeaderboardParams& given, const std::string& out_dir,
                              const std::string& md_name, const std::string& header, const std::string& footer) {
  LeaderboardParams params = given;
  if (params.family_order.empty()) params.family_order = family_names();
  const Leaderboard board = make_leaderboard(folder.records, scene_infos(folder), params);
  namespace fs = std::filesystem;
  ensure_directory(out_dir);
  write_file_atomic((fs::path(out_dir) / md_name).string(), header + leaderboard_markdown(board) + footer);
  write_file_atomic((fs::path(out_dir) / "leaderboard.csv").string(), leaderboard_csv(board));
  figure_writer().leaderboard(board, (fs::path(out_dir) / "leaderboard.png").string());
  return board;
}

}  // namespace ranav
