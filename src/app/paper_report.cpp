#include "app/paper_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "app/paper_numbers.hpp"
#include "common/format.hpp"
#include "metrics/wilson.hpp"

namespace ranav {
namespace {


std::string pct(double fraction) { return fmt("%.1f", 100.0 * fraction); }

/// The planners of the paper's closed-loop table, in its order, then ours.
const std::vector<std::string>& closed_loop_planners() {
  static const std::vector<std::string> p{"ego", "ranav-rastar", "ranav", "astar", "dstar"};
  return p;
}

const std::vector<std::string>& paper_scenes() {
  static const std::vector<std::string> s{"scene1_urban", "scene2_outdoor"};
  return s;
}

std::string scene_title(const std::string& scenario) {
  if (scenario == "scene1_urban") return "Scene 1 (urban street, sudden-start pedestrians)";
  if (scenario == "scene2_outdoor") return "Scene 2 (outdoor, a pedestrian hidden behind a house)";
  return scenario;
}

std::string method_name(const std::string& planner) {
  if (planner == "ego") return "EGO-Planner (`ego`)";
  if (planner == "ranav-rastar") return "RA-Nav, only R-A* (`ranav-rastar`)";
  if (planner == "ranav") return "RA-Nav, full (`ranav`)";
  if (planner == "astar") return "A* (`astar`)";
  if (planner == "dstar") return "D* Lite (`dstar`)";
  return "`" + planner + "`";
}

const SummaryRow* find_row(const std::vector<SummaryRow>& rows, const std::string& scenario,
                           const std::string& planner) {
  for (const auto& r : rows)
    if (r.scenario == scenario && r.planner == planner) return &r;
  return nullptr;
}

const PaperClosedLoopRow* find_paper(const std::string& scenario, const std::string& planner) {
  for (const auto& r : paper_closed_loop())
    if (r.scenario == scenario && r.planner == planner) return &r;
  return nullptr;
}

std::string ci_text(const SummaryRow& r) {
  return pct(r.success_rate) + " % [" + pct(r.success_ci_low) + ", " + pct(r.success_ci_high) + "]";
}

/// Where the paper's success rate lies relative to our 95 % interval.
enum class Versus { Inside, Above, Below };
Versus versus(const SummaryRow& r, double paper_pct) {
  const double p = paper_pct / 100.0;
  if (p < r.success_ci_low) return Versus::Below;
  if (p > r.success_ci_high) return Versus::Above;
  return Versus::Inside;
}

/// Two success rates differ credibly when their Wilson intervals do not overlap.
bool credibly_different(const SummaryRow& a, const SummaryRow& b) {
  return a.success_ci_high < b.success_ci_low || b.success_ci_high < a.success_ci_low;
}

void path_section(std::ostringstream& md, const ReproduceReport& rep) {
  md << "## Path search (Section V-A, table \"Path search result comparison\")\n\n";
  md << "Folder `" << rep.pathsearch_dir << "/`: " << rep.maps
     << " random 50 x 50 maps; the full statistics, the representative map and the setup are in `"
     << rep.pathsearch_dir << "/pathsearch.md`. The paper reports one map; ours are means over all maps "
     << "(minimum distance to the high-risk blocks, centre to centre in cells).\n\n";
  md << "| Env | Method | Paper: length | Ours: length mean | Paper: min. distance | Ours: min. distance mean | "
        "Ours: collision rate |\n|---|---|---:|---:|---:|---:|---:|\n";
  const auto& rows = rep.pathsearch->rows;
  auto label = [](const std::string& p) {
    if (p == "rastar") return std::string("R-A* (paper mode)");
    if (p == "rastar-integrated") return std::string("R-A* (integrated mode)");
    if (p == "astar") return std::string("A*");
    return std::string("D* Lite");
  };
  for (const auto& r : rows) {
    const PaperPathRow* paper = nullptr;
    for (const auto& q : paper_path_search())
      if (q.env == r.env && q.planner == r.planner) paper = &q;
    md << "| " << r.env << " | " << label(r.planner) << " | " << (paper ? fmt("%.2f", paper->length) : "-")
       << " | " << fmt("%.2f", r.length.mean) << " | " << (paper ? fmt("%.2f", paper->min_dist) : "-") << " | "
       << fmt("%.2f", r.min_dist.mean) << " | " << pct(r.collision_rate) << " % |\n";
  }
  auto get = [&](const std::string& env, const std::string& planner) -> const PlannerSummary* {
    for (const auto& r : rows)
      if (r.env == env && r.planner == planner) return &r;
    return nullptr;
  };
  const PlannerSummary* sr = get("static", "rastar");
  const PlannerSummary* sa = get("static", "astar");
  const PlannerSummary* dr = get("dynamic", "rastar");
  const PlannerSummary* da = get("dynamic", "astar");
  const PlannerSummary* dd = get("dynamic", "dstar");
  md << "\n";
  if (sr && sa && dr && da && dd) {
    const double len_pct = 100.0 * (sr->length_ratio.mean - 1.0);
    const double dist_ratio = sr->min_dist_ratio_of_means;
    md << "**Where we agree and differ.** Static: the paper's R-A* path is 3.9 % longer than A*'s and keeps "
       << "2.83 times A*'s distance from the high-risk blocks; ours is " << fmt("%.1f", len_pct)
       << " % longer on average and keeps " << fmt("%.2f", dist_ratio) << " times the distance. ";
    const bool longer = len_pct > 0.0, farther = dist_ratio > 1.0;
    md << (longer && farther ? "The direction agrees (longer and farther); "
                             : "The direction does not agree with the paper's; ");
    md << (dist_ratio < 2.83 ? "the size of the effect is smaller than the paper's one map shows. "
                             : "the size of the effect is at least the paper's. ");
    md << "Dynamic: the paper's R-A* keeps 2.06 from the moving block where A* touches it (0) and D* keeps 0.5; "
       << "ours collide on " << pct(dr->collision_rate) << " % (R-A*), " << pct(da->collision_rate)
       << " % (A*) and " << pct(dd->collision_rate) << " % (D* Lite) of the maps. ";
    md << (dr->collision_rate < da->collision_rate && dr->collision_rate < dd->collision_rate
               ? "R-A* is the safest of the three, as in the paper. "
               : "R-A* is not the safest of the three here, unlike the paper. ");
    md << "The paper gives no seed, map density or block placement, so only the direction and rough size "
          "of the effects are comparable.\n\n";
  }
}

void closed_loop_table(std::ostringstream& md, const ReportBatch& b) {
  md << "| Scene | Method | Paper: success | Ours: success [Wilson 95 %] | collision | timeout | failure | "
        "error | crash | Paper: flight time (s) | Ours: flight time (s, n) |\n"
        "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& scene : paper_scenes()) {
    for (const auto& planner : closed_loop_planners()) {
      const SummaryRow* r = find_row(b.rows, scene, planner);
      if (!r) continue;
      const PaperClosedLoopRow* p = find_paper(scene, planner);
      md << "| " << scene << " | " << method_name(planner) << " | " << (p ? fmt("%.0f %%", p->success_pct) : "-")
         << " | " << ci_text(*r) << " | " << r->collision << " | " << r->timeout << " | " << r->failure << " | "
         << r->error << " | " << r->crash << " | " << (p ? fmt("%.2f", p->flight_s) : "-") << " | "
         << (r->flight_s_n ? fmt("%.2f", r->flight_s_mean) + " (" + std::to_string(r->flight_s_n) + ")" : "-")
         << " |\n";
    }
  }
  md << "\n";
}

void closed_loop_paragraph(std::ostringstream& md, const ReportBatch& b, const std::string& scene) {
  const SummaryRow* ego = find_row(b.rows, scene, "ego");
  const SummaryRow* ras = find_row(b.rows, scene, "ranav-rastar");
  const SummaryRow* ful = find_row(b.rows, scene, "ranav");
  if (!ego || !ras || !ful) return;
  md << "**" << scene_title(scene) << ".** ";
  const std::vector<std::pair<const SummaryRow*, std::string>> trio{
      {ego, "ego"}, {ras, "ranav-rastar"}, {ful, "ranav"}};
  std::vector<std::string> inside, above, below;
  for (const auto& [row, name] : trio) {
    const PaperClosedLoopRow* p = find_paper(scene, name);
    const std::string item = "`" + name + "` (paper " + fmt("%.0f", p->success_pct) + " %, ours " +
                             pct(row->success_rate) + " %)";
    switch (versus(*row, p->success_pct)) {
      case Versus::Inside: inside.push_back(item); break;
      case Versus::Above: above.push_back(item); break;
      case Versus::Below: below.push_back(item); break;
    }
  }
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? (i + 1 == v.size() ? " and " : ", ") : "") + v[i];
    return s;
  };
  if (!inside.empty()) md << "The paper's rate lies inside our 95 % interval for " << list(inside) << ". ";
  if (!below.empty()) md << "We measure credibly more success than the paper for " << list(below) << ". ";
  if (!above.empty()) md << "We measure credibly less success than the paper for " << list(above) << ". ";
  const bool ordered = ego->success_rate < ras->success_rate && ras->success_rate < ful->success_rate;
  md << (ordered ? "Our ordering is the paper's: EGO-Planner < only R-A* < full RA-Nav. "
                 : "Our ordering differs from the paper's EGO-Planner < only R-A* < full RA-Nav. ");
  md << (credibly_different(*ful, *ego)
             ? "Full RA-Nav's advantage over EGO-Planner is credible at this n (the intervals do not overlap). "
             : "Full RA-Nav's advantage over EGO-Planner is not credible at this n (the intervals overlap). ");
  md << (credibly_different(*ful, *ras) ? "The back-end's risk terms add a credible gain over only R-A*. "
                                        : "The gain of the back-end's risk terms over only R-A* is within "
                                          "the intervals. ");
  const PairedFlight pf = paired_flight_times(b.records, scene, {"ego", "ranav-rastar", "ranav"});
  if (pf.n > 0) {
    md << "On the " << pf.n << " trials all three completed, the mean flight time is " << fmt("%.2f", pf.mean_s[0])
       << " s (ego), " << fmt("%.2f", pf.mean_s[1]) << " s (only R-A*) and " << fmt("%.2f", pf.mean_s[2])
       << " s (full); ";
    const PaperClosedLoopRow* pe = find_paper(scene, "ego");
    const PaperClosedLoopRow* pr = find_paper(scene, "ranav");
    const bool paper_longer = pr->flight_s > pe->flight_s, ours_longer = pf.mean_s[2] > pf.mean_s[0];
    md << (paper_longer == ours_longer ? "the full planner flies longer than EGO-Planner, as in the paper ("
                                       : "unlike the paper, the full planner does not fly longer than EGO-Planner (")
       << fmt("%.2f", pr->flight_s) << " vs " << fmt("%.2f", pe->flight_s) << " s). ";
  } else {
    md << "No trial was completed by all three, so no paired flight time. ";
  }
  md << "\n\n";
}

