// Placement rules the families share: rows of parked cars, free spots for
// trees and people, a starter's trigger distance and heading-jitter bound.
#pragma once
#include <optional>
#include <vector>

#include "common/geometry.hpp"
#include "common/rng.hpp"
#include "suite/scene_builder.hpp"

namespace ranav {

/// Length and width of a parked car (m).
inline const Vec2 kCarSize(4.2, 1.8);

/// An opening between two parked cars: centre and width along x.
struct CarGap {
  double x = 0.0;
  double width = 0.0;
};

/// Parks cars (long side along x) centred at `y`, the first with its near
/// end at x = `from`, going in direction `dir` (+1 or -1) until a car ends
/// past `to`, with gaps drawn from [gap_lo, gap_hi]; returns the gaps.
std::vector<CarGap> park_cars(SceneBuilder& b, RandomStream& rng, double y, double from, double to, int dir,
                              double gap_lo, double gap_hi);

/// A point drawn in the rectangle [lo, hi] whose distance to every footprint
/// placed so far is at least `clearance`, or nothing after `tries` draws.
std::optional<Vec2> free_spot(const SceneBuilder& b, RandomStream& rng, const Vec2& lo, const Vec2& hi,
                              double clearance, int tries = 20);

/// A nominal trigger distance drawn from [lo, hi], but at least `lateral` +
/// 0.5 m so that the trigger fires for a robot on the straight line.
double draw_trigger(RandomStream& rng, double lateral, double lo, double hi);

/// draw_trigger for a person at `p` (the robot starts at the origin), at
/// most its distance from the start less 0.3 m so that the trigger fires
/// after the robot left the start (check 6 of docs/suite.md).
double draw_trigger_after_start(RandomStream& rng, const Vec2& p, double lo, double hi);

/// The largest heading jitter (deg, at most `max_deg`) with which a person
/// walking `depth` metres out of an opening keeps `free` metres of sideways
/// room (0 when there is none).
double exit_jitter_deg(double free, double depth, double max_deg);

}  // namespace ranav
