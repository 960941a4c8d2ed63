// The open list and the node store every best-first search here shares.
#include "search/open_list.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <tuple>
#include <vector>

#include "common/rng.hpp"
#include "search/node_store.hpp"
#include "search/octile_cost.hpp"

using namespace ranav;

namespace {

template <class Key>
std::vector<OpenEntry<Key>> drain(OpenList<Key>& open) {
  std::vector<OpenEntry<Key>> out;
  while (!open.empty()) out.push_back(open.pop());
  return out;
}

}  // namespace

TEST_CASE("the open list pops in (k1, k2, index) order, whatever the order of the pushes", "[search]") {
  RandomStream rng(11);
  std::vector<OpenEntry<uint64_t>> entries;
  for (uint32_t i = 0; i < 400; ++i)  // few distinct keys, so that ties on k1 and on (k1, k2) are common
    entries.push_back({rng.index(5), rng.index(3), static_cast<uint32_t>(rng.index(50))});
  std::vector<OpenEntry<uint64_t>> sorted = entries;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    return std::tie(a.k1, a.k2, a.index) < std::tie(b.k1, b.k2, b.index);
  });
  for (int order = 0; order < 3; ++order) {
    if (order == 1) std::reverse(entries.begin(), entries.end());
    if (order == 2) std::rotate(entries.begin(), entries.begin() + 137, entries.end());
    OpenList<uint64_t> open;
    for (const auto& e : entries) open.push(e);
    const auto popped = drain(open);
    REQUIRE(popped.size() == sorted.size());
    for (size_t i = 0; i < popped.size(); ++i) {
      INFO("order " << order << " pop " << i);
      CHECK(popped[i].k1 == sorted[i].k1);
      CHECK(popped[i].k2 == sorted[i].k2);
      CHECK(popped[i].index == sorted[i].index);
    }
  }
}

TEST_CASE("pushes between pops, as a search makes them, pop as a sorted set would", "[search]") {
  RandomStream rng(23);
  const auto less = [](const OpenEntry<uint64_t>& a, const OpenEntry<uint64_t>& b) {
    return std::tie(a.k1, a.k2, a.index) < std::tie(b.k1, b.k2, b.index);
  };
  std::vector<OpenEntry<uint64_t>> reference;  // kept sorted
  OpenList<uint64_t> open;
  for (int step = 0; step < 3000; ++step) {
    // Mostly pushes early, mostly pops late, duplicates included: every heap depth and every child count.
    if (reference.empty() || rng.index(3000) > static_cast<uint64_t>(step)) {
      const OpenEntry<uint64_t> e{rng.index(40), rng.index(4), static_cast<uint32_t>(rng.index(30))};
      open.push(e);
      reference.insert(std::upper_bound(reference.begin(), reference.end(), e, less), e);
    } else {
      const OpenEntry<uint64_t> e = open.pop();
      INFO("step " << step);
      REQUIRE_FALSE(less(e, reference.front()));
      REQUIRE_FALSE(less(reference.front(), e));
      reference.erase(reference.begin());
    }
    REQUIRE(open.empty() == reference.empty());
  }
}

TEST_CASE("best-first keys: smallest f first, then the largest g, then the smallest cell", "[search]") {
  OpenList<uint64_t> open;
  open.push(best_first_entry(3.0, 1.0, 7));
  open.push(best_first_entry(2.5, 0.5, 9));
  open.push(best_first_entry(3.0, 2.0, 8));
  open.push(best_first_entry(3.0, 2.0, 4));
  open.push(best_first_entry(-1.0, 0.0, 1));
  const std::vector<uint32_t> expected = {1, 9, 4, 8, 7};
  for (uint32_t index : expected) CHECK(open.pop().index == index);
  CHECK(open.empty());
  CHECK(carries_g(best_first_entry(3.0, 2.0, 4), 2.0));
  CHECK_FALSE(carries_g(best_first_entry(3.0, 2.0, 4), 1.5));
}

TEST_CASE("exact octile keys order as their values, ties by the second key", "[search]") {
  OpenList<OctileCost> open;
  open.push({OctileCost{3, 0}, OctileCost{1, 0}, 0});  // 3
  open.push({OctileCost{0, 2}, OctileCost{0, 0}, 1});  // 2.83
  open.push({OctileCost{3, 0}, OctileCost{0, 1}, 2});  // 3, second key 1.41
  open.push({OctileCost::infinity(), OctileCost{}, 3});
  const std::vector<uint32_t> expected = {1, 0, 2, 3};
  for (uint32_t index : expected) CHECK(open.pop().index == index);
}

TEST_CASE("a new search sees no node of the last one, on a smaller or a larger grid", "[search]") {
  NodeStore<double> nodes;
  const Grid2D<uint8_t> grid(4, 3);
  nodes.begin_search(grid.size());
  nodes.reach(0, 0.0, -1);
  nodes.reach(1, 1.0, 0);
  nodes.reach(5, 2.4, 1);
  CHECK(nodes.reached(5));
  CHECK_FALSE(nodes.reached(6));
  const std::vector<Cell> path = nodes.path_to(5, grid);
  REQUIRE(path.size() == 3);
  CHECK(path[0] == Cell{0, 0});
  CHECK(path[1] == Cell{1, 0});
  CHECK(path[2] == Cell{1, 1});
  nodes.begin_search(6);
  for (uint32_t i = 0; i < 6; ++i) CHECK_FALSE(nodes.reached(i));
  nodes.begin_search(40);
  for (uint32_t i = 0; i < 40; ++i) CHECK_FALSE(nodes.reached(i));
}
