#include "metrics/leaderboard.hpp"

#include <algorithm>
#include <set>
#include <tuple>

#include "common/error.hpp"

namespace ranav {

namespace {

/// The records of one planner by (scenario, trial).
using TrialMap = std::map<std::pair<std::string, int>, const TrialRecord*>;

double extra_number(const TrialRecord& r, const char* key) {
  auto it = r.extra.find(key);
  return it != r.extra.end() && it->is_number() ? it->get<double>() : 0.0;
}

/// Which group of `kind` scenario `name` falls in.
using GroupOf = std::string (*)(const SceneInfo&);
std::string family_of(const SceneInfo& s) { return s.family; }
std::string band_of(const SceneInfo& s) { return s.band; }
std::string margin_band_of(const SceneInfo& s) { return s.margin_band; }

const SceneInfo& info(const std::map<std::string, SceneInfo>& scenes, const std::string& name) {
  static const SceneInfo kNone;
  auto it = scenes.find(name);
  return it == scenes.end() ? kNone : it->second;
}

/// `planner`'s statistics over the scenes where `in_group` holds, paired with `reference`.
template <class InGroup>
GroupStats group_stats(const TrialMap& mine, const TrialMap& ref, InGroup in_group, const LeaderboardParams& p) {
  GroupStats g;
  std::map<std::string, std::vector<double>> success_d, flight_d;  // per scene
  for (const auto& [key, r] : mine) {
    if (!in_group(key.first)) continue;
    const TrialRecord& q = *ref.at(key);
    const bool a = r->outcome == Outcome::Success, b = q.outcome == Outcome::Success;
    ++g.trials;
    g.success += a;
    g.b += a && !b;
    g.c += !a && b;
    success_d[key.first].push_back(static_cast<double>(a) - static_cast<double>(b));
    auto& f = flight_d[key.first];
    if (a && b) f.push_back(r->flight_s - q.flight_s);
  }
  g.ci = wilson_interval(g.success, g.trials);
  g.mcnemar_p = mcnemar_exact_p(g.b, g.c);
  auto clusters = [](const std::map<std::string, std::vector<double>>& m) {
    std::vector<std::vector<double>> out;
    for (const auto& [scene, d] : m) out.push_back(d);
    return out;
  };
  g.success_diff = cluster_bootstrap_mean(clusters(success_d), p.resamples, p.seed);
  g.flight_diff = cluster_bootstrap_mean(clusters(flight_d), p.resamples, p.seed);
  return g;
}

double median(std::vector<double> v) { return v.empty() ? 0.0 : percentile(std::move(v), 50); }

FlightSummary flight_summary(const TrialMap& mine) {
  FlightSummary f;
  std::vector<double> path, time, jerk, rev;
  for (const auto& [key, r] : mine) {
    if (r->outcome != Outcome::Success) continue;
    path.push_back(extra_number(*r, "path_ratio"));
    time.push_back(extra_number(*r, "time_ratio"));
    jerk.push_back(extra_number(*r, "jerk_sq_integral"));
    rev.push_back(extra_number(*r, "lateral_reversals_per_10m"));
  }
  f.n = static_cast<int>(rev.size());
  f.path_ratio = median(path);
  f.time_ratio = median(time);
  f.jerk_sq_integral = median(jerk);
  for (const double x : rev) f.reversals_per_10m_mean += x / f.n;
  f.reversals_per_10m_max = rev.empty() ? 0.0 : *std::max_element(rev.begin(), rev.end());
  return f;
}

void count_outcomes(const TrialMap& mine, PlannerBoard& pb) {
  std::map<std::pair<std::string, bool>, int> hits;
  for (const auto& [key, r] : mine) {
    switch (r->outcome) {
      case Outcome::Collision: ++hits[{r->collided_class, !r->collided_was_standing}]; break;
      case Outcome::Timeout: ++pb.timeouts; break;
      case Outcome::Failure: ++pb.failures; break;
      case Outcome::Error: ++pb.errors; break;
      case Outcome::Crash: ++pb.crashes; break;
      case Outcome::Success: break;
    }
  }
  // Keyed by "not standing" so that standing comes first within a class.
  for (const auto& [k, n] : hits) pb.collisions.push_back({k.first, !k.second, n});
}

/// The groups present, in `order` first, the rest sorted.
std::vector<std::string> ordered(const std::set<std::string>& present, const std::vector<std::string>& order) {
  std::vector<std::string> out;
  for (const auto& o : order)
    if (present.count(o)) out.push_back(o);
  for (const auto& p : present)
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  return out;
}

}  // namespace

Leaderboard make_leaderboard(const std::vector<TrialRecord>& records,
                             const std::map<std::string, SceneInfo>& scenes, const LeaderboardParams& params) {
  Leaderboard board;
  board.params = params;
  std::map<std::string, TrialMap> by_planner;
  std::set<std::string> scene_names, fams, bands, margins;
  for (const auto& r : records) {
    if (r.extra.contains("params") && !r.extra["params"].empty())
      throw InputError("record " + record_key(r) + ": a sweep's results (swept params); the leaderboard ranks planners at one parameter set");
    if (!by_planner[r.planner].emplace(std::make_pair(r.scenario, r.trial), &r).second)
      throw InputError("record " + record_key(r) + " appears twice");
    scene_names.insert(r.scenario);
    const SceneInfo& s = info(scenes, r.scenario);
    fams.insert(s.family);
    bands.insert(s.band);
    margins.insert(s.margin_band);
  }
  auto ref = by_planner.find(params.reference);
  if (ref == by_planner.end()) throw InputError("the reference planner '" + params.reference + "' has no records");
  for (const auto& [name, trials] : by_planner) {
    const bool same = trials.size() == ref->second.size() &&
                      std::equal(trials.begin(), trials.end(), ref->second.begin(),
                                 [](const auto& a, const auto& b) { return a.first == b.first; });
    if (!same)
      throw InputError("planner '" + name + "' was not flown on exactly the trials of the reference '" +
                       params.reference + "': the comparison needs paired trials");
  }
  board.scenes = static_cast<int>(scene_names.size());
  board.families = ordered(fams, params.family_order);
  board.bands = ordered(bands, {"hard", "medium", "easy"});
  board.margin_bands = ordered(margins, {"negative", "short", "long", "none"});
  for (const auto& [name, trials] : by_planner) {
    PlannerBoard pb;
    pb.planner = name;
    pb.overall = group_stats(trials, ref->second, [](const std::string&) { return true; }, params);
    const std::pair<std::map<std::string, GroupStats>*, GroupOf> kinds[] = {
        {&pb.family, family_of}, {&pb.band, band_of}, {&pb.margin_band, margin_band_of}};
    for (const auto& [target, of] : kinds) {
      std::set<std::string> groups;
      for (const auto& s : scene_names) groups.insert(of(info(scenes, s)));
      for (const auto& g : groups)
        (*target)[g] = group_stats(
            trials, ref->second, [&, of = of](const std::string& s) { return of(info(scenes, s)) == g; }, params);
    }
    count_outcomes(trials, pb);
    pb.flew = flight_summary(trials);
    board.planners.push_back(std::move(pb));
  }
  std::sort(board.planners.begin(), board.planners.end(), [](const PlannerBoard& a, const PlannerBoard& b) {
    const double ra = a.overall.trials ? static_cast<double>(a.overall.success) / a.overall.trials : 0.0;
    const double rb = b.overall.trials ? static_cast<double>(b.overall.success) / b.overall.trials : 0.0;
    return std::tie(rb, a.planner) < std::tie(ra, b.planner);
  });
  return board;
}

}  // namespace ranav
