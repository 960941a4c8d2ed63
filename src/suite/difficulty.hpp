// The geometric difficulty measures of a scene (docs/suite.md, "Difficulty
// measures"): for every starter, how far it stands from the straight line,
// where a robot flying that line at the minimum-time profile is when the
// starter's trigger fires, the reaction margin left, and how long the starter
// was visible before; the density of people near the line. Randomised
// fields are taken as the file states them (the generator writes the middle
// of each per-trial range there).
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/params.hpp"
#include "scenario/scenario.hpp"

namespace ranav {

struct DifficultyParams {
  double reaction_time_s = 0.2;  // s, one scan period plus one planning cycle (README, D_stop)
  double corridor_m = 3.0;       // m, half-width of the corridor of the density measure
  double step_m = 0.05;          // m, spacing of the robot positions tested along the line
  void describe(ParamTable& t);
};

struct StarterMeasure {
  std::string id;
  double lateral_offset_m = 0.0;
  bool triggers = false;             // a trigger fires while the robot flies the line
  double trigger_at_m = 0.0;         // along-track robot position when it fires
  double crossing_at_m = 0.0;        // along-track position where its path enters the contact band (or comes closest)
  double reaction_margin_m = 0.0;    // crossing_at - trigger_at - D_react
  double visible_before_trigger_s = 0.0;
  bool hidden_at_trigger = false;
};

struct SceneDifficulty {
  std::vector<StarterMeasure> starters;
  double people_density_per_100m2 = 0.0;
  std::optional<double> min_reaction_margin_m, min_lateral_offset_m;
  /// `margin_band` of docs/suite.md: none, negative, short or long.
  std::string margin_band() const;
  nlohmann::ordered_json to_json() const;
};

/// D_react = v t_react + v^2 / (2 a) + the robot's and the person's radii:
/// the along-track distance a robot at v_max needs, when it reacts, to stop
/// clear of a person's walking line.
double reaction_distance(double v_max, double a_max, double reaction_time_s, double radii);

SceneDifficulty measure_difficulty(const Scenario& s, const DifficultyParams& params = {});

/// Why a starter of `d` holds no encounter (check 6: its trigger must fire
/// after the robot left the start and before it reaches the starter's
/// crossing), or "" when every one does.
std::string trigger_check_failure(const SceneDifficulty& d);

/// `band` of docs/suite.md from the blind-flight success: hard, medium or easy.
std::string blind_band(double blind_success);

}  // namespace ranav
