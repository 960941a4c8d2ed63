#include "pathbench/pathbench_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace ranav {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Fixed-point text of a number; "nan"/"inf" spelled out so that a CSV reader sees them.
std::string num(double x, int digits = 4) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  std::string t = buf;
  if (t[0] == '-' && t.find_first_not_of("-0.") == std::string::npos) t.erase(0, 1);  // no "-0.0"
  return t;
}

int planner_slot(const std::vector<std::string>& names, const std::string& n) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == n) return static_cast<int>(i);
  return -1;
}

PlannerSummary summarize_one(const PathBenchRun& run, bool dynamic, int slot, int astar_slot) {
  const auto& names = dynamic ? pathbench_dynamic_planners() : pathbench_static_planners();
  PlannerSummary s;
  s.env = dynamic ? "dynamic" : "static";
  s.planner = names[slot];
  s.maps = static_cast<int>(run.records.size());
  std::vector<double> len, dist, lratio, dratio;
  double steps = 0, waits = 0, exps = 0;
  for (const MapRecord& m : run.records) {
    const EpisodeResult& e = (dynamic ? m.dynamics : m.statics)[slot];
    const EpisodeResult& a = (dynamic ? m.dynamics : m.statics)[astar_slot];
    if (e.reached) {
      ++s.reached;
      len.push_back(e.length);
    }
    dist.push_back(e.reached || dynamic ? e.min_dist : kNaN);
    if (e.collided()) ++s.collided;
    if (e.reached && a.reached && a.length > 0) lratio.push_back(e.length / a.length);
    if ((e.reached || dynamic) && (a.reached || dynamic) && a.min_dist > 0 && std::isfinite(a.min_dist) &&
        std::isfinite(e.min_dist))
      dratio.push_back(e.min_dist / a.min_dist);
    steps += e.steps;
    waits += e.waits;
    exps += static_cast<double>(e.expansions);
  }
  s.length = sample_stats(len);
  s.min_dist = sample_stats(dist);
  s.length_ratio = sample_stats(lratio);
  s.min_dist_ratio = sample_stats(dratio);
  const double n = std::max(1, s.maps);
  s.collision_rate = s.collided / n;
  s.steps_mean = steps / n;
  s.waits_mean = waits / n;
  s.expansions_mean = exps / n;
  return s;
}

std::string interval(const SampleStats& s, int digits = 2) {
  return "[" + num(s.p025, digits) + ", " + num(s.p975, digits) + "]";
}

const PlannerSummary* find_row(const std::vector<PlannerSummary>& rows, const std::string& env,
                               const std::string& planner) {
  for (const auto& r : rows)
    if (r.env == env && r.planner == planner) return &r;
  return nullptr;
}

std::string display_name(const std::string& p) {
  if (p == "rastar") return "R-A* (paper mode)";
  if (p == "rastar-integrated") return "R-A* (integrated mode)";
  if (p == "astar") return "A*";
  if (p == "dstar") return "D* Lite";
  return p;
}

}  // namespace

std::vector<PlannerSummary> summarize(const PathBenchRun& run) {
  std::vector<PlannerSummary> rows;
  for (int dyn = 0; dyn < 2; ++dyn) {
    const auto& names = dyn ? pathbench_dynamic_planners() : pathbench_static_planners();
    const int a = planner_slot(names, "astar");
    for (size_t i = 0; i < names.size(); ++i) rows.push_back(summarize_one(run, dyn == 1, static_cast<int>(i), a));
    const PlannerSummary astar = rows[rows.size() - names.size() + a];
    for (size_t i = rows.size() - names.size(); i < rows.size(); ++i)
      rows[i].min_dist_ratio_of_means = astar.min_dist.mean > 0 ? rows[i].min_dist.mean / astar.min_dist.mean : kNaN;
  }
  return rows;
}

