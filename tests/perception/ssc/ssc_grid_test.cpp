// Voxel layout, LMSCNet's majority pooling and voxelisation of a known cloud.
#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "perception/ssc/ssc_grid.hpp"
#include "perception/ssc/voxelize.hpp"
#include "tests/support/small_ssc_grid.hpp"

using namespace ranav;
using namespace ranav::ssc;

namespace {
GridSpec small_grid() { return test::small_ssc_grid(); }
}  // namespace

TEST_CASE("the default grid is 64 x 64 x 8 voxels of 0.4 m with the ground in layer 0", "[ssc]") {
  const GridSpec g;
  CHECK(g.voxel_count() == 64u * 64u * 8u);
  CHECK(g.index(1, 0, 0) == 1u);
  CHECK(g.index(0, 1, 0) == 64u);
  CHECK(g.index(0, 0, 1) == 64u * 64u);
  int x, y, z;
  REQUIRE(voxel_of(g, Vec3(0.01, -0.01, 0.0), x, y, z));
  CHECK((x == 32 && y == 31 && z == 0));
  CHECK_FALSE(voxel_of(g, Vec3(12.81, 0, 1), x, y, z));
  GridSpec bad = g;
  bad.nz = 12;
  CHECK_THROWS_AS(bad.validate("--set ssc.nz"), InputError);
}

TEST_CASE("majority pooling: occupied beats empty, ties to the smaller id, all-ignore stays ignore", "[ssc]") {
  GridSpec g;
  g.nx = g.ny = g.nz = 8;
  std::vector<uint8_t> label(g.voxel_count(), Empty);
  const auto block = [&](int bx, int by, int bz, std::vector<uint8_t> values) {
    int k = 0;
    for (int dz = 0; dz < 2; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) label[g.index(2 * bx + dx, 2 * by + dy, 2 * bz + dz)] = values[static_cast<size_t>(k++)];
  };
  block(0, 0, 0, {Person, Empty, Empty, Empty, Empty, Empty, Empty, Empty});
  block(1, 0, 0, {Building, Building, Tree, Tree, Empty, Empty, Empty, Empty});
  block(2, 0, 0, {kIgnore, kIgnore, kIgnore, kIgnore, kIgnore, kIgnore, kIgnore, kIgnore});
  block(3, 0, 0, {kIgnore, kIgnore, kIgnore, kIgnore, kIgnore, kIgnore, kIgnore, Empty});
  block(0, 1, 0, {Tree, Tree, Tree, Vehicle, Vehicle, kIgnore, kIgnore, kIgnore});
  const std::vector<uint8_t> half = pool_labels(label, g, 2);
  const GridSpec h = g.scaled(2);
  REQUIRE(half.size() == 64u);
  CHECK(h.voxel_m == 0.8);
  CHECK(half[h.index(0, 0, 0)] == Person);
  CHECK(half[h.index(1, 0, 0)] == Building);
  CHECK(half[h.index(2, 0, 0)] == kIgnore);
  CHECK(half[h.index(3, 0, 0)] == Empty);
  CHECK(half[h.index(0, 1, 0)] == Tree);
  CHECK(half[h.index(1, 1, 0)] == Empty);
  // 1:8 of this grid is one voxel: the most frequent occupied class (tree, 3 + 2).
  const std::vector<uint8_t> eighth = pool_labels(label, g, 8);
  REQUIRE(eighth.size() == 1u);
  CHECK(eighth[0] == Tree);
  CHECK(pool_labels(label, g, 4).size() == 8u);
  CHECK_THROWS(pool_labels(label, g, 3));
}

TEST_CASE("voxelisation of a known cloud: occupancy, free space along the ray, hit classes", "[ssc]") {
  const GridSpec g = small_grid();
  // A ray along +x at y = 0.1, z = 1.1: x voxels 8 (sensor) .. 12 (return);
  // y voxel 8; z voxel floor((1.1 + 0.25) / 0.5) = 2.
  const Vec3 sensor(0.1, 0.1, 1.1), hit(2.1, 0.1, 1.1);
  const std::vector<Vec3> points = {hit, Vec3(-3.9, -3.9, 0.0), Vec3(40, 0, 0)};
  const std::vector<uint8_t> occ = occupancy_grid(points, g);
  CHECK(occ[g.index(12, 8, 2)] == 1);
  CHECK(occ[g.index(0, 0, 0)] == 1);
  int occupied = 0;
  for (uint8_t v : occ) occupied += v;
  CHECK(occupied == 2);  // the point at x = 40 is outside the grid

  const std::vector<uint8_t> free = free_space_grid(sensor, {hit}, {1}, g);
  for (int x = 8; x <= 11; ++x) CHECK(free[g.index(x, 8, 2)] == 1);
  CHECK(free[g.index(12, 8, 2)] == 0);
  CHECK(free[g.index(13, 8, 2)] == 0);
  int freed = 0;
  for (uint8_t v : free) freed += v;
  CHECK(freed == 4);
  // A ray without a return clears its whole way to the grid's edge.
  const std::vector<uint8_t> sky = free_space_grid(sensor, {Vec3(20.1, 0.1, 1.1)}, {0}, g);
  int cleared = 0;
  for (uint8_t v : sky) cleared += v;
  CHECK(cleared == 8);  // x voxels 8 .. 15

  const std::vector<uint8_t> cls =
      hit_class_grid({hit, hit + Vec3(0.01, 0, 0), hit + Vec3(0.02, 0, 0), Vec3(-3.9, -3.9, 0.0)},
                     {Person, Vehicle, Person, Ground}, g);
  CHECK(cls[g.index(12, 8, 2)] == Person);
  CHECK(cls[g.index(0, 0, 0)] == Ground);
  CHECK(cls[g.index(5, 5, 5)] == Empty);
}

TEST_CASE("free space of oblique rays: every voxel the segment crosses before its return's voxel", "[ssc]") {
  const GridSpec g;  // 64 x 64 x 8 voxels of 0.4 m
  const Vec3 sensor(0.13, -0.07, 1.1);
  // Rays in every octant, steep and shallow, ending inside the grid, on
  // the ground and far outside it.
  for (int k = 0; k < 24; ++k) {
    const double yaw = 0.37 + 0.5 * k, pitch = -0.6 + 0.05 * k, range = 2.0 + 1.7 * k;
    const Vec3 end = sensor + range * Vec3(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
    INFO("ray " << k);
    for (const uint8_t hit : {uint8_t{1}, uint8_t{0}}) {
      const std::vector<uint8_t> free = free_space_grid(sensor, {end}, {hit}, g);
      // The reference: the voxels of points 1e-5 of the segment apart, up to
      // the first one in the return's voxel (a no-return ray's last voxel is
      // free too); the segment crosses no voxel for less than that here.
      std::vector<uint8_t> expected(g.voxel_count(), 0);
      int ex = -1, ey = -1, ez = -1;
      const bool end_inside = voxel_of(g, end, ex, ey, ez);
      const int samples = 100000;
      for (int i = 0; i <= samples; ++i) {
        const Vec3 p = sensor + (end - sensor) * (static_cast<double>(i) / samples);
        int x, y, z;
        if (!voxel_of(g, p, x, y, z)) continue;
        if (hit && end_inside && x == ex && y == ey && z == ez) break;
        expected[g.index(x, y, z)] = 1;
      }
      int differ = 0, marked = 0;
      for (size_t v = 0; v < free.size(); ++v) {
        differ += free[v] != expected[v];
        marked += free[v];
      }
      INFO("hit " << int(hit) << ", marked " << marked);
      CHECK(differ == 0);
    }
  }
}