// Sample-weighted type accuracy of `planner`'s perception on `scene` (the
// records' `perception` objects); NaN without samples.
double type_accuracy(const ReportBatch& b, const std::string& scene, const std::string& planner) {
  double hit = 0.0, n = 0.0;
  for (const auto& r : b.records) {
    if (r.scenario != scene || r.planner != planner) continue;
    const auto it = r.extra.find("perception");
    if (it == r.extra.end() || !it->is_object()) continue;
    const double k = it->value("type_samples", 0.0);
    hit += k * it->value("type_accuracy", 0.0);
    n += k;
  }
  return n > 0.0 ? hit / n : std::nan("");
}

void noise_section(std::ostringstream& md, const ReproduceReport& rep) {
  const bool learned = !rep.learned.dir.empty();
  if (rep.noise.empty() && !learned) return;
  // One column per perception: the simulator's labels, LMSCNet's, confused labels.
  struct Column {
    std::string title;
    const ReportBatch* batch;
  };
  std::vector<Column> cols{{"clean labels", &rep.closed_loop}};
  if (learned) cols.push_back({"LMSCNet", &rep.learned});
  for (const auto& n : rep.noise) cols.push_back({pct(n.confusion) + " % confusion", &n.batch});

  md << "## Robustness to imperfect semantics (learned perception, label noise)\n\n";
  md << "The paper's simulation used the simulator's semantic classes. Here the two planners that read semantics "
        "fly the same trials (same seeds) with imperfect ones; EGO-Planner, A* and D* Lite do not read labels "
        "and keep their clean rates.";
  if (learned)
    md << " **LMSCNet** (`" << rep.learned.dir << "/`): every LiDAR hit's class comes from the semantic grid "
       << "the network (`" << rep.learned_model << "`) completes from a simulated 3-D LiDAR scan at the robot's "
       << "altitude, once per second (`perception_mode=lmscnet`); nothing reads the simulator's labels.";
  if (!rep.noise.empty()) {
    md << " **Confusion**: every hit's label is confused with the given probability (every class; a confused "
          "label becomes a uniformly drawn other class), folders ";
    for (size_t i = 0; i < rep.noise.size(); ++i) md << (i ? ", " : "") << "`" << rep.noise[i].batch.dir << "/`";
    md << ".";
  }
  md << " The type accuracy is the share of matched object-frames whose perceived obstacle type (I, II, III) is "
        "the true one.\n\n| Scene | Method |";
  for (const auto& c : cols) md << " " << c.title << " |";
  md << "\n|---|---|";
  for (size_t i = 0; i < cols.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& scene : paper_scenes()) {
    for (const std::string planner : {"ranav-rastar", "ranav"}) {
      if (!find_row(rep.closed_loop.rows, scene, planner)) continue;
      md << "| " << scene << " | " << method_name(planner) << " |";
      for (const auto& c : cols) {
        const SummaryRow* r = find_row(c.batch->rows, scene, planner);
        md << " " << (r ? ci_text(*r) : "-") << " |";
      }
      md << "\n| | type accuracy |";
      for (const auto& c : cols) {
        const double a = type_accuracy(*c.batch, scene, planner);
        md << " " << (std::isnan(a) ? "-" : fmt("%.3f", a)) << " |";
      }
      md << "\n";
    }
  }
  md << "\n";
  for (const auto& scene : paper_scenes()) {
    const SummaryRow* ego = find_row(rep.closed_loop.rows, scene, "ego");
    const SummaryRow* clean = find_row(rep.closed_loop.rows, scene, "ranav");
    if (!ego || !clean) continue;
    const double gain = clean->success_rate - ego->success_rate;
    const auto versus = [](double g) { return pct(std::abs(g)) + (g < 0.0 ? " points below" : " points above"); };
    md << "**" << scene_title(scene) << ".** With clean labels, full RA-Nav is " << versus(gain) << " EGO-Planner";
    for (size_t i = 1; i < cols.size(); ++i) {
      const SummaryRow* r = find_row(cols[i].batch->rows, scene, "ranav");
      if (!r) continue;
      const double g = r->success_rate - ego->success_rate;
      md << "; with " << cols[i].title << " " << versus(g);
      if (gain > 0.0) md << " (" << fmt("%.0f", 100.0 * g / gain) << " % of the advantage kept)";
    }
    md << ".\n\n";
  }
}

