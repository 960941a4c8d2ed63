// Fingerprint of an executed trajectory: FNV-1a 64 over the raw bytes of the
// robot's position and velocity (four doubles) at every step. Bit-exact, so
// any change in the simulation shows.
#pragma once
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

#include "common/geometry.hpp"
#include "common/rng.hpp"

namespace ranav {

class TrajectoryHash {
 public:
  /// Adds one state (p.x, p.y, v.x, v.y as native doubles).
  void add(const Vec2& p, const Vec2& v) {
    const double xs[4] = {p.x(), p.y(), v.x(), v.y()};
    char bytes[sizeof xs];
    std::memcpy(bytes, xs, sizeof xs);
    h_ = fnv1a64(std::string_view(bytes, sizeof bytes), h_);
  }
  uint64_t value() const { return h_; }
  /// 16 lower-case hex digits.
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  uint64_t h_ = 0xCBF29CE484222325ull;  // FNV-1a 64 offset basis
};

}  // namespace ranav
