#include "common/grid.hpp"

#include <catch2/catch.hpp>
#include <cstdint>

#include "common/rng.hpp"

using namespace ranav;

namespace {

// The shifted grid by its definition: a new grid, each cell copied from
// the old one where the old one has it.
template <class T>
Grid2D<T> shifted_copy(const Grid2D<T>& g, int dx, int dy, const Vec2& origin, const T& v) {
  Grid2D<T> out(g.width(), g.height(), g.resolution(), origin, v);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if (g.in_bounds(x + dx, y + dy)) out(x, y) = g(x + dx, y + dy);
  return out;
}

template <class T>
void check_shifts(RandomStream& rng, T fill_value, int rounds) {
  for (int r = 0; r < rounds; ++r) {
    const int w = 1 + static_cast<int>(rng.uniform(0, 12)), h = 1 + static_cast<int>(rng.uniform(0, 12));
    Grid2D<T> g(w, h, 0.1, Vec2(1.0, -2.0));
    for (size_t i = 0; i < g.size(); ++i) g.at_index(i) = static_cast<T>(1 + rng.uniform(0, 200));
    const int dx = static_cast<int>(rng.uniform(-w - 2, w + 2)), dy = static_cast<int>(rng.uniform(-h - 2, h + 2));
    const Vec2 origin(rng.uniform(-5, 5), rng.uniform(-5, 5));
    const Grid2D<T> want = shifted_copy(g, dx, dy, origin, fill_value);
    g.shift(dx, dy, origin, fill_value);
    INFO(w << " x " << h << " shifted by (" << dx << ", " << dy << ")");
    REQUIRE(g.origin() == origin);
    REQUIRE(g.data() == want.data());
  }
}

}  // namespace

TEST_CASE("Grid2D::shift moves every cell as a fresh copy would, in any direction and beyond the grid",
          "[common]") {
  RandomStream rng(5, "grid", 0, "shift");
  check_shifts<float>(rng, 0.0f, 2000);
  check_shifts<uint8_t>(rng, uint8_t{0}, 2000);
  check_shifts<double>(rng, -1.0, 500);
}