std::string signed_change(const PairedChange& c) {
  const int d = c.won - c.lost;
  return (d > 0 ? "+" : "") + std::to_string(d) + " (" + std::to_string(c.won) + " won, " + std::to_string(c.lost) +
         " lost)";
}

void ablation_table(std::ostringstream& md, const ReproduceReport& rep) {
  md << "| Change from the default | Method |";
  for (const auto& scene : paper_scenes()) md << " " << scene << " | change |";
  md << "\n|---|---|";
  for (size_t i = 0; i < paper_scenes().size(); ++i) md << "---|---:|";
  md << "\n";
  for (const auto& a : rep.ablation) {
    for (const auto& planner : a.planners) {
      md << "| " << a.what << " | `" << planner << "` |";
      for (const auto& scene : paper_scenes()) {
        const SummaryRow* base = find_row(rep.closed_loop.rows, scene, planner);
        const SummaryRow* r = find_row(a.batch.rows, scene, planner);
        if (!base || !r) {
          md << " - | - |";
          continue;
        }
        md << " " << ci_text(*r) << " | "
           << signed_change(paired_change(rep.closed_loop.records, a.batch.records, scene, planner)) << " |";
      }
      md << "\n";
    }
  }
  md << "\n";
}

// One paragraph per scene: every change that moved a planner by at least
// `kNoticed` trials, largest first, read from the paired records.
void ablation_paragraph(std::ostringstream& md, const ReproduceReport& rep, const std::string& scene) {
  constexpr int kNoticed = 2;
  struct Moved {
    std::string text;
    int by;
  };
  std::vector<Moved> moved;
  for (const auto& a : rep.ablation)
    for (const auto& planner : a.planners) {
      const PairedChange c = paired_change(rep.closed_loop.records, a.batch.records, scene, planner);
      if (c.n > 0 && std::abs(c.won - c.lost) >= kNoticed)
        moved.push_back({a.what + " moves `" + planner + "` by " + signed_change(c), c.won - c.lost});
    }
  std::stable_sort(moved.begin(), moved.end(),
                   [](const Moved& x, const Moved& y) { return std::abs(x.by) > std::abs(y.by); });
  md << "**" << scene_title(scene) << ".** ";
  if (moved.empty()) md << "No change moves any planner by " << kNoticed << " trials or more.";
  for (size_t i = 0; i < moved.size(); ++i) {
    std::string text = moved[i].text;
    if (i == 0) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
    md << (i ? "; " : "") << text;
  }
  md << (moved.empty() ? "" : ".") << " Changes are net trials (successes only with the change minus successes "
     << "only without it, same trials).\n\n";
}

