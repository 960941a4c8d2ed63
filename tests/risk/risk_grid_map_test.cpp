#include "risk/risk_grid_map.hpp"

#include <catch2/catch.hpp>
#include <cstring>

#include "common/rng.hpp"
#include "tests/risk/risk_field_oracle.hpp"
#include "tests/risk/risk_test_util.hpp"

using namespace ranav;

namespace {
RiskSource random_source(RandomStream& rng) {
  RiskSource s;
  s.position = Vec2(rng.uniform(-2.0, 22.0), rng.uniform(-2.0, 17.0));
  s.half_extent = Vec2(rng.uniform(0.1, 2.0), rng.uniform(0.1, 2.0));
  s.yaw = rng.uniform(-3.0, 3.0);
  s.cls = static_cast<SemanticClass>(rng.index(kSemanticClassCount));
  s.type = static_cast<ObstacleType>(rng.index(3));
  if (s.type == ObstacleType::II_Moving) s.velocity = Vec2(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
  return s;
}

bool bit_identical(const RiskGridMap& a, const RiskGridMap& b) {
  for (size_t i = 0; i < a.samples().size(); ++i) {
    const RiskSample& x = a.sample(i);
    const RiskSample& y = b.sample(i);
    if (std::memcmp(&x.risk, &y.risk, sizeof(double)) != 0) return false;
    if (std::memcmp(x.gradient.data(), y.gradient.data(), 2 * sizeof(double)) != 0) return false;
  }
  return true;
}
}  // namespace

TEST_CASE("risk grid: incremental updates equal a full rebuild bit for bit", "[risk]") {
  RiskParams params;
  RiskGridMap inc(200, 150, 0.1, Vec2::Zero(), params);  // a 20 m x 15 m map
  RandomStream rng(2024);
  std::vector<int> ids;
  for (int i = 0; i < 12; ++i) ids.push_back(inc.add_source(random_source(rng)));
  for (int step = 0; step < 40; ++step) {
    const int op = static_cast<int>(rng.index(3));
    if (op == 0) {
      ids.push_back(inc.add_source(random_source(rng)));
    } else if (op == 1 && !ids.empty()) {
      const size_t j = rng.index(ids.size());
      RiskSource s = inc.source(ids[j]);
      s.position += Vec2(rng.uniform(-0.7, 0.7), rng.uniform(-0.7, 0.7));
      s.velocity = Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
      inc.update_source(ids[j], s);
    } else if (!ids.empty()) {
      const size_t j = rng.index(ids.size());
      inc.remove_source(ids[j]);
      ids.erase(ids.begin() + static_cast<long>(j));
    }
  }
  // The same live sources rasterised from scratch, in the same id order.
  RiskGridMap full = inc;
  full.rebuild();
  CHECK(bit_identical(inc, full));
  // And a fresh map with the live sources added in id order.
  RiskGridMap fresh(200, 150, 0.1, Vec2::Zero(), params);
  for (int id = 0; id < inc.id_count(); ++id) {
    const int nid = fresh.add_source(inc.alive(id) ? inc.source(id) : RiskSource());
    if (!inc.alive(id)) fresh.remove_source(nid);
  }
  CHECK(bit_identical(inc, fresh));
  // And all at once through add_sources (then removing the dead ids).
  RiskGridMap bulk(200, 150, 0.1, Vec2::Zero(), params);
  std::vector<RiskSource> all;
  for (int id = 0; id < inc.id_count(); ++id) all.push_back(inc.alive(id) ? inc.source(id) : RiskSource());
  bulk.add_sources(all);
  for (int id = 0; id < inc.id_count(); ++id)
    if (!inc.alive(id)) bulk.remove_source(id);
  CHECK(bit_identical(inc, bulk));
}

TEST_CASE("risk grid: cells hold the exact field within the cutoff", "[risk]") {
  RiskParams params;
  RandomStream rng(5);
  RiskGridMap map(200, 150, 0.1, Vec2::Zero(), params);
  test::RiskFieldOracle field(params);
  for (int i = 0; i < 6; ++i) {
    const RiskSource s = random_source(rng);
    map.add_source(s);
    field.add(s);
  }
  double worst = 0.0;
  for (int y = 0; y < map.height(); y += 7)
    for (int x = 0; x < map.width(); x += 7)
      worst = std::max(worst, std::abs(map.risk({x, y}) - field.value(map.samples().cell_center({x, y}))));
  CHECK(worst < 6 * params.cutoff_epsilon);
}

TEST_CASE("risk grid: cell gradients are the analytic gradient (vs central differences)", "[risk]") {
  RiskParams params;
  params.cutoff_epsilon = 1e-12;  // so that every source reaches every checked cell
  RiskGridMap map(120, 100, 0.1, Vec2(-6.0, -5.0), params);
  test::RiskFieldOracle field(params);
  RiskSource a;
  a.position = Vec2(-1.0, 0.5);
  a.half_extent = Vec2(1.5, 0.6);
  a.yaw = 0.3;
  a.cls = SemanticClass::Building;
  RiskSource b;
  b.position = Vec2(2.0, -1.0);
  b.half_extent = Vec2(0.3, 0.3);
  b.velocity = Vec2(-0.6, 0.4);
  b.cls = SemanticClass::Person;
  b.type = ObstacleType::II_Moving;
  for (const auto& s : {a, b}) {
    map.add_source(s);
    field.add(s);
  }
  int checked = 0;
  for (int y = 3; y < map.height(); y += 9) {
    for (int x = 3; x < map.width(); x += 9) {
      const Vec2 p = map.samples().cell_center({x, y});
      if (std::abs((p - b.position).norm() - 0.3) < 1e-3) continue;
      const Vec2 g = map.gradient({x, y});
      if (g.norm() < 1e-6) continue;
      const Vec2 fd = test::central_difference([&](const Vec2& q) { return field.value(q); }, p, 1e-6);
      CHECK(test::relative_error(fd, g) < 1e-6);
      ++checked;
    }
  }
  CHECK(checked > 100);
}

TEST_CASE("risk grid: bilinear lookup by world point", "[risk]") {
  RiskParams params;
  RiskGridMap map(50, 40, 0.1, Vec2(1.0, 2.0), params);
  RiskSource s;
  s.position = Vec2(3.5, 4.0);
  s.half_extent = Vec2(0.8, 0.5);
  map.add_source(s);
  // At a cell centre it returns the cell.
  const Cell c{17, 21};
  const Vec2 pc = map.samples().cell_center(c);
  CHECK(map.risk_at(pc) == Approx(map.risk(c)).epsilon(1e-14));
  CHECK((map.gradient_at(pc) - map.gradient(c)).norm() < 1e-14);
  // Half-way between two centres it returns their mean.
  const Vec2 mid = 0.5 * (pc + map.samples().cell_center({18, 21}));
  CHECK(map.risk_at(mid) == Approx(0.5 * (map.risk(c) + map.risk({18, 21}))).epsilon(1e-14));
  // Between centres both lookups approximate the exact field to interpolation error.
  test::RiskFieldOracle field(params);
  field.add(s);
  const Vec2 p(3.13, 4.27);
  CHECK(map.risk_at(p) == Approx(field.value(p)).epsilon(1e-2));
  CHECK(test::relative_error(map.gradient_at(p), field.gradient(p)) < 2e-2);
  // Outside the grid it clamps to the border.
  CHECK(map.risk_at(Vec2(-100.0, -100.0)) == map.risk({0, 0}));
}

TEST_CASE("risk grid: a source writes only into its window, bad ids are rejected", "[risk]") {
  RiskParams params;
  RiskGridMap map(100, 100, 0.1, Vec2::Zero(), params);
  RiskSource s;
  s.position = Vec2(5.0, 5.0);
  s.half_extent = Vec2(0.4, 0.4);
  const int id = map.add_source(s);
  const CellWindow w = map.window(id);
  CHECK(!w.empty());
  CHECK(w.x1 - w.x0 < 40);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x)
      if (!w.contains(x, y)) REQUIRE(map.risk({x, y}) == 0.0);
  map.remove_source(id);
  for (size_t i = 0; i < map.samples().size(); ++i) REQUIRE(map.sample(i).risk == 0.0);
  CHECK_THROWS_AS(map.update_source(id, s), InputError);
  CHECK_THROWS_AS(map.remove_source(99), InputError);
  s.position = Vec2(1e12, -1e12);  // far away: an empty window, no overflow
  const int far = map.add_source(s);
  CHECK(map.window(far).empty());
}

