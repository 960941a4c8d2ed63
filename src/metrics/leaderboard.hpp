// The suite's leaderboard (docs/suite.md): per planner, success overall, per
// family and per difficulty band with Wilson intervals; against a reference
// planner on the same trials, the exact McNemar test, a cluster bootstrap
// interval over scenes for the difference in success and for the flight-time
// difference over jointly successful trials; what it collided with; how it
// flew (the records' path_ratio, time_ratio, jerk_sq_integral and
// lateral_reversals_per_10m over its successful trials).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "metrics/paired_stats.hpp"
#include "metrics/trial_record.hpp"
#include "metrics/wilson.hpp"

namespace ranav {

/// What the leaderboard groups a scene by (from its `generator` block; "-"
/// for a scene that has none).
struct SceneInfo {
  std::string family = "-";
  std::string band = "-";         // blind-flight band: hard, medium, easy
  std::string margin_band = "-";  // reaction-margin band: negative, short, long, none
};

struct LeaderboardParams {
  std::string reference = "ego";
  int resamples = 2000;  // bootstrap resamples of each interval
  uint64_t seed = 1;     // the bootstrap's stream
  std::vector<std::string> family_order;  // families in this order, any others after, sorted
};

/// One planner over one group of scenes.
struct GroupStats {
  int trials = 0, success = 0;
  Interval ci;                      // Wilson 95 % of success / trials
  int b = 0, c = 0;                 // this succeeds and the reference fails / the reverse
  double mcnemar_p = 1.0;
  PairedDifference success_diff;    // this - reference, in success fraction
  PairedDifference flight_diff;     // this - reference, flight_s over jointly successful trials
};

struct CollisionCount {
  std::string hit_class;
  bool was_standing = false;
  int count = 0;
};

/// Medians (and the reversals' mean and maximum) over successful trials.
struct FlightSummary {
  int n = 0;
  double path_ratio = 0.0, time_ratio = 0.0, jerk_sq_integral = 0.0;
  double reversals_per_10m_mean = 0.0, reversals_per_10m_max = 0.0;
};

struct PlannerBoard {
  std::string planner;
  GroupStats overall;
  std::map<std::string, GroupStats> family, band, margin_band;
  std::vector<CollisionCount> collisions;  // by class, standing first
  int timeouts = 0, failures = 0, errors = 0, crashes = 0;
  FlightSummary flew;
};

struct Leaderboard {
  LeaderboardParams params;
  int scenes = 0;
  std::vector<PlannerBoard> planners;  // ranked: overall success, then name
  std::vector<std::string> families, bands, margin_bands;  // the groups present, in report order
};

/// Builds the leaderboard. Throws InputError when the records hold a sweep
/// (params), lack the reference planner, or a planner's trials are not the
/// reference's (the comparison is paired).
Leaderboard make_leaderboard(const std::vector<TrialRecord>& records,
                             const std::map<std::string, SceneInfo>& scenes, const LeaderboardParams& params);

/// leaderboard.md: the tables, with how to read them.
std::string leaderboard_markdown(const Leaderboard& board);

/// leaderboard.csv: one row per planner x group (overall, family, band, margin_band).
std::string leaderboard_csv(const Leaderboard& board);

}  // namespace ranav
