#include "render/footprint.hpp"

#include <cmath>

namespace ranav {

std::vector<Vec2> footprint(const Shape& shape, const Vec2& offset, int circle_segments) {
  std::vector<Vec2> out;
  switch (shape.kind) {
    case Shape::Kind::Circle:
      for (int k = 0; k < circle_segments; ++k) {
        const double a = 2.0 * M_PI * k / circle_segments;
        out.push_back(shape.center + offset + shape.radius * Vec2(std::cos(a), std::sin(a)));
      }
      break;
    case Shape::Kind::Box: {
      const double c = std::cos(shape.yaw), s = std::sin(shape.yaw);
      const Vec2 ex(c * shape.half_extent.x(), s * shape.half_extent.x());
      const Vec2 ey(-s * shape.half_extent.y(), c * shape.half_extent.y());
      const Vec2 m = shape.center + offset;
      out = {m - ex - ey, m + ex - ey, m + ex + ey, m - ex + ey};
      break;
    }
    case Shape::Kind::Polygon:
      for (const Vec2& v : shape.vertices) out.push_back(v + offset);
      break;
  }
  return out;
}

}  // namespace ranav
