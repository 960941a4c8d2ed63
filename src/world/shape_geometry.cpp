#include "world/shape_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ranav {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Rotates v by -yaw, given as its cosine c and sine s: world frame to the box's own frame.
Vec2 to_box_frame(const Vec2& v, double c, double s) { return Vec2(c * v.x() + s * v.y(), -s * v.x() + c * v.y()); }

Vec2 to_box_frame(const Vec2& v, double yaw) { return to_box_frame(v, std::cos(yaw), std::sin(yaw)); }

Vec2 segment_closest(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + u * ab;
}

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) { return (p - segment_closest(p, a, b)).norm(); }

/// Outward normal of the counter-clockwise edge a -> b (not normalised).
Vec2 outward_normal(const Vec2& a, const Vec2& b) { return Vec2(b.y() - a.y(), a.x() - b.x()); }

double circle_distance(const Shape& s, const Vec2& q) { return (q - s.center).norm() - s.radius; }

double box_distance(const Shape& s, const Vec2& q) {
  const Vec2 l = to_box_frame(q - s.center, s.yaw);
  const Vec2 d(std::abs(l.x()) - s.half_extent.x(), std::abs(l.y()) - s.half_extent.y());
  const double outside = Vec2(std::max(d.x(), 0.0), std::max(d.y(), 0.0)).norm();
  const double inside = std::min(std::max(d.x(), d.y()), 0.0);
  return outside + inside;
}

double polygon_distance(const Shape& s, const Vec2& q) {
  const auto& v = s.vertices;
  const size_t n = v.size();
  // For a convex polygon the largest signed distance to an edge's supporting
  // line is the (negative) depth when the point is inside.
  double max_plane = -kInf;
  double min_edge = kInf;
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    const Vec2 nrm = outward_normal(a, b);
    const double len = nrm.norm();
    if (len > 0.0) max_plane = std::max(max_plane, nrm.dot(q - a) / len);
    min_edge = std::min(min_edge, segment_distance(q, a, b));
  }
  return max_plane <= 0.0 ? max_plane : min_edge;
}

double circle_entry(const Shape& s, const Vec2& o, const Vec2& d) {
  const Vec2 m = o - s.center;
  const double b = m.dot(d);
  const double c = m.squaredNorm() - s.radius * s.radius;
  if (c <= 0.0) return kInf;  // origin inside
  const double disc = b * b - c;
  if (disc < 0.0) return kInf;
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : kInf;
}

/// Clips the ray against half-planes n.(x - a) <= 0 (Cyrus-Beck); returns the
/// entry distance or +inf.
struct Clip {
  double t_in = -kInf, t_out = kInf;
  bool empty = false;
  void plane(const Vec2& nrm, const Vec2& a, const Vec2& o, const Vec2& d) {
    const double num = nrm.dot(a - o);  // > 0 when the origin is on the inner side
    const double den = nrm.dot(d);
    side(num, den, num / den);
  }
  /// A side's numerator, denominator and their quotient t (unused when den is 0).
  void side(double num, double den, double t) {
    if (den == 0.0) {
      if (num < 0.0) empty = true;
      return;
    }
    if (den < 0.0)
      t_in = std::max(t_in, t);
    else
      t_out = std::min(t_out, t);
  }
  double entry() const {
    if (empty || t_in > t_out || t_in < 0.0) return kInf;  // miss, or origin inside/behind
    return t_in;
  }
};

double box_entry(const Shape& s, const Vec2& o, const Vec2& d) {
  // A ray test per beam and candidate: the rotation's sine and cosine taken once.
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  const Vec2 lo = to_box_frame(o - s.center, c, sn);
  const Vec2 ld = to_box_frame(d, c, sn);
  const double hx = s.half_extent.x(), hy = s.half_extent.y();
  const double px = lo.x(), py = lo.y(), qx = ld.x(), qy = ld.y();
  // Clip::plane of the four sides, normal (+-1, 0) or (0, +-1), with its dot
  // products written out term by term as Eigen forms them (a zero normal
  // component still adds its signed zero), all four divisions up front.
  const double n0 = (hx - px) + 0.0 * (0.0 - py), d0 = qx + 0.0 * qy;
  const double n1 = -(-hx - px) + 0.0 * (0.0 - py), d1 = -qx + 0.0 * qy;
  const double n2 = 0.0 * (0.0 - px) + (hy - py), d2 = 0.0 * qx + qy;
  const double n3 = 0.0 * (0.0 - px) + -(-hy - py), d3 = 0.0 * qx + -qy;
  const double t0 = n0 / d0, t1 = n1 / d1, t2 = n2 / d2, t3 = n3 / d3;
  Clip clip;
  clip.side(n0, d0, t0);
  clip.side(n1, d1, t1);
  clip.side(n2, d2, t2);
  clip.side(n3, d3, t3);
  return clip.entry();
}

