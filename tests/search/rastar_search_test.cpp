#include <catch2/catch.hpp>
#include <cmath>

#include "search/risk_informed_astar.hpp"
#include "tests/search/rastar_test_util.hpp"

using namespace ranav;

namespace {

RiskGridMap risk_for(const Grid2D<uint8_t>& occ, RandomStream& rng, int sources) {
  RiskGridMap map(occ.width(), occ.height(), occ.resolution(), occ.origin());
  for (int i = 0; i < sources; ++i) {
    RiskSource s;
    s.position = Vec2(rng.uniform(0.0, occ.width() * occ.resolution()),
                      rng.uniform(0.0, occ.height() * occ.resolution()));
    s.half_extent = Vec2(rng.uniform(0.5, 3.0), rng.uniform(0.5, 3.0)) * occ.resolution();
    s.yaw = rng.uniform(-3.0, 3.0);
    s.cls = static_cast<SemanticClass>(rng.index(kSemanticClassCount));
    s.type = static_cast<ObstacleType>(rng.index(3));
    if (s.type == ObstacleType::II_Moving) s.velocity = Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1));
    map.add_source(s);
  }
  return map;
}

std::vector<DynamicObstacleState> dynamic_of(const RiskGridMap& map) {
  std::vector<DynamicObstacleState> d;
  for (int id = 0; id < map.id_count(); ++id)
    if (map.alive(id) && map.source(id).type == ObstacleType::II_Moving)
      d.push_back({map.source(id).position, map.source(id).velocity});
  return d;
}

double min_distance(const std::vector<Vec2>& path, const Vec2& p) {
  double best = 1e300;
  for (const auto& q : path) best = std::min(best, (q - p).norm());
  return best;
}

}  // namespace

TEST_CASE("R-A* with lambda = alpha = 0 returns an optimal octile path on random grids", "[rastar]") {
  const char* heuristic = GENERATE("euclidean", "octile");
  RAStarParams params;
  params.lambda = 0.0;
  params.alpha = 0.0;
  params.heuristic = heuristic;
  RiskInformedAStar search(params);
  int found = 0, none = 0;
  for (int trial = 0; trial < 200; ++trial) {
    RandomStream rng(1000 + trial);
    const int w = 8 + static_cast<int>(rng.index(20)), h = 8 + static_cast<int>(rng.index(20));
    const double res = trial % 2 ? 1.0 : 0.25;
    Grid2D<uint8_t> occ = test::random_grid(rng, w, h, rng.uniform(0.0, 0.4), res);
    const Cell s{static_cast<int>(rng.index(w)), static_cast<int>(rng.index(h))};
    const Cell g{static_cast<int>(rng.index(w)), static_cast<int>(rng.index(h))};
    occ[s] = 0;
    occ[g] = 0;
    const RiskGridMap risk = risk_for(occ, rng, 4);  // present but weighted 0
    const RAStarResult r = search.search(occ, risk, dynamic_of(risk), s, g);
    const double opt = test::brute_force_dijkstra(
        occ, s, g, [&](const Cell& a, const Cell& b) { return test::step_length(occ, a, b); });
    if (std::isinf(opt)) {
      CHECK(r.status == SearchStatus::NoPath);
      ++none;
      continue;
    }
    REQUIRE(r.status == SearchStatus::Found);
    CHECK(r.length == Approx(opt).epsilon(1e-12));
    CHECK(r.cost == Approx(opt).epsilon(1e-12));
    REQUIRE(r.cells.front() == s);
    REQUIRE(r.cells.back() == g);
    REQUIRE(r.points.size() == r.cells.size());
    // Every step is a legal move.
    for (size_t i = 1; i < r.cells.size(); ++i) {
      const Cell a = r.cells[i - 1], b = r.cells[i];
      REQUIRE(std::abs(a.x - b.x) <= 1);
      REQUIRE(std::abs(a.y - b.y) <= 1);
      REQUIRE(occ[b] == 0);
      if (a.x != b.x && a.y != b.y) REQUIRE((occ(b.x, a.y) == 0 && occ(a.x, b.y) == 0));
    }
    ++found;
  }
  CHECK(found > 100);
  CHECK(none > 5);
}

