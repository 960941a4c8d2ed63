// The indexed open list against the stale-skipping one it replaces in R-A*.
#include "search/indexed_open_list.hpp"

#include <catch2/catch.hpp>
#include <vector>

#include "common/rng.hpp"
#include "search/open_list.hpp"

using namespace ranav;

namespace {

// What a best-first search knows about a cell.
struct CellState {
  bool open = false;
  OpenEntry<uint64_t> live{};  // the key of its entry while open
};

bool same_entry(const OpenEntry<uint64_t>& a, const OpenEntry<uint64_t>& b) {
  return a.k1 == b.k1 && a.k2 == b.k2 && a.index == b.index;
}

}  // namespace

TEST_CASE("updating keys in place pops as pushing fresh entries and skipping the stale ones", "[search]") {
  for (const uint64_t seed : {3u, 17u, 40u}) {
    RandomStream rng(seed);
    const uint32_t cells = 60;
    std::vector<CellState> state(cells);
    IndexedOpenList<uint64_t> indexed;
    OpenList<uint64_t> reference;  // fresh entry per key change, stale ones skipped at pop
    indexed.begin_search(cells);
    size_t pops = 0, updates_up = 0, updates_down = 0;
    for (int step = 0; step < 4000; ++step) {
      const bool reach = indexed.empty() || rng.index(5) < 3;
      if (reach) {
        const uint32_t i = static_cast<uint32_t>(rng.index(cells));
        // Few distinct keys: ties on k1 and on (k1, k2) are common; keys move both ways.
        const OpenEntry<uint64_t> e{rng.index(6), rng.index(3), i};
        if (state[i].open) {
          const bool up = PopsLater{}(e, state[i].live);
          (up ? updates_up : updates_down) += same_entry(e, state[i].live) ? 0 : 1;
          REQUIRE(indexed.contains(i));
          indexed.update(e);
        } else {
          REQUIRE_FALSE(indexed.contains(i));
          indexed.push(e);
        }
        state[i].open = true;
        state[i].live = e;
        reference.push(e);
      } else {
        OpenEntry<uint64_t> want;
        for (;;) {  // the reference's next live entry
          want = reference.pop();
          const CellState& s = state[want.index];
          if (s.open && same_entry(want, s.live)) break;
        }
        const OpenEntry<uint64_t> got = indexed.pop();
        INFO("seed " << seed << " step " << step);
        REQUIRE(same_entry(got, want));
        state[got.index].open = false;  // and may be pushed again: the list allows what a search does not
        ++pops;
      }
      size_t open_cells = 0;
      for (const CellState& s : state) open_cells += s.open ? 1 : 0;
      REQUIRE(indexed.size() == open_cells);
    }
    CHECK(pops > 500);
    CHECK(updates_up > 100);
    CHECK(updates_down > 100);
  }
}

TEST_CASE("a new search of the indexed open list holds no cell of the last one", "[search]") {
  IndexedOpenList<uint64_t> open;
  open.begin_search(8);
  open.push({5, 0, 3});
  open.push({2, 0, 6});
  open.push({4, 0, 0});
  open.update({1, 0, 3});
  CHECK(open.top().index == 3);
  open.begin_search(8);
  CHECK(open.empty());
  for (uint32_t i = 0; i < 8; ++i) CHECK_FALSE(open.contains(i));
  open.begin_search(30);
  for (uint32_t i = 0; i < 30; ++i) CHECK_FALSE(open.contains(i));
  open.push({7, 1, 29});
  CHECK(open.contains(29));
  CHECK(open.pop().index == 29);
  CHECK_FALSE(open.contains(29));
}