int representative_map(const PathBenchRun& run) {
  const int r = planner_slot(pathbench_static_planners(), "rastar");
  const int a = planner_slot(pathbench_static_planners(), "astar");
  std::vector<int> ok;
  std::vector<double> ratios;
  for (size_t i = 0; i < run.records.size(); ++i) {
    const MapRecord& m = run.records[i];
    bool all = true;
    for (const auto& e : m.statics) all = all && e.reached;
    for (const auto& e : m.dynamics) all = all && e.reached && e.first_trigger_step >= 0;
    if (!all || m.statics[a].length <= 0) continue;
    ok.push_back(static_cast<int>(i));
    ratios.push_back(m.statics[r].length / m.statics[a].length);
  }
  if (ok.empty()) return -1;
  std::vector<double> sorted = ratios;
  std::sort(sorted.begin(), sorted.end());
  const double median = percentile_sorted(sorted, 0.5);
  int best = -1;
  double best_gap = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < ok.size(); ++k) {
    const double gap = std::fabs(ratios[k] - median);
    if (gap < best_gap) {
      best_gap = gap;
      best = ok[k];
    }
  }
  return best;
}

std::string summary_csv(const std::vector<PlannerSummary>& rows) {
  std::ostringstream o;
  o << "env,planner,maps,reached,length_mean,length_median,length_p025,length_p975,"
       "min_dist_mean,min_dist_median,min_dist_p025,min_dist_p975,collided,collision_rate,"
       "length_ratio_vs_astar_mean,length_ratio_vs_astar_median,length_ratio_vs_astar_p025,"
       "length_ratio_vs_astar_p975,min_dist_ratio_vs_astar_of_means,min_dist_ratio_vs_astar_median,"
       "min_dist_ratio_vs_astar_n,steps_mean,waits_mean,expansions_mean\n";
  for (const auto& r : rows) {
    o << r.env << ',' << r.planner << ',' << r.maps << ',' << r.reached << ',' << num(r.length.mean) << ','
      << num(r.length.median) << ',' << num(r.length.p025) << ',' << num(r.length.p975) << ','
      << num(r.min_dist.mean) << ',' << num(r.min_dist.median) << ',' << num(r.min_dist.p025) << ','
      << num(r.min_dist.p975) << ',' << r.collided << ',' << num(r.collision_rate) << ','
      << num(r.length_ratio.mean) << ',' << num(r.length_ratio.median) << ',' << num(r.length_ratio.p025)
      << ',' << num(r.length_ratio.p975) << ',' << num(r.min_dist_ratio_of_means) << ','
      << num(r.min_dist_ratio.median) << ',' << r.min_dist_ratio.n << ',' << num(r.steps_mean, 2) << ','
      << num(r.waits_mean, 2) << ',' << num(r.expansions_mean, 1) << '\n';
  }
  return o.str();
}

std::string maps_csv(const PathBenchRun& run) {
  std::ostringstream o;
  o << "map,attempt,start_x,start_y,goal_x,goal_y,movable_blocks,static_cells,env,planner,reached,length,"
       "min_dist,collision_steps,steps,waits,first_trigger_step,expansions\n";
  for (const MapRecord& m : run.records) {
    size_t static_cells = 0;
    for (uint8_t v : m.map.static_cells.data()) static_cells += v != 0;
    for (int dyn = 0; dyn < 2; ++dyn) {
      const auto& names = dyn ? pathbench_dynamic_planners() : pathbench_static_planners();
      const auto& eps = dyn ? m.dynamics : m.statics;
      for (size_t i = 0; i < names.size(); ++i) {
        const EpisodeResult& e = eps[i];
        o << m.index << ',' << m.map.attempt << ',' << m.map.start.x << ',' << m.map.start.y << ','
          << m.map.goal.x << ',' << m.map.goal.y << ',' << m.map.movable.size() << ',' << static_cells << ','
          << (dyn ? "dynamic" : "static") << ',' << names[i] << ',' << (e.reached ? 1 : 0) << ','
          << num(e.length) << ',' << num(e.min_dist) << ',' << e.collision_steps << ',' << e.steps << ','
          << e.waits << ',' << e.first_trigger_step << ',' << e.expansions << '\n';
      }
    }
  }
  return o.str();
}

