#include "metrics/trial_record.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "common/error.hpp"

namespace ranav {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::Success: return "success";
    case Outcome::Collision: return "collision";
    case Outcome::Timeout: return "timeout";
    case Outcome::Failure: return "failure";
    case Outcome::Error: return "error";
    case Outcome::Crash: return "crash";
  }
  return "error";
}

Outcome outcome_from_string(const std::string& s) {
  for (Outcome o : {Outcome::Success, Outcome::Collision, Outcome::Timeout, Outcome::Failure,
                    Outcome::Error, Outcome::Crash})
    if (s == to_string(o)) return o;
  throw InputError("unknown outcome '" + s + "'");
}

nlohmann::json to_json(const TrialRecord& r) {
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["planner"] = r.planner;
  j["trial"] = r.trial;
  j["seed"] = r.seed;
  j["outcome"] = to_string(r.outcome);
  j["collided_with"] = r.collided_with;
  j["collided_class"] = r.collided_class;
  j["collided_was_standing"] = r.collided_was_standing;
  j["message"] = r.message;
  j["flight_s"] = r.flight_s;
  j["path_length_m"] = r.path_length_m;
  j["min_clearance_m"] = r.min_clearance_m;
  j["replans"] = r.replans;
  j["plan_calls"] = r.plan_calls;
  j["plan_ms_mean"] = r.plan_ms_mean;
  j["plan_ms_p50"] = r.plan_ms_p50;
  j["plan_ms_p90"] = r.plan_ms_p90;
  j["plan_ms_p99"] = r.plan_ms_p99;
  j["plan_ms_max"] = r.plan_ms_max;
  j["plan_ms_samples"] = r.plan_ms_samples;
  j["sim_wall_s"] = r.sim_wall_s;
  j["trajectory_hash"] = r.trajectory_hash;
  for (auto it = r.extra.begin(); it != r.extra.end(); ++it) j[it.key()] = it.value();
  return j;
}

namespace {
template <class T>
T field(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  if (it == j.end()) throw InputError(std::string("/") + key + ": missing field");
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    // get<T>() would cast a float or an out-of-range integer (undefined for a float).
    constexpr auto lo = std::numeric_limits<T>::min();
    constexpr auto hi = static_cast<uint64_t>(std::numeric_limits<T>::max());
    bool in_range = it->is_number_integer();
    if (in_range && it->is_number_unsigned()) {
      in_range = it->get<uint64_t>() <= hi;
    } else if (in_range) {
      const int64_t v = it->get<int64_t>();
      in_range = v >= static_cast<int64_t>(lo) && (v < 0 || static_cast<uint64_t>(v) <= hi);
    }
    if (!in_range)
      throw InputError(std::string("/") + key + ": expected an integer in [" +
                       std::to_string(lo) + ", " + std::to_string(std::numeric_limits<T>::max()) + "], got " +
                       it->dump());
  }
  try {
    return it->get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(std::string("/") + key + ": wrong type (" + it->type_name() + ")");
  }
}
}  // namespace

TrialRecord trial_record_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw InputError("/: a trial record must be a JSON object");
  TrialRecord r;
  r.scenario = field<std::string>(j, "scenario");
  r.planner = field<std::string>(j, "planner");
  r.trial = field<int>(j, "trial");
  r.seed = field<uint64_t>(j, "seed");
  r.outcome = outcome_from_string(field<std::string>(j, "outcome"));
  r.collided_with = field<std::string>(j, "collided_with");
  r.collided_class = field<std::string>(j, "collided_class");
  r.collided_was_standing = field<bool>(j, "collided_was_standing");
  r.message = field<std::string>(j, "message");
  r.flight_s = field<double>(j, "flight_s");
  r.path_length_m = field<double>(j, "path_length_m");
  r.min_clearance_m = field<double>(j, "min_clearance_m");
  r.replans = field<int>(j, "replans");
  r.plan_calls = field<int>(j, "plan_calls");
  r.plan_ms_mean = field<double>(j, "plan_ms_mean");
  r.plan_ms_p50 = field<double>(j, "plan_ms_p50");
  r.plan_ms_p90 = field<double>(j, "plan_ms_p90");
  r.plan_ms_p99 = field<double>(j, "plan_ms_p99");
  r.plan_ms_max = field<double>(j, "plan_ms_max");
  r.plan_ms_samples = field<std::vector<double>>(j, "plan_ms_samples");
  r.sim_wall_s = field<double>(j, "sim_wall_s");
  r.trajectory_hash = field<std::string>(j, "trajectory_hash");
  static const char* known[] = {"scenario", "planner", "trial", "seed", "outcome", "collided_with",
                                "collided_class", "collided_was_standing", "message", "flight_s",
                                "path_length_m", "min_clearance_m", "replans", "plan_calls",
                                "plan_ms_mean", "plan_ms_p50", "plan_ms_p90", "plan_ms_p99",
                                "plan_ms_max", "plan_ms_samples", "sim_wall_s", "trajectory_hash"};
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(std::begin(known), std::end(known), it.key()) == std::end(known))
      r.extra[it.key()] = it.value();
  }
  return r;
}

std::string record_key(const TrialRecord& r) {
  auto it = r.extra.find("params");
  const std::string params = it == r.extra.end() ? "{}" : it->dump();
  return r.scenario + "\t" + r.planner + "\t" + params + "\t" + std::to_string(r.trial);
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  const double frac = pos - static_cast<double>(lo);
  return values[lo] + (values[hi] - values[lo]) * frac;
}

}  // namespace ranav
