// Shared helpers of the risk tests: central finite differences.
#pragma once
#include <functional>

#include "common/geometry.hpp"

namespace ranav::test {

/// Central finite-difference gradient of f at p with step h.
inline Vec2 central_difference(const std::function<double(const Vec2&)>& f, const Vec2& p,
                               double h = 1e-5) {
  const Vec2 ex(h, 0.0), ey(0.0, h);
  return Vec2((f(p + ex) - f(p - ex)) / (2.0 * h), (f(p + ey) - f(p - ey)) / (2.0 * h));
}

/// |a - b| / |b|.
inline double relative_error(const Vec2& a, const Vec2& b) { return (a - b).norm() / b.norm(); }

}  // namespace ranav::test
