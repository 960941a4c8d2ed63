// leaderboard.md and leaderboard.csv of a Leaderboard.
#include <cmath>
#include <sstream>

#include "common/format.hpp"
#include "metrics/leaderboard.hpp"

namespace ranav {

namespace {

/// What was hit; for a person also whether it had been standing (a building
/// or the bounds never moved, so the flag says nothing about them).
std::string collision_label(const CollisionCount& c) {
  if (c.hit_class != "person") return c.hit_class;
  return c.hit_class + (c.was_standing ? " (standing)" : " (moving)");
}


std::string rate_cell(const GroupStats& g) {
  if (g.trials == 0) return "-";
  return fmt("%.1f %%", 100.0 * g.success / g.trials) + " [" + fmt("%.1f", 100.0 * g.ci.low) + ", " +
         fmt("%.1f", 100.0 * g.ci.high) + "]";
}

std::string p_text(double p) { return p < 1e-4 ? "< 0.0001" : fmt("%.4f", p); }

std::string diff_cell(const PairedDifference& d, double scale, const char* f) {
  if (!d.defined()) return "-";
  return fmt(f, scale * d.estimate) + " [" + fmt(f, scale * d.low) + ", " + fmt(f, scale * d.high) + "]";
}

/// One table of success per group with the McNemar p against the reference.
void group_table(std::ostringstream& md, const Leaderboard& b, const std::vector<std::string>& groups,
                 std::map<std::string, GroupStats> PlannerBoard::*member) {
  md << "| planner |";
  for (const auto& g : groups) md << " " << g << " |";
  md << "\n|---|";
  for (size_t i = 0; i < groups.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& pb : b.planners) {
    md << "| `" << pb.planner << "` |";
    for (const auto& g : groups) {
      const GroupStats& s = (pb.*member).at(g);
      md << " " << rate_cell(s);
      if (pb.planner != b.params.reference) md << " (p " << p_text(s.mcnemar_p) << ")";
      md << " |";
    }
    md << "\n";
  }
  md << "| trials |";
  for (const auto& g : groups) md << " " << (b.planners.front().*member).at(g).trials << " |";
  md << "\n\n";
}

}  // namespace

std::string leaderboard_markdown(const Leaderboard& b) {
  std::ostringstream md;
  const std::string& ref = b.params.reference;
  md << "# Leaderboard\n\n"
     << b.planners.size() << " planners, " << b.scenes << " scenes, " << b.planners.front().overall.trials
     << " trials per planner; every planner flew the same trials (same scene, same trial index, same draws).\n"
     << "Success with its Wilson 95 % interval. Against the reference `" << ref
     << "`: b = trials this planner survives and the reference does not, c = the reverse; McNemar's exact "
     << "two-sided p from b and c; the difference in success and the flight-time difference over the trials "
     << "both survived, each with a " << b.params.resamples
     << "-resample percentile bootstrap over scenes (scenes, not trials, are the independent units: the "
     << "trials of one scene share its geometry).\n\n";
  md << "## Overall\n\n"
     << "| rank | planner | success [95 %] | b / c vs `" << ref << "` | McNemar p | Δ success, points [95 %] | "
     << "Δ flight time, s [95 %] (pairs) |\n|---:|---|---|---|---|---|---|\n";
  int rank = 1;
  for (const auto& pb : b.planners) {
    const GroupStats& g = pb.overall;
    const bool is_ref = pb.planner == ref;
    md << "| " << rank++ << " | `" << pb.planner << "` | " << rate_cell(g) << " | "
       << (is_ref ? "-" : std::to_string(g.b) + " / " + std::to_string(g.c)) << " | "
       << (is_ref ? "-" : p_text(g.mcnemar_p)) << " | " << (is_ref ? "-" : diff_cell(g.success_diff, 100.0, "%+.1f"))
       << " | " << (is_ref ? "-" : diff_cell(g.flight_diff, 1.0, "%+.2f") + " (" + std::to_string(g.flight_diff.pairs) + ")")
       << " |\n";
  }
  md << "\n## By family\n\nSuccess [95 %] (McNemar p against `" << ref << "`).\n\n";
  group_table(md, b, b.families, &PlannerBoard::family);
  md << "## By difficulty band\n\nBy the blind-flight success of the scene (`straight`, which never reacts): "
     << "hard below 30 %, medium below 70 %, easy otherwise (docs/suite.md).\n\n";
  group_table(md, b, b.bands, &PlannerBoard::band);
  md << "## By reaction-margin band\n\nBy the scene's smallest reaction margin for a robot on the straight line: "
     << "negative, short (below 1.5 m), long, none (no starter).\n\n";
  group_table(md, b, b.margin_bands, &PlannerBoard::margin_band);
  md << "## What went wrong\n\nCollisions by what was hit and whether it had been standing (a sudden start hit "
     << "before it walked or within the standing window after), and the other unsuccessful outcomes.\n\n"
     << "| planner | collisions | timeout | failure | error | crash |\n|---|---|---:|---:|---:|---:|\n";
  for (const auto& pb : b.planners) {
    std::string hits;
    for (const auto& c : pb.collisions)
      hits += (hits.empty() ? "" : ", ") + collision_label(c) + " " + std::to_string(c.count);
    md << "| `" << pb.planner << "` | " << (hits.empty() ? "none" : hits) << " | " << pb.timeouts << " | "
       << pb.failures << " | " << pb.errors << " | " << pb.crashes << " |\n";
  }
  md << "\n## How it flew\n\nOver each planner's successful trials: path length over the straight-line distance "
     << "and flight time over the minimum time under the limits (medians), the integral of squared jerk "
     << "(median, m²/s⁵), lateral reversals per 10 m (sign changes of the velocity across the start-goal "
     << "line outside the dead band; mean and maximum).\n\n"
     << "| planner | successes | path / line | time / minimum | ∫ jerk² | reversals per 10 m (mean, max) |\n"
     << "|---|---:|---:|---:|---:|---|\n";
  for (const auto& pb : b.planners) {
    const FlightSummary& f = pb.flew;
    md << "| `" << pb.planner << "` | " << f.n << " | " << fmt("%.3f", f.path_ratio) << " | "
       << fmt("%.3f", f.time_ratio) << " | " << fmt("%.0f", f.jerk_sq_integral) << " | "
       << fmt("%.2f", f.reversals_per_10m_mean) << ", " << fmt("%.2f", f.reversals_per_10m_max) << " |\n";
  }
  return md.str();
}

std::string leaderboard_csv(const Leaderboard& b) {
  std::ostringstream csv;
  csv << "planner,group_kind,group,trials,success,success_rate,ci_low,ci_high,b,c,mcnemar_p,"
         "success_diff,success_diff_low,success_diff_high,flight_diff_s,flight_diff_low,flight_diff_high,"
         "flight_pairs\n";
  auto row = [&](const std::string& planner, const char* kind, const std::string& group, const GroupStats& g) {
    csv << planner << "," << kind << "," << group << "," << g.trials << "," << g.success << ","
        << fmt("%.6g", g.trials ? static_cast<double>(g.success) / g.trials : 0.0) << "," << fmt("%.6g", g.ci.low)
        << "," << fmt("%.6g", g.ci.high) << "," << g.b << "," << g.c << "," << fmt("%.6g", g.mcnemar_p) << ","
        << fmt("%.6g", g.success_diff.estimate) << "," << fmt("%.6g", g.success_diff.low) << ","
        << fmt("%.6g", g.success_diff.high) << "," << fmt("%.6g", g.flight_diff.estimate) << ","
        << fmt("%.6g", g.flight_diff.low) << "," << fmt("%.6g", g.flight_diff.high) << "," << g.flight_diff.pairs
        << "\n";
  };
  for (const auto& pb : b.planners) {
    row(pb.planner, "overall", "all", pb.overall);
    for (const auto& [g, s] : pb.family) row(pb.planner, "family", g, s);
    for (const auto& [g, s] : pb.band) row(pb.planner, "band", g, s);
    for (const auto& [g, s] : pb.margin_band) row(pb.planner, "margin_band", g, s);
  }
  return csv.str();
}

}  // namespace ranav
