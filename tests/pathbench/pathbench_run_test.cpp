// A short pathbench run end to end: the result files have the required
// columns and rows, and the same seed gives byte-identical files.
#include <catch2/catch.hpp>
#include <sstream>

#include "common/error.hpp"
#include "pathbench/pathbench_report.hpp"
#include "pathbench/pathbench_run.hpp"

using namespace ranav;

namespace {
std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, sep)) out.push_back(f);
  return out;
}
}  // namespace

TEST_CASE("pathbench on a few maps writes the required columns, one row per environment x planner") {
  PathBenchConfig cfg;
  const PathBenchRun run = run_pathbench(cfg, 5, 4);
  REQUIRE(run.records.size() == 4);
  const std::string csv = summary_csv(summarize(run));
  std::stringstream ss(csv);
  std::string line;
  std::getline(ss, line);
  const auto header = split(line, ',');
  for (const char* col : {"env", "planner", "maps", "length_mean", "min_dist_mean", "collision_rate"})
    CHECK(std::find(header.begin(), header.end(), col) != header.end());
  std::vector<std::pair<std::string, std::string>> rows;
  while (std::getline(ss, line)) {
    const auto f = split(line, ',');
    REQUIRE(f.size() == header.size());
    rows.push_back({f[0], f[1]});
    CHECK(f[2] == "4");
  }
  const std::vector<std::pair<std::string, std::string>> expected{
      {"static", "rastar"},   {"static", "rastar-integrated"},  {"static", "astar"},  {"dynamic", "rastar"},
      {"dynamic", "rastar-integrated"}, {"dynamic", "astar"}, {"dynamic", "dstar"}};
  CHECK(rows == expected);
  // Every static path is a valid path on the map; A* is never longer than R-A*.
  for (const MapRecord& m : run.records) {
    const Grid2D<uint8_t> occ = occupancy_of(m.map, m.map.movable);
    const GridGraph g(occ, CellRule::Occupancy);  // a view: the grid must outlive it
    for (const EpisodeResult& e : m.statics) {
      REQUIRE(e.reached);
      CHECK(grid_path_cost(g, e.cells) == Approx(e.length));
      CHECK(e.length >= m.statics[2].length - 1e-9);
    }
    for (const EpisodeResult& e : m.dynamics)
      for (const Cell& c : e.cells) CHECK(m.map.static_cells[c] == 0);  // never on a static cell
  }
}

TEST_CASE("the same seed gives byte-identical result files") {
  PathBenchConfig cfg;
  PathBenchRun a = run_pathbench(cfg, 9, 3);
  PathBenchRun b = run_pathbench(cfg, 9, 3);
  CHECK(summary_csv(summarize(a)) == summary_csv(summarize(b)));
  CHECK(maps_csv(a) == maps_csv(b));
  CHECK(report_markdown(a, summarize(a), representative_map(a), "x") ==
        report_markdown(b, summarize(b), representative_map(b), "x"));
  PathBenchRun c = run_pathbench(cfg, 10, 3);
  CHECK(maps_csv(a) != maps_csv(c));
}

TEST_CASE("pathbench gives the same maps and results on one thread and on three") {
  PathBenchConfig cfg;
  PathBenchRun one = run_pathbench(cfg, 9, 5, 1);
  PathBenchRun three = run_pathbench(cfg, 9, 5, 3);
  CHECK(maps_csv(one) == maps_csv(three));
  CHECK(report_markdown(one, summarize(one), representative_map(one), "x") ==
        report_markdown(three, summarize(three), representative_map(three), "x"));
}

TEST_CASE("the --set reaches every section and rejects unknown keys with a suggestion") {
  PathBenchConfig cfg;
  cfg.apply_sets({"pathbench.density=0.15", "rastar.lambda=2", "risk.k1=1", "pathbench.d_safe=3"});
  CHECK(cfg.bench.density == 0.15);
  CHECK(cfg.rastar.lambda == 2.0);
  CHECK(cfg.risk.k1 == 1.0);
  CHECK(cfg.bench.d_safe == 3.0);
  try {
    cfg.apply_sets({"pathbench.densty=0.1"});
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("density") != std::string::npos);
  }
  CHECK_THROWS_AS(cfg.apply_sets({"pathbnch.density=0.1"}), InputError);
  CHECK_THROWS_AS(cfg.apply_sets({"pathbench.density=2"}), InputError);
  CHECK_THROWS_AS(cfg.apply_sets({"density"}), InputError);
}
