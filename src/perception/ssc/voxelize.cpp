#include "perception/ssc/voxelize.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace ranav::ssc {

namespace {

/// Continuous voxel coordinates of a grid-frame point (voxel i spans [i, i+1)).
Vec3 to_voxel_units(const GridSpec& s, const Vec3& p) {
  return Vec3(p.x() / s.voxel_m + 0.5 * s.nx, p.y() / s.voxel_m + 0.5 * s.ny, (p.z() - s.z_min) / s.voxel_m);
}

bool inside(const GridSpec& s, int x, int y, int z) {
  return x >= 0 && y >= 0 && z >= 0 && x < s.nx && y < s.ny && z < s.nz;
}

/// Marks the voxels a segment crosses (Amanatides & Woo), start included,
/// the voxel holding `end` excluded, clipped to the grid.
void traverse(const GridSpec& s, const Vec3& from, const Vec3& to, std::vector<uint8_t>& mark) {
  const Vec3 a = to_voxel_units(s, from), b = to_voxel_units(s, to);
  const Vec3 d = b - a;
  // Clip the segment to the grid box [0, n] per axis (slab method).
  double t0 = 0.0, t1 = 1.0;
  const std::array<double, 3> hi = {static_cast<double>(s.nx), static_cast<double>(s.ny), static_cast<double>(s.nz)};
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < 0.0 || a[k] >= hi[static_cast<size_t>(k)]) return;
      continue;
    }
    double ta = (0.0 - a[k]) / d[k], tb = (hi[static_cast<size_t>(k)] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 >= t1) return;
  const Vec3 start = a + t0 * d;
  std::array<int, 3> v, step;
  std::array<double, 3> t_max, t_delta;
  for (int k = 0; k < 3; ++k) {
    const size_t K = static_cast<size_t>(k);
    v[K] = std::clamp(static_cast<int>(std::floor(start[k])), 0, static_cast<int>(hi[K]) - 1);
    step[K] = d[k] > 0 ? 1 : (d[k] < 0 ? -1 : 0);
    if (step[K] == 0) {
      t_max[K] = t_delta[K] = std::numeric_limits<double>::infinity();
    } else {
      const double boundary = step[K] > 0 ? v[K] + 1.0 : static_cast<double>(v[K]);
      t_max[K] = (boundary - a[k]) / d[k];
      t_delta[K] = 1.0 / std::abs(d[k]);
    }
  }
  // The end voxel (holding the return) is not free.
  const int ex = static_cast<int>(std::floor(b.x())), ey = static_cast<int>(std::floor(b.y())),
            ez = static_cast<int>(std::floor(b.z()));
  // The walk in scalars, the buffer index stepped with the voxel: this loop
  // is most of a learned-perception frame outside the network.
  int x = v[0], y = v[1], z = v[2];
  double tx = t_max[0], ty = t_max[1], tz = t_max[2];
  const std::ptrdiff_t sx = step[0], sy = step[1] * static_cast<std::ptrdiff_t>(s.nx),
                       sz = step[2] * static_cast<std::ptrdiff_t>(s.nx) * s.ny;
  std::ptrdiff_t at = inside(s, x, y, z) ? static_cast<std::ptrdiff_t>(s.index(x, y, z)) : 0;
  uint8_t* out = mark.data();
  const int max_steps = s.nx + s.ny + s.nz + 3;
  for (int n = 0; n < max_steps; ++n) {
    if (!inside(s, x, y, z) || (x == ex && y == ey && z == ez)) return;
    out[at] = 1;
    // The axis whose boundary comes first; ties go to the later axis.
    if (tx < ty && tx < tz) {
      if (tx > t1) return;
      x += step[0];
      tx += t_delta[0];
      at += sx;
    } else if (!(tx < ty) && ty < tz) {
      if (ty > t1) return;
      y += step[1];
      ty += t_delta[1];
      at += sy;
    } else {
      if (tz > t1) return;
      z += step[2];
      tz += t_delta[2];
      at += sz;
    }
  }
}

}  // namespace

bool voxel_of(const GridSpec& spec, const Vec3& p, int& x, int& y, int& z) {
  const Vec3 u = to_voxel_units(spec, p);
  if (!(u.x() >= 0.0 && u.y() >= 0.0 && u.z() >= 0.0 && u.x() < spec.nx && u.y() < spec.ny && u.z() < spec.nz)) return false;
  x = static_cast<int>(u.x());
  y = static_cast<int>(u.y());
  z = static_cast<int>(u.z());
  return true;
}

std::vector<uint8_t> occupancy_grid(const std::vector<Vec3>& points, const GridSpec& spec) {
  std::vector<uint8_t> grid(spec.voxel_count(), 0);
  int x, y, z;
  for (const Vec3& p : points)
    if (voxel_of(spec, p, x, y, z)) grid[spec.index(x, y, z)] = 1;
  return grid;
}

std::vector<uint8_t> free_space_grid(const Vec3& sensor, const std::vector<Vec3>& ends, const std::vector<uint8_t>& hit,
                                     const GridSpec& spec) {
  if (!hit.empty() && hit.size() != ends.size()) throw std::invalid_argument("free_space_grid: hit flags do not match the ends");
  std::vector<uint8_t> free(spec.voxel_count(), 0);
  for (const Vec3& e : ends) traverse(spec, sensor, e, free);
  // A no-return ray has no end voxel: its last voxel is free as well.
  int x, y, z;
  for (size_t i = 0; i < ends.size(); ++i)
    if (!hit.empty() && !hit[i] && voxel_of(spec, ends[i], x, y, z)) free[spec.index(x, y, z)] = 1;
  for (size_t i = 0; i < ends.size(); ++i)
    if ((hit.empty() || hit[i]) && voxel_of(spec, ends[i], x, y, z)) free[spec.index(x, y, z)] = 0;
  return free;
}

std::vector<uint8_t> hit_class_grid(const std::vector<Vec3>& points, const std::vector<uint8_t>& classes,
                                    const GridSpec& spec) {
  if (points.size() != classes.size()) throw std::invalid_argument("hit_class_grid: one class per point");
  std::vector<std::array<uint32_t, kNumClasses>> counts(spec.voxel_count(), std::array<uint32_t, kNumClasses>{});
  int x, y, z;
  for (size_t i = 0; i < points.size(); ++i) {
    if (classes[i] >= kNumClasses) throw std::invalid_argument("hit_class_grid: point class out of range");
    if (voxel_of(spec, points[i], x, y, z)) ++counts[spec.index(x, y, z)][classes[i]];
  }
  std::vector<uint8_t> grid(spec.voxel_count(), Empty);
  for (size_t v = 0; v < grid.size(); ++v) {
    int best = -1;
    for (int c = 0; c < kNumClasses; ++c)
      if (counts[v][static_cast<size_t>(c)] > 0 && (best < 0 || counts[v][static_cast<size_t>(c)] > counts[v][static_cast<size_t>(best)]))
        best = c;
    if (best >= 0) grid[v] = static_cast<uint8_t>(best);
  }
  return grid;
}

std::vector<Vec3> cloud_to_grid_frame(const PointCloud& cloud, double sensor_height) {
  std::vector<Vec3> out;
  out.reserve(cloud.points.size());
  for (const CloudPoint& q : cloud.points)
    if (std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z)) out.emplace_back(q.x, q.y, q.z + sensor_height);
  return out;
}

}  // namespace ranav::ssc