TEST_CASE("risk grid: a lazy map computes on read the same values as an eager one, bit for bit", "[risk]") {
  RiskParams params;
  RiskGridMap eager(200, 150, 0.1, Vec2::Zero(), params);
  RiskGridMap lazy(200, 150, 0.1, Vec2::Zero(), params);
  lazy.set_lazy();
  RandomStream rng(77);
  const size_t cells = 200 * 150;
  const auto same_cell = [&](size_t i) {
    const RiskSample& x = eager.sample(i);
    const RiskSample& y = lazy.sample(i);
    return std::memcmp(&x.risk, &y.risk, sizeof(double)) == 0 &&
           std::memcmp(x.gradient.data(), y.gradient.data(), 2 * sizeof(double)) == 0;
  };
  std::vector<int> ids;
  std::vector<RiskSource> first;
  for (int i = 0; i < 10; ++i) first.push_back(random_source(rng));
  ids = eager.add_sources(first);
  CHECK(lazy.add_sources(first) == ids);
  int mismatches = 0;
  for (int step = 0; step < 30; ++step) {
    // Reads between the changes, so that some cells are cached when a later
    // change makes them stale again.
    for (int k = 0; k < 500; ++k)
      if (!same_cell(rng.index(cells))) ++mismatches;
    const int op = static_cast<int>(rng.index(3));
    if (op == 0) {
      const RiskSource s = random_source(rng);
      ids.push_back(eager.add_source(s));
      lazy.add_source(s);
    } else if (op == 1 && !ids.empty()) {
      const size_t j = rng.index(ids.size());
      RiskSource s = eager.source(ids[j]);
      s.position += Vec2(rng.uniform(-0.7, 0.7), rng.uniform(-0.7, 0.7));
      eager.update_source(ids[j], s);
      lazy.update_source(ids[j], s);
    } else if (!ids.empty()) {
      const size_t j = rng.index(ids.size());
      eager.remove_source(ids[j]);
      lazy.remove_source(ids[j]);
      ids.erase(ids.begin() + static_cast<long>(j));
    }
  }
  CHECK(mismatches == 0);
  for (size_t i = cells; i-- > 0;) {
    if (!same_cell(i)) ++mismatches;
  }
  CHECK(mismatches == 0);
  // Bilinear lookups and the whole grid go through the same cache.
  for (int k = 0; k < 200; ++k) {
    const Vec2 p(rng.uniform(0.0, 20.0), rng.uniform(0.0, 15.0));
    CHECK(eager.risk_at(p) == lazy.risk_at(p));
    CHECK(eager.gradient_at(p) == lazy.gradient_at(p));
  }
  CHECK(bit_identical(eager, lazy));
}