void ablation_section(std::ostringstream& md, const ReproduceReport& rep) {
  if (rep.ablation.empty()) return;
  md << "## Reaction and the idealisations of EGO-Planner (ablation)\n\n";
  md << "The closed-loop table above flies with the reaction preset `" << rep.reaction
     << "` (docs/reaction.md: sensor and planning latency, the attitude loop's lag and jerk limit). Each row "
        "below reruns the same trials with one change from that configuration, in folder `ablation/`; "
        "\"change\" is the net number of trials gained against the table above on the same trials "
        "(won: succeed only with the change; lost: only without it).\n\n";
  ablation_table(md, rep);
  for (const auto& scene : paper_scenes()) ablation_paragraph(md, rep, scene);
}

void figures_section(std::ostringstream& md, const ReproduceReport& rep) {
  if (rep.figures.empty()) return;
  md << "## Figures\n\n";
  for (const auto& f : rep.figures) md << "![" << f.caption << "](" << f.path << ")\n\n*" << f.caption << "*\n\n";
}

void timings_section(std::ostringstream& md, const ReproduceReport& rep) {
  md << kReportTimingsHeading << "\n\n";
  md << "Measured on the machine that ran the command, with `--jobs " << rep.jobs << "`; they change from run "
     << "to run and are the only part of this report that does.\n\n";
  md << "**Planning time** per planning call that ran a search or an optimisation (the execution checks "
        "between them are left out), thread CPU time in ms pooled over the trials, beside the paper's (another "
        "machine and a 3-D map, so only the ratio to EGO-Planner compares). Mapping and perception (the "
        "occupancy map, clustering, tracking: `Planner::integrate`, once per scan) are outside it, as in the "
        "papers; their mean per scan is the last column:\n\n";
  md << "| Scene | Method | calls | mean | p50 | p99 | max | Paper | Ours / EGO (p50) | Paper / EGO | "
        "perception per scan (mean) |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& scene : paper_scenes()) {
    const SummaryRow* ego = find_row(rep.closed_loop.rows, scene, "ego");
    const PaperClosedLoopRow* pego = find_paper(scene, "ego");
    for (const auto& planner : closed_loop_planners()) {
      const SummaryRow* t = find_row(rep.closed_loop.rows, scene, planner);
      if (!t || t->replan_calls == 0) continue;
      const PaperClosedLoopRow* p = find_paper(scene, planner);
      double integrate_sum = 0.0;
      int integrate_n = 0;
      for (const auto& r : rep.closed_loop.records) {
        if (r.scenario != scene || r.planner != planner) continue;
        auto it = r.extra.find("integrate_ms_mean");
        if (it == r.extra.end() || !it->is_number()) continue;
        integrate_sum += it->get<double>();
        ++integrate_n;
      }
      md << "| " << scene << " | `" << planner << "` | " << t->replan_calls << " | " << fmt("%.3f", t->replan_ms_mean)
         << " | " << fmt("%.3f", t->replan_ms_p50) << " | " << fmt("%.3f", t->replan_ms_p99) << " | "
         << fmt("%.3f", t->replan_ms_max) << " | " << (p ? fmt("%.3f", p->plan_ms) : "-") << " | "
         << (ego && ego->replan_ms_p50 > 0.0 ? fmt("%.2f", t->replan_ms_p50 / ego->replan_ms_p50) : "-") << " | "
         << (p && pego ? fmt("%.2f", p->plan_ms / pego->plan_ms) : "-") << " | "
         << (integrate_n ? fmt("%.3f", integrate_sum / integrate_n) : "-") << " |\n";
    }
  }
  md << "\n**Simulation speed**: simulated seconds per CPU second of the whole trial (world, sensing, "
        "perception, planning, control), per planner over both scenes:\n\n| Method | trials | simulated s | CPU s "
        "| simulated s / CPU s |\n|---|---:|---:|---:|---:|\n";
  const auto speed_row = [&md](const std::vector<TrialRecord>& records, const std::string& planner,
                               const std::string& label) {
    double sim = 0.0, cpu = 0.0;
    int n = 0;
    for (const auto& r : records) {
      if (r.planner != planner) continue;
      auto it = r.extra.find("trial_cpu_ms");
      if (it == r.extra.end() || !it->is_number()) continue;
      sim += r.flight_s;
      cpu += it->get<double>() / 1e3;
      ++n;
    }
    if (n == 0) return;
    md << "| " << label << " | " << n << " | " << fmt("%.1f", sim) << " | " << fmt("%.2f", cpu) << " | "
       << (cpu > 0.0 ? fmt("%.1f", sim / cpu) : "-") << " |\n";
  };
  for (const auto& planner : closed_loop_planners()) speed_row(rep.closed_loop.records, planner, "`" + planner + "`");
  for (const std::string planner : {"ranav-rastar", "ranav"})
    speed_row(rep.learned.records, planner, "`" + planner + "`, LMSCNet perception (3-D LiDAR and network included)");
  md << "\n**The command**: ";
  for (size_t i = 0; i < rep.stages.size(); ++i)
    md << (i ? ", " : "") << rep.stages[i].name << " " << fmt("%.1f", rep.stages[i].wall_s) << " s";
  md << "; total " << fmt("%.1f", rep.total_wall_s) << " s wall, " << fmt("%.1f", rep.process_cpu_s)
     << " s CPU, peak resident memory " << fmt("%.0f", command_peak_rss_mb(rep))
     << " MB (both processes: the learned-perception trials' " << fmt("%.0f", rep.learned_process_peak_mb)
     << " MB beside this process's " << fmt("%.0f", rep.learned_process_rss_beside_mb) << " MB; this process's own peak "
     << fmt("%.0f", rep.peak_rss_mb) << " MB).\n";
}

}  // namespace