TEST_CASE("R-A* integrated mode minimises the integrated path cost", "[rastar]") {
  const char* heuristic = GENERATE("euclidean", "octile");
  RAStarParams params;
  params.mode = "integrated";
  params.heuristic = heuristic;
  params.lambda = 3.0;
  RiskInformedAStar search(params);
  int found = 0;
  for (int trial = 0; trial < 120; ++trial) {
    RandomStream rng(5000 + trial);
    const int w = 10 + static_cast<int>(rng.index(16)), h = 10 + static_cast<int>(rng.index(16));
    Grid2D<uint8_t> occ = test::random_grid(rng, w, h, rng.uniform(0.0, 0.3));
    const Cell s{0, static_cast<int>(rng.index(h))};
    const Cell g{w - 1, static_cast<int>(rng.index(h))};
    occ[s] = 0;
    occ[g] = 0;
    const RiskGridMap risk = risk_for(occ, rng, 6);
    const RAStarResult r = search.search(occ, risk, dynamic_of(risk), s, g);
    const auto cost = [&](const Cell& a, const Cell& b) {
      double rm;
      if (a.x != b.x && a.y != b.y)
        rm = (risk.risk(a) + risk.risk(b) + risk.risk({b.x, a.y}) + risk.risk({a.x, b.y})) / 4.0;
      else
        rm = (risk.risk(a) + risk.risk(b)) / 2.0;
      return test::step_length(occ, a, b) * (1.0 + params.lambda * rm);
    };
    const double opt = test::brute_force_dijkstra(occ, s, g, cost);
    if (std::isinf(opt)) {
      CHECK(r.status == SearchStatus::NoPath);
      continue;
    }
    REQUIRE(r.status == SearchStatus::Found);
    CHECK(r.cost == Approx(opt).epsilon(1e-9));
    // The reported cost is the cost of the reported path.
    double along = 0.0;
    for (size_t i = 1; i < r.cells.size(); ++i) along += cost(r.cells[i - 1], r.cells[i]);
    CHECK(along == Approx(r.cost).epsilon(1e-9));
    ++found;
  }
  CHECK(found > 60);
}

TEST_CASE("R-A* keeps away from a high-risk obstacle beside the straight line", "[rastar]") {
  // 50 x 50 unit cells; a standing person (Type III) 3 cells beside the line.
  Grid2D<uint8_t> occ(50, 50, 1.0);
  const Vec2 person(25.5, 22.5);
  for (int y = 21; y <= 23; ++y)
    for (int x = 24; x <= 26; ++x) occ(x, y) = 1;
  RiskGridMap risk(50, 50, 1.0, Vec2::Zero());
  RiskSource s;
  s.position = person;
  s.half_extent = Vec2(1.5, 1.5);
  s.cls = SemanticClass::Person;
  s.type = ObstacleType::III_TemporarilyStatic;
  risk.add_source(s);
  const Cell start{5, 24}, goal{45, 24};
  for (const char* mode : {"paper", "integrated"}) {
    RAStarParams plain;
    plain.lambda = 0.0;
    plain.alpha = 0.0;
    RAStarParams aware;
    aware.mode = mode;
    const RAStarResult a = RiskInformedAStar(plain).search(occ, risk, {}, start, goal);
    const RAStarResult b = RiskInformedAStar(aware).search(occ, risk, {}, start, goal);
    REQUIRE(a.status == SearchStatus::Found);
    REQUIRE(b.status == SearchStatus::Found);
    INFO(mode << ": plain " << min_distance(a.points, person) << " m, aware "
              << min_distance(b.points, person) << " m, lengths " << a.length << " / " << b.length);
    CHECK(min_distance(b.points, person) > min_distance(a.points, person) + 1.0);
    CHECK(b.length >= a.length);
    CHECK(b.length < 1.3 * a.length);
  }
}

TEST_CASE("R-A* keeps away from a moving obstacle through its risk and through G", "[rastar]") {
  // A person 2 cells below the straight line, walking towards it (+y).
  Grid2D<uint8_t> occ(40, 30, 1.0);
  RiskGridMap risk(40, 30, 1.0, Vec2::Zero());
  RiskSource s;
  s.position = Vec2(20.5, 13.5);
  s.half_extent = Vec2(0.5, 0.5);
  s.velocity = Vec2(0.0, 1.0);
  s.cls = SemanticClass::Person;
  s.type = ObstacleType::II_Moving;
  risk.add_source(s);
  const std::vector<DynamicObstacleState> dyn{{s.position, s.velocity}};
  const auto run = [&](double lambda, double alpha) {
    RAStarParams p;
    p.lambda = lambda;
    p.alpha = alpha;
    const RAStarResult r = RiskInformedAStar(p).search(occ, risk, dyn, {2, 15}, {38, 15});
    REQUIRE(r.status == SearchStatus::Found);
    return min_distance(r.points, s.position);
  };
  const double plain = run(0.0, 0.0);
  CHECK(plain == Approx(2.0));
  CHECK(run(4.0, 0.0) > plain + 1.0);   // the risk value alone
  CHECK(run(0.0, 10.0) > plain + 1.0);  // the gradient guidance alone (eq. 11)
}