std::string report_markdown(PathBenchRun& run, const std::vector<PlannerSummary>& rows, int rep,
                            const std::string& command_line) {
  const PathBenchParams& bp = run.config.bench;
  std::ostringstream o;
  o << "# Path search comparison (paper Section V-A, Table \"Path search result comparison\")\n\n";
  o << "Produced by `" << command_line << "` (master seed " << run.seed << ", " << run.records.size()
    << " maps of " << bp.width << " x " << bp.height << " unit cells). Deterministic: the same command gives "
       "this file byte for byte.\n\n";

  // ---- representative map, in the paper's layout --------------------------
  struct PaperRow {
    const char* env;
    const char* planner;
    const char* length;
    const char* dist;
  };
  const PaperRow paper[] = {{"static", "rastar", "61.8", "2.83"},
                            {"static", "rastar-integrated", "-", "-"},
                            {"static", "astar", "59.5", "1"},
                            {"dynamic", "rastar", "65.25", "2.06"},
                            {"dynamic", "rastar-integrated", "-", "-"},
                            {"dynamic", "astar", "62.33", "0"},
                            {"dynamic", "dstar", "66.33", "0.5"}};
  if (rep >= 0) {
    const MapRecord& m = run.records[rep];
    o << "## Representative map (map " << m.index << ")\n\n";
    o << "Chosen by rule, not by which method looks best: among the maps on which every planner reached the "
         "goal in both environments and every dynamic episode triggered a block, the map whose static R-A*/A* "
         "length ratio is closest to the median of those maps' ratios (ties: lowest index). Start (" << m.map.start.x << ", " << m.map.start.y << "), goal (" << m.map.goal.x << ", "
      << m.map.goal.y << "), " << m.map.movable.size() << " movable block(s).\n\n";
    o << "| Scene | Method | Path length | Minimum safe distance | Collision steps | Paper: length | Paper: distance |\n";
    o << "|---|---|---:|---:|---:|---:|---:|\n";
    for (const PaperRow& p : paper) {
      const bool dyn = std::string(p.env) == "dynamic";
      const int slot = planner_slot(dyn ? pathbench_dynamic_planners() : pathbench_static_planners(), p.planner);
      const EpisodeResult& e = (dyn ? m.dynamics : m.statics)[slot];
      o << "| " << (dyn ? "Dynamic" : "Static") << " | " << display_name(p.planner) << " | " << num(e.length, 2)
        << " | " << num(e.min_dist, 2) << " | " << e.collision_steps << " | " << p.length << " | " << p.dist
        << " |\n";
    }
    o << "\n";
  }

  // ---- statistics over all maps -------------------------------------------
  o << "## Over all " << run.records.size() << " maps\n\n";
  o << "Mean, median and 95 % interval (2.5th-97.5th percentile, linear interpolation). Length is over the maps "
       "the planner reached the goal on (static: found a path); minimum distance over all maps (dynamic: also "
       "episodes cut off by the step cap). Length ratio: per map, planner / A* on the same map, over maps both "
       "reached. Distance ratio: mean distance / A*'s mean distance (a per-map ratio is undefined when A*'s "
       "distance is 0).\n\n";
  o << "| Env | Method | Reached | Length mean | median | 95 % interval | Min dist mean | median | 95 % interval | "
       "Collision rate | Length / A* mean | 95 % interval | Dist / A* (means) |\n";
  o << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : rows) {
    o << "| " << r.env << " | " << display_name(r.planner) << " | " << r.reached << "/" << r.maps << " | "
      << num(r.length.mean, 2) << " | " << num(r.length.median, 2) << " | " << interval(r.length) << " | "
      << num(r.min_dist.mean, 2) << " | " << num(r.min_dist.median, 2) << " | " << interval(r.min_dist) << " | "
      << num(100.0 * r.collision_rate, 1) << " % | " << num(r.length_ratio.mean, 3) << " | "
      << interval(r.length_ratio, 3) << " | " << num(r.min_dist_ratio_of_means, 2) << " |\n";
  }
  o << "\n";

  // ---- paper vs ours ---------------------------------------------------------
  const PlannerSummary* sr = find_row(rows, "static", "rastar");
  const PlannerSummary* sa = find_row(rows, "static", "astar");
  const PlannerSummary* si = find_row(rows, "static", "rastar-integrated");
  const PlannerSummary* dr = find_row(rows, "dynamic", "rastar");
  const PlannerSummary* di = find_row(rows, "dynamic", "rastar-integrated");
  const PlannerSummary* da = find_row(rows, "dynamic", "astar");
  const PlannerSummary* dd = find_row(rows, "dynamic", "dstar");
  o << "## Paper vs ours\n\n";
  o << "- **Static, length.** Paper: R-A* is 3.9 % longer than A* (61.8 vs 59.5) on its one map. Ours: "
    << num(100.0 * (sr->length_ratio.mean - 1.0), 1) << " % longer on average (median "
    << num(100.0 * (sr->length_ratio.median - 1.0), 1) << " %, 95 % of maps within "
    << num(100.0 * (sr->length_ratio.p025 - 1.0), 1) << " % to " << num(100.0 * (sr->length_ratio.p975 - 1.0), 1)
    << " %); the integrated mode " << num(100.0 * (si->length_ratio.mean - 1.0), 1) << " %.\n";
  o << "- **Static, distance to the high-risk blocks.** Paper: 2.83 vs 1 (ratio 2.83). Ours: "
    << num(sr->min_dist.mean, 2) << " vs " << num(sa->min_dist.mean, 2) << " on average (ratio "
    << num(sr->min_dist_ratio_of_means, 2) << "); integrated mode " << num(si->min_dist.mean, 2) << " (ratio "
    << num(si->min_dist_ratio_of_means, 2) << ").\n";
  o << "- **Dynamic.** Paper: R-A* 65.25 / 2.06, A* 62.33 / 0, D* 66.33 / 0.5 (length / distance). Ours (means): "
       "R-A* " << num(dr->length.mean, 2) << " / " << num(dr->min_dist.mean, 2) << ", integrated "
    << num(di->length.mean, 2) << " / " << num(di->min_dist.mean, 2) << ", A* " << num(da->length.mean, 2) << " / "
    << num(da->min_dist.mean, 2) << ", D* Lite " << num(dd->length.mean, 2) << " / " << num(dd->min_dist.mean, 2)
    << ". Collision rates: R-A* " << num(100.0 * dr->collision_rate, 1) << " %, integrated "
    << num(100.0 * di->collision_rate, 1) << " %, A* " << num(100.0 * da->collision_rate, 1) << " %, D* Lite "
    << num(100.0 * dd->collision_rate, 1) << " %.\n";
  int same_as_astar = 0, compared = 0;
  {
    const int r = planner_slot(pathbench_static_planners(), "rastar");
    const int a = planner_slot(pathbench_static_planners(), "astar");
    for (const MapRecord& m : run.records) {
      if (!m.statics[r].reached || !m.statics[a].reached) continue;
      ++compared;
      // Compared by length: equally short paths with different cells are common.
      if (m.statics[r].length <= m.statics[a].length * (1.0 + 1e-9)) ++same_as_astar;
    }
  }
  o << "- **How often R-A* changes the path.** In the static environment R-A* (paper mode) returns a path as "
       "short as A*'s (an optimal one) on " << same_as_astar << " of " << compared << " maps. In paper mode the risk enters f at the node "
       "only (errata item 7), not g: it reorders expansions but a path's cost is still its length, so a detour "
       "is taken only where it costs little; the integrated mode, which charges risk along every edge, detours "
       "more often and further.\n";
  const bool longer = sr->length_ratio.mean > 1.0;
  const bool farther = sr->min_dist.mean > sa->min_dist.mean;
  const bool safer = dr->collision_rate < da->collision_rate;
  o << "- **Direction of the effects.** Static R-A* is " << (longer ? "longer" : "not longer") << " than A* and keeps "
    << (farther ? "a larger" : "no larger") << " distance from the high-risk blocks; in the dynamic environment it "
    << (safer ? "collides less often" : "does not collide less often") << " than A*. "
    << (longer && farther && safer ? "These directions agree with the paper." : "At least one direction differs from the paper.")
    << "\n\n";
  o << "**Where the comparison is weak.** The paper reports one map, with no seed, density, start/goal rule, block "
       "placement, d_safe or planner weights, so the exact numbers cannot be reproduced; only the direction and "
       "rough size of the effects can be compared. Our distances are centre-to-centre between the path's cells "
       "and the blocks' cells (the paper's 1 and 2.83 = 2 sqrt 2 read this way); in the dynamic environment the "
       "block's position is fractional, which gives values like the paper's 0.5. Our dynamic experiment "
       "triggers the block on the executing agent's distance, where the paper says \"when a search node "
       "approaches\"; the agent replans every step with the block's current cells, so a collision means the "
       "block moved onto the agent's cell, which no planner here predicts except through R-A*'s risk. "
       "Our D* Lite plans on exactly A*'s graph, so its paths have A*'s optimal length whenever the two see the "
       "same world; the paper's D* being longer than A* is not expected from an optimal incremental planner. "
       "With k1 = " << num(run.config.risk.k1, 2) << " and the block speed |v| = "
    << num(std::hypot(bp.velocity_x, bp.velocity_y), 2) << " cells/step, the dynamic risk is exp(2 k1 |v|) = "
    << num(std::exp(2.0 * run.config.risk.k1 * std::hypot(bp.velocity_x, bp.velocity_y)), 2)
    << " times higher in front of a moving block than behind it (figure `risk_moving_2x2.png`).\n\n";

  // ---- setup -------------------------------------------------------------------
  o << "## Setup\n\n";
  o << "- Maps: exactly round(density x width x height) static (Type I) cells drawn uniformly among the cells "
       "that are neither within `clear_radius` (Chebyshev) of start/goal nor in a block; start uniform in the "
       "lower-left `corner_size` square `corner_margin` cells from the corner, goal in the mirrored upper-right "
       "square; an unsolvable map is redrawn (attempt counter in the random stream's purpose).\n";
  o << "- Movable high-risk blocks (Type III, class `" << bp.movable_class << "`): " << bp.movable_min << " to "
    << bp.movable_max << " blocks of " << bp.block_size << " x " << bp.block_size
    << " cells centred at start + t (goal - start) + s n, t in [" << num(bp.corridor_t_lo, 2) << ", "
    << num(bp.corridor_t_hi, 2) << "], s in [-" << num(bp.corridor_offset, 1) << ", " << num(bp.corridor_offset, 1)
    << "], n the normal of the start-goal line; independent of any planner.\n";
  o << "- Dynamic environment: a block starts moving at (" << num(bp.velocity_x, 2) << ", " << num(bp.velocity_y, 2)
    << ") cells per step when the agent's cell centre comes within d_safe = " << num(bp.d_safe, 2)
    << " of one of its cell centres; its exact offset accumulates, its occupied cells are its home cells shifted "
       "by the offset rounded to the nearest cell. Each step: plan, move one cell, trigger, blocks move; distance "
       "and collision are checked after the agent's move and after the blocks' move. R-A* sees a moving block as "
       "a Type II source with its velocity and steers with the directional factor; A* replans from scratch; "
       "D* Lite is repaired with update_cells and move_start. Step cap " << bp.step_cap << ".\n";
  o << "- R-A* risk map: one risk cell per map cell; one Type I source per static cell (half extent 0.5), one "
       "source per block (Type III standing, Type II moving).\n";
  o << "- Figures: `risk_static_5x5.png`, `risk_moving_2x2.png`, `risk_map_gradient.png`, `paths_static.png`, "
       "`paths_dynamic.png` (representative map).\n\n";
  o << "Parameters (all settable with `--set section.key=value`):\n\n```json\n" << run.config.to_json().dump(2)
    << "\n```\n";
  return o.str();
}

}  // namespace ranav