double command_peak_rss_mb(const ReproduceReport& report) {
  return std::max(report.peak_rss_mb, report.learned_process_peak_mb + report.learned_process_rss_beside_mb);
}

PairedChange paired_change(const std::vector<TrialRecord>& base, const std::vector<TrialRecord>& variant,
                           const std::string& scenario, const std::string& planner) {
  std::map<int, bool> base_success;
  for (const auto& r : base)
    if (r.scenario == scenario && r.planner == planner) base_success[r.trial] = r.outcome == Outcome::Success;
  PairedChange c;
  for (const auto& r : variant) {
    if (r.scenario != scenario || r.planner != planner) continue;
    const auto it = base_success.find(r.trial);
    if (it == base_success.end()) continue;
    ++c.n;
    const bool ok = r.outcome == Outcome::Success;
    c.won += ok && !it->second;
    c.lost += !ok && it->second;
  }
  return c;
}

PairedFlight paired_flight_times(const std::vector<TrialRecord>& records, const std::string& scenario,
                                 const std::vector<std::string>& planners) {
  std::map<int, std::map<std::string, double>> by_trial;
  for (const auto& r : records)
    if (r.scenario == scenario && r.outcome == Outcome::Success)
      by_trial[r.trial][r.planner] = r.flight_s;
  PairedFlight out;
  out.mean_s.assign(planners.size(), 0.0);
  for (const auto& [trial, flights] : by_trial) {
    bool all = true;
    for (const auto& p : planners) all = all && flights.count(p);
    if (!all) continue;
    ++out.n;
    for (size_t i = 0; i < planners.size(); ++i) out.mean_s[i] += flights.at(planners[i]);
  }
  if (out.n > 0)
    for (double& m : out.mean_s) m /= out.n;
  return out;
}

