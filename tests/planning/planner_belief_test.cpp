// The RA-Nav planners' world model: perceived objects become risk sources,
// a standing person (Type III) weighs more than a tree (Type I).
#include <catch2/catch.hpp>

#include <cstring>

#include "local_planner_test_util.hpp"
#include "planning/front_end.hpp"
#include "planning/local_planner.hpp"
#include "planning/planner_belief.hpp"

using namespace ranav;

namespace {

PlannerBelief seen(SemanticClass cls, const Vec2& center) {
  PlannerBelief w(PlannerBeliefParams(), true, 0.2);
  for (int k = 0; k < 5; ++k) w.update(test::disc_scan(0.1 * k, Vec2(0, 0), center, 0.3, cls));
  return w;
}

}  // namespace

TEST_CASE("a standing person is riskier than a tree of the same size", "[planning][world]") {
  const Vec2 c(6.0, 0.2);
  const PlannerBelief person = seen(SemanticClass::Person, c);
  const PlannerBelief tree = seen(SemanticClass::Tree, c);
  REQUIRE(person.objects().size() == 1);
  REQUIRE(tree.objects().size() == 1);
  CHECK(person.objects()[0].type == ObstacleType::III_TemporarilyStatic);
  CHECK(tree.objects()[0].type == ObstacleType::I_Static);
  const RiskSnapshot sp = person.risk_snapshot(Vec2(0, 0), Vec2(10, 0));
  const RiskSnapshot st = tree.risk_snapshot(Vec2(0, 0), Vec2(10, 0));
  const Vec2 probe(6.0, -0.8);
  INFO("person " << sp.risk.risk_at(probe) << " tree " << st.risk.risk_at(probe));
  CHECK(sp.risk.risk_at(probe) > st.risk.risk_at(probe));
}

TEST_CASE("the R-A* front end passes a person farther than a tree", "[planning][front_end]") {
  const Vec2 c(6.0, 0.2);
  double clearance[2];
  int k = 0;
  for (SemanticClass cls : {SemanticClass::Person, SemanticClass::Tree}) {
    const PlannerBelief w = seen(cls, c);
    const RiskSnapshot snap = w.risk_snapshot(Vec2(0, 0), Vec2(9, 0));
    LocalPlannerParams lp;
    RiskAStarFrontEnd fe(lp.front_end, lp.rastar, lp.init, true);
    FrontEndRequest req;
    req.t0 = 0.5;
    req.target = Vec2(9, 0);
    req.risk = &snap;
    const auto s = fe.initial_trajectory(req);
    REQUIRE(s);
    clearance[k++] = test::min_distance(*s, c) - 0.3;
  }
  INFO("front-end clearance: person " << clearance[0] << " tree " << clearance[1]);
  CHECK(clearance[0] > clearance[1] + 0.1);
  WARN("front-end clearance: person " << clearance[0] << " tree " << clearance[1]);
}

namespace {

// True when the two rasters hold the same bits in every cell (risk and gradient).
bool same_cells(const RiskGridMap& a, const RiskGridMap& b) {
  const Grid2D<RiskSample>& x = a.samples();
  const Grid2D<RiskSample>& y = b.samples();
  if (x.size() != y.size()) return false;
  for (size_t i = 0; i < x.size(); ++i) {
    const RiskSample& p = x.at_index(i);
    const RiskSample& q = y.at_index(i);
    if (std::memcmp(&p.risk, &q.risk, sizeof p.risk) != 0 ||
        std::memcmp(&p.gradient, &q.gradient, sizeof p.gradient) != 0)
      return false;
  }
  return true;
}

}  // namespace

TEST_CASE("a plan on the same scan reuses the last raster bit for bit, a source that moved is computed anew",
          "[planning][world]") {
  PlannerBelief w(PlannerBeliefParams(), true, 0.2);
  const Vec2 a(0, 0), b(10, 0);
  for (int k = 0; k < 5; ++k) w.update(test::disc_scan(0.1 * k, a, Vec2(6.0, 0.2), 0.3, SemanticClass::Person));
  REQUIRE(w.objects().size() == 1);

  RiskSnapshot last = w.risk_snapshot(a, b);
  const Vec2 probe(6.0, -0.8);
  const double read = last.risk.risk_at(probe);  // some cells computed, the rest still lazy
  CHECK(read > 0.0);
  RiskSnapshot again = w.risk_snapshot(a, b, &last);
  CHECK(same_cells(again.risk, w.risk_snapshot(a, b).risk));

  // Another window: nothing of the last raster is taken.
  RiskSnapshot spent = again;  // risk_snapshot takes or frees the raster of `previous`
  const RiskSnapshot shorter = w.risk_snapshot(a, Vec2(2, 0), &spent);
  REQUIRE(shorter.risk.width() < again.risk.width());
  CHECK(same_cells(shorter.risk, w.risk_snapshot(a, Vec2(2, 0)).risk));

  // The person steps aside: the cells computed for its old place must not be reused.
  for (int k = 5; k < 10; ++k) w.update(test::disc_scan(0.1 * k, a, Vec2(6.0, 0.8), 0.3, SemanticClass::Person));
  REQUIRE(w.objects().size() == 1);
  spent = again;
  const RiskSnapshot moved = w.risk_snapshot(a, b, &spent);
  const RiskSnapshot fresh = w.risk_snapshot(a, b);
  CHECK(same_cells(moved.risk, fresh.risk));
  CHECK(again.risk.risk_at(probe) == read);  // what a stale reuse would have read
  CHECK(moved.risk.risk_at(probe) < read);
}

TEST_CASE("a snapshot whose raster was taken can be passed again, also when there are no sources", "[planning][world]") {
  PlannerBelief w(PlannerBeliefParams(), true, 0.2);
  for (int k = 0; k < 3; ++k)
    w.update(test::disc_scan(0.1 * k, Vec2(0, 0), Vec2(50.0, 0.0), 0.3, SemanticClass::Person));  // out of range
  REQUIRE(w.objects().empty());
  const Vec2 a(0, 0), b(5, 0);
  RiskSnapshot last = w.risk_snapshot(a, b);
  const RiskSnapshot taken = w.risk_snapshot(a, b, &last);  // same (empty) sources: the raster is taken
  const RiskSnapshot again = w.risk_snapshot(a, b, &last);  // `last` is spent now
  const RiskSnapshot fresh = w.risk_snapshot(a, b);
  REQUIRE(again.risk.width() == fresh.risk.width());
  REQUIRE(again.risk.height() == fresh.risk.height());
  CHECK(same_cells(again.risk, fresh.risk));
  CHECK(same_cells(taken.risk, fresh.risk));
}
