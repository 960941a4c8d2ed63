// The paper's published numbers, for the side-by-side columns of
// REPORT.md. Source: ../shared/notes/paper-errata.md ("The paper's numbers"),
// which transcribes the paper's tables "Path search result comparison" and
// "Comparison of success rate, planning time and flight time". Nothing here
// feeds an algorithm; these are only printed next to our measurements.
#pragma once
#include <string>
#include <vector>

namespace ranav {

/// One row of the paper's closed-loop table (40 trials per scene).
struct PaperClosedLoopRow {
  std::string scenario;  // our scenario name of the paper's scene
  std::string planner;   // our planner name of the paper's method
  std::string method;    // the paper's name of the method
  double success_pct;
  double plan_ms;   // the paper's "planning time"
  double flight_s;  // the paper's "flight time"
};

inline const std::vector<PaperClosedLoopRow>& paper_closed_loop() {
  static const std::vector<PaperClosedLoopRow> rows{
      {"scene1_urban", "ego", "Ego-Planner", 25.0, 0.113, 3.50},
      {"scene1_urban", "ranav-rastar", "Ours (only R-A*)", 70.0, 0.447, 4.29},
      {"scene1_urban", "ranav", "Ours (full)", 100.0, 0.727, 6.09},
      {"scene2_outdoor", "ego", "Ego-Planner", 20.0, 0.165, 6.56},
      {"scene2_outdoor", "ranav-rastar", "Ours (only R-A*)", 75.0, 0.368, 6.91},
      {"scene2_outdoor", "ranav", "Ours (full)", 95.0, 0.532, 7.73},
  };
  return rows;
}

/// One row of the paper's path-search table (one 50 x 50 map).
struct PaperPathRow {
  std::string env;      // "static" | "dynamic"
  std::string planner;  // our pathbench planner name
  double length;
  double min_dist;  // minimum distance to the high-risk obstacles
};

inline const std::vector<PaperPathRow>& paper_path_search() {
  static const std::vector<PaperPathRow> rows{
      {"static", "rastar", 61.8, 2.83},   {"static", "astar", 59.5, 1.0},
      {"dynamic", "rastar", 65.25, 2.06}, {"dynamic", "astar", 62.33, 0.0},
      {"dynamic", "dstar", 66.33, 0.5},
  };
  return rows;
}

}  // namespace ranav