std::string reproduce_report_markdown(const ReproduceReport& rep) {
  std::ostringstream md;
  md << "# RA-Nav Bench: the paper's experiments, reproduced\n\n";
  md << "Written by `" << rep.command << "` (master seed " << rep.seed << ", " << rep.trials
     << " trials per scene and planner, " << rep.maps << " path-search maps). The same command on the same "
     << "build rewrites this file byte for byte up to the section \"Timings\"; `--jobs` changes nothing but "
     << "the timings. Each folder below holds the records (`trials.jsonl`), `summary.csv`, `table.md`, "
     << "`failure_analysis.md` and `provenance.json` (build, host, configuration and its hash).\n\n";
  md << "Success rates carry Wilson 95 % intervals. With " << rep.trials
     << " trials, two rates must differ by roughly 20 points before the difference is credible; "
     << "\"credible\" below means the two intervals do not overlap.\n\n";
  if (rep.pathsearch) path_section(md, rep);
  md << "## Closed loop (Section VI, table \"Comparison of success rate, planning time and flight time\")\n\n";
  md << "Folder `" << rep.closed_loop.dir << "/`. Planners fly on what their sensor saw (2-D LiDAR, "
     << "clustering, tracking, classification), never on ground truth. Flight time is over successful trials "
     << "only (n beside it); the paired comparison over trials all three paper planners completed is in the "
     << "paragraphs. A* and D* Lite are not in the paper's table. Planning times are timings and are in the "
     << "last section.\n\n";
  closed_loop_table(md, rep.closed_loop);
  for (const auto& scene : paper_scenes()) closed_loop_paragraph(md, rep.closed_loop, scene);
  noise_section(md, rep);
  ablation_section(md, rep);
  figures_section(md, rep);
  timings_section(md, rep);
  return md.str();
}

}  // namespace ranav