double polygon_entry(const Shape& s, const Vec2& o, const Vec2& d) {
  const auto& v = s.vertices;
  Clip clip;
  for (size_t i = 0; i < v.size(); ++i) clip.plane(outward_normal(v[i], v[(i + 1) % v.size()]), v[i], o, d);
  return clip.entry();
}

}  // namespace

double signed_distance(const Shape& shape, const Vec2& offset, const Vec2& p) {
  const Vec2 q = p - offset;
  switch (shape.kind) {
    case Shape::Kind::Circle: return circle_distance(shape, q);
    case Shape::Kind::Box: return box_distance(shape, q);
    case Shape::Kind::Polygon: return polygon_distance(shape, q);
  }
  return kInf;
}

double ray_entry(const Shape& shape, const Vec2& offset, const Vec2& origin, const Vec2& dir) {
  const Vec2 o = origin - offset;
  switch (shape.kind) {
    case Shape::Kind::Circle: return circle_entry(shape, o, dir);
    case Shape::Kind::Box: return box_entry(shape, o, dir);
    case Shape::Kind::Polygon: return polygon_entry(shape, o, dir);
  }
  return kInf;
}

Vec2 closest_outline_point(const Shape& shape, const Vec2& offset, const Vec2& p) {
  const Vec2 q = p - offset;
  switch (shape.kind) {
    case Shape::Kind::Circle: {
      const Vec2 d = q - shape.center;
      const double n = d.norm();
      return offset + shape.center + (n > 0.0 ? Vec2(d * (shape.radius / n)) : Vec2(shape.radius, 0.0));
    }
    case Shape::Kind::Box: {
      const double co = std::cos(shape.yaw), si = std::sin(shape.yaw);
      const Vec2 l = to_box_frame(q - shape.center, co, si);
      const Vec2 h = shape.half_extent;
      Vec2 c(std::clamp(l.x(), -h.x(), h.x()), std::clamp(l.y(), -h.y(), h.y()));
      if (c == l) {
        // Inside: out through the nearer pair of sides.
        if (h.x() - std::abs(l.x()) <= h.y() - std::abs(l.y()))
          c.x() = l.x() >= 0.0 ? h.x() : -h.x();
        else
          c.y() = l.y() >= 0.0 ? h.y() : -h.y();
      }
      return offset + shape.center + Vec2(co * c.x() - si * c.y(), si * c.x() + co * c.y());
    }
    case Shape::Kind::Polygon: {
      const auto& v = shape.vertices;
      Vec2 best = v.front();
      double best_d = kInf;
      for (size_t i = 0; i < v.size(); ++i) {
        const Vec2 c = segment_closest(q, v[i], v[(i + 1) % v.size()]);
        const double d = (c - q).squaredNorm();
        if (d < best_d) {
          best_d = d;
          best = c;
        }
      }
      return offset + best;
    }
  }
  return p;
}

double shape_area(const Shape& shape) {
  switch (shape.kind) {
    case Shape::Kind::Circle: return kPi * shape.radius * shape.radius;
    case Shape::Kind::Box: return 4.0 * shape.half_extent.x() * shape.half_extent.y();
    case Shape::Kind::Polygon: {
      double twice = 0.0;
      const auto& v = shape.vertices;
      for (size_t i = 0; i < v.size(); ++i) twice += cross2(v[i], v[(i + 1) % v.size()]);
      return 0.5 * twice;
    }
  }
  return 0.0;
}

}  // namespace ranav
