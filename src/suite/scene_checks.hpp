// The checks every generated scene passes before it is written (docs/suite.md,
// "Checks on every generated scene", items 2-5; item 1 is the scenario
// validation, item 6 the trigger test of difficulty.hpp).
#pragma once
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/grid.hpp"
#include "scenario/scenario.hpp"

namespace ranav {

/// Resolution of the static map of the path check (m).
inline constexpr double kStaticMapResolution = 0.1;
/// Extra distance kept between a walker's path and the robot's start or goal (m).
inline constexpr double kStartGoalMargin = 0.3;

/// The static map: a cell is blocked when its centre is within the robot
/// radius of an obstacle that stands at t = 0 and is not a walker
/// (stationary, or a sudden start at its standing position).
Grid2D<uint8_t> static_map(const Scenario& s, double resolution = kStaticMapResolution);

/// True when A* finds a path from the start's cell to the goal's on static_map(s).
bool static_path_exists(const Scenario& s);

/// A moving person's path (its start and waypoints) in one of the positions
/// its randomisation can give it.
using PathVariant = std::vector<Vec2>;

/// The variants the path checks cover: 5 headings across the heading-jitter
/// range times the 4 corners of the position jitter (just the path when the
/// obstacle has neither).
std::vector<PathVariant> path_variants(const Scenario& s, const Obstacle& o);

/// Why `s` fails checks 2-5, or "" when it passes every one.
std::string scene_check_failure(const Scenario& s, double line_clearance);

}  // namespace ranav
