#include "world/ray_fan.hpp"

#include <cmath>

namespace ranav {

RayFan::RayFan(std::vector<Vec2> directions) : directions_(std::move(directions)) {
  sectors_.reserve(directions_.size());
  for (const Vec2& d : directions_) sectors_.push_back(sector_of(std::atan2(d.y(), d.x())));
}

int RayFan::sector_of(double angle) {
  const double turns = angle / (2.0 * kPi);
  const double frac = turns - std::floor(turns);  // [0, 1]
  const int s = static_cast<int>(frac * kSectors);
  return s >= kSectors ? kSectors - 1 : (s < 0 ? 0 : s);
}

}  // namespace ranav
