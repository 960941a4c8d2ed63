// The record of one trial: one JSON line of trials.jsonl. Fields whose names
// contain "ms" or "wall" are timings and may differ between runs; every other
// field is deterministic.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ranav {

/// How a trial ended. Outcomes exclude each other. Crash: the trial's child
/// process (`--isolate`) died (signal, memory or CPU cap) before it could
/// write a record; `message` says how.
enum class Outcome { Success, Collision, Timeout, Failure, Error, Crash };
const char* to_string(Outcome o);
/// Parses "success" ... "crash"; throws InputError otherwise.
Outcome outcome_from_string(const std::string& s);

struct TrialRecord {
  std::string scenario;  // scenario name
  std::string planner;
  int trial = 0;
  uint64_t seed = 0;  // the master seed the trial was drawn from
  Outcome outcome = Outcome::Error;
  std::string collided_with;        // obstacle id (or "bounds"); empty unless collision
  std::string collided_class;       // semantic class of what was hit
  bool collided_was_standing = false;  // the hit obstacle had been standing still (sudden start)
  std::string message;              // failure, error or crash message
  double flight_s = 0.0;            // simulated time until the trial ended
  double path_length_m = 0.0;
  double min_clearance_m = 0.0;     // minimum distance from the robot's disc to any obstacle
  int replans = 0;                  // planning calls that returned a new trajectory
  int plan_calls = 0;
  double plan_ms_mean = 0.0, plan_ms_p50 = 0.0, plan_ms_p90 = 0.0, plan_ms_p99 = 0.0, plan_ms_max = 0.0;
  std::vector<double> plan_ms_samples;  // every call's thread CPU time, for pooled percentiles
  double sim_wall_s = 0.0;          // wall time of the whole trial
  std::string trajectory_hash;      // 16 hex digits over the executed states, bit-exact
  nlohmann::json extra = nlohmann::json::object();  // stage-specific fields (perception, sweep keys)
};

nlohmann::json to_json(const TrialRecord& r);
/// Reads a record written by to_json; throws InputError naming the field.
TrialRecord trial_record_from_json(const nlohmann::json& j);
/// The identity of a record's job, the key of --resume and merge: scenario,
/// planner, swept params (extra "params"), trial.
std::string record_key(const TrialRecord& r);

/// Percentile of `values` (linear interpolation between order statistics, p in [0, 100]).
double percentile(std::vector<double> values, double p);

}  // namespace ranav
