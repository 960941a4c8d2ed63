// An open list that holds at most one entry per cell and changes that entry's
// key in place (an indexed 4-ary heap with decrease-key). It pops in the same
// (k1, k2, index) order as OpenList (open_list.hpp), so a search that updates
// a node's entry here instead of pushing a fresh one and skipping the stale
// ones pops the same nodes in the same order: at every pop both lists hold
// the same live entries, and the order is total on them. What it saves is
// the stale pops (about one per expansion in R-A* on the paper scenes) and
// the heap's growth by stale entries.
//
// A key may also grow (R-A* in paper mode: a smaller g through another parent
// can change the directional term by more), so an update sifts either way.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "search/open_list.hpp"

namespace ranav {

template <class Key>
class IndexedOpenList {
 public:
  using Entry = OpenEntry<Key>;

  /// Empties the list for a search over cell indices below `cells`.
  void begin_search(size_t cells) {
    heap_.clear();
    if (position_.size() < cells) position_.resize(cells);
  }
  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }
  /// True when cell i has an entry (i below begin_search's `cells`).
  bool contains(uint32_t i) const {
    const uint32_t p = position_[i];
    return p < heap_.size() && heap_[p].index == i;
  }
  /// Adds e; cell e.index must not have an entry.
  void push(const Entry& e) {
    heap_.push_back(e);
    sift_up(heap_.size() - 1, e);
  }
  /// Gives the entry of cell e.index, which must have one, the key of e.
  void update(const Entry& e) {
    const size_t i = position_[e.index];
    if (pops_before(e, heap_[i]))
      sift_up(i, e);
    else
      sift_down(i, e);
  }
  /// The entry that pops next (the list must not be empty).
  const Entry& top() const { return heap_.front(); }
  /// Removes and returns the top entry (the list must not be empty).
  Entry pop() {
    const Entry first = heap_.front();
    const Entry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) sift_down(0, last);
    return first;
  }

 private:
  static bool pops_before(const Entry& a, const Entry& b) { return PopsLater{}(b, a); }

  // Places e at slot i or above, moving the entries it pops before down.
  void sift_up(size_t i, const Entry& e) {
    while (i > 0) {
      const size_t parent = (i - 1) / kOpenListArity;
      if (!pops_before(e, heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, e);
  }
  // Places e at slot i or below, along the children that pop first.
  void sift_down(size_t i, const Entry& e) {
    for (size_t best; (best = first_child(heap_, i)) < heap_.size() && pops_before(heap_[best], e); i = best)
      place(i, heap_[best]);
    place(i, e);
  }
  void place(size_t i, const Entry& e) {
    heap_[i] = e;
    position_[e.index] = static_cast<uint32_t>(i);
  }

  std::vector<Entry> heap_;
  std::vector<uint32_t> position_;  // per cell: its entry's slot in heap_, when it has one
};

}  // namespace ranav