TEST_CASE("R-A* honours the expansion cap", "[rastar]") {
  Grid2D<uint8_t> occ(60, 60, 1.0);
  const RiskGridMap risk(60, 60, 1.0, Vec2::Zero());
  RAStarParams params;
  params.max_expansions = 25;
  RiskInformedAStar search(params);
  const RAStarResult r = search.search(occ, risk, {}, {0, 0}, {59, 59});
  CHECK(r.status == SearchStatus::CapReached);
  CHECK(r.expansions == 25);
  CHECK(r.cells.empty());
  search.params().max_expansions = 1000;
  const RAStarResult ok = search.search(occ, risk, {}, {0, 0}, {59, 59});
  CHECK(ok.status == SearchStatus::Found);
  CHECK(ok.expansions <= 1000);
}

TEST_CASE("R-A* does not cut corners and reports unreachable goals", "[rastar]") {
  // Two blocked cells meeting at a corner: the diagonal between them is illegal.
  Grid2D<uint8_t> occ(3, 3, 1.0);
  occ(1, 0) = 1;
  occ(0, 1) = 1;
  const RiskGridMap risk(3, 3, 1.0, Vec2::Zero());
  RiskInformedAStar search;
  CHECK(search.search(occ, risk, {}, {0, 0}, {2, 2}).status == SearchStatus::NoPath);
  occ(0, 1) = 0;
  const RAStarResult r = search.search(occ, risk, {}, {0, 0}, {1, 1});
  REQUIRE(r.status == SearchStatus::Found);
  CHECK(r.cells.size() == 3);  // around the corner, not through it
  CHECK(r.length == Approx(2.0));
  // A blocked start or goal is "no path"; a cell outside the grid is bad input.
  occ(2, 2) = 1;
  CHECK(search.search(occ, risk, {}, {0, 0}, {2, 2}).status == SearchStatus::NoPath);
  CHECK_THROWS_AS(search.search(occ, risk, {}, {0, 0}, {3, 0}), InputError);
  // Start = goal is a one-cell path.
  const RAStarResult same = search.search(occ, risk, {}, {0, 0}, {0, 0});
  CHECK(same.status == SearchStatus::Found);
  CHECK(same.cells.size() == 1);
}

TEST_CASE("R-A* is deterministic and reusable, risk maps of another geometry are resampled",
          "[rastar]") {
  RandomStream rng(77);
  Grid2D<uint8_t> occ = test::random_grid(rng, 40, 30, 0.2);
  occ(0, 0) = 0;
  occ(39, 29) = 0;
  const RiskGridMap risk = risk_for(occ, rng, 8);
  const auto dyn = dynamic_of(risk);
  RiskInformedAStar reused;
  for (int i = 0; i < 3; ++i) reused.search(occ, risk, dyn, {0, 29}, {39, 0});
  const RAStarResult a = reused.search(occ, risk, dyn, {0, 0}, {39, 29});
  const RAStarResult b = RiskInformedAStar().search(occ, risk, dyn, {0, 0}, {39, 29});
  REQUIRE(a.status == b.status);
  CHECK(a.cells == b.cells);
  CHECK(a.expansions == b.expansions);
  // A finer risk map over the same area gives nearly the same risk at the cell centres.
  RiskGridMap fine(80, 60, 0.5, Vec2::Zero());
  for (int id = 0; id < risk.id_count(); ++id) fine.add_source(risk.source(id));
  const RAStarResult c = RiskInformedAStar().search(occ, fine, dyn, {0, 0}, {39, 29});
  CHECK(c.status == a.status);
  // No risk map at all (default-constructed) is zero risk: an optimal path.
  RAStarParams zero;
  zero.lambda = zero.alpha = 0.0;
  const RAStarResult d = RiskInformedAStar().search(occ, RiskGridMap(), {}, {0, 0}, {39, 29});
  const RAStarResult e = RiskInformedAStar(zero).search(occ, risk, {}, {0, 0}, {39, 29});
  REQUIRE(d.status == e.status);
  CHECK(d.length == Approx(e.length));
}
