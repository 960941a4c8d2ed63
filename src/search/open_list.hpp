// The open list every grid search here uses (A*, R-A*, D* Lite): a 4-ary
// heap of entries keyed by (k1, k2, index) that pops the smallest key first,
// in lexicographic order, with the cell index as the last tie-break, so that
// the pop order, and with it every path, is a function of the keys alone
// (whatever the order in which entries were pushed). A search pushes a fresh
// entry when a node's key improves and skips the stale ones when they surface.
//
// A* and R-A* key on (f, ~g) as order-preserving integers (order_bits):
// smallest f, then largest g (the node deepest along its path, which keeps
// the search on one of several equally short paths). D* Lite keys on its
// exact [k1; k2] (octile_cost.hpp).
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "common/order_bits.hpp"

namespace ranav {

/// One entry of an open list.
template <class Key>
struct OpenEntry {
  Key k1;
  Key k2;
  uint32_t index;  // row-major cell index
};

/// The heap order: "a pops after b". std's heap functions keep the greatest
/// element on top, so the entry that pops first is the one nothing pops after.
struct PopsLater {
  template <class E>
  bool operator()(const E& a, const E& b) const {
    if (a.k1 != b.k1) return b.k1 < a.k1;
    if (a.k2 != b.k2) return b.k2 < a.k2;
    return a.index > b.index;
  }
};

/// The key pair of a best-first search's node: f first, then the larger g.
inline OpenEntry<uint64_t> best_first_entry(double f, double g, uint32_t index) {
  return {order_bits(f), ~order_bits(g), index};
}

/// True when best_first_entry() made `e` with this g. A node's g only ever
/// decreases, so the entry that carries its current g is its live one and
/// the others are stale.
inline bool carries_g(const OpenEntry<uint64_t>& e, double g) { return e.k2 == ~order_bits(g); }

/// The children of slot i of a 4-ary heap lie at 4 i + 1 .. 4 i + 4.
constexpr size_t kOpenListArity = 4;

/// The child of slot i of a 4-ary heap in PopsLater order that pops first,
/// or heap.size() when slot i has no child.
template <class E>
size_t first_child(const std::vector<E>& heap, size_t i) {
  const size_t n = heap.size();
  const size_t child = kOpenListArity * i + 1;
  if (child >= n) return n;
  size_t best = child;
  const size_t end = std::min(child + kOpenListArity, n);
  for (size_t c = child + 1; c < end; ++c)
    if (PopsLater{}(heap[best], heap[c])) best = c;
  return best;
}

/// A 4-ary heap of OpenEntry<Key> in PopsLater order: half the depth of a
/// binary heap, so a pop (most of a search's open-list time) moves an entry
/// half as many levels, and a node's four children lie side by side in
/// memory. The order compares every field of an entry, so two entries that
/// tie are the same entry: the pop order is that of any other heap.
template <class Key>
class OpenList {
 public:
  using Entry = OpenEntry<Key>;

  bool empty() const { return heap_.empty(); }
  void clear() { heap_.clear(); }
  void push(const Entry& e) {
    size_t i = heap_.size();
    heap_.push_back(e);
    while (i > 0) {
      const size_t parent = (i - 1) / kOpenListArity;
      if (!pops_before(e, heap_[parent])) break;
      heap_[i] = heap_[parent];
      i = parent;
    }
    heap_[i] = e;
  }
  /// The entry that pops next (the list must not be empty).
  const Entry& top() const { return heap_.front(); }
  /// Removes and returns the top entry (the list must not be empty).
  Entry pop() {
    const Entry first = heap_.front();
    const Entry last = heap_.back();
    heap_.pop_back();
    const size_t n = heap_.size();
    if (n == 0) return first;
    // Sift `last` down from the root along the children that pop first.
    size_t i = 0;
    for (size_t best; (best = first_child(heap_, i)) < n && pops_before(heap_[best], last); i = best)
      heap_[i] = heap_[best];
    heap_[i] = last;
    return first;
  }

 private:
  static bool pops_before(const Entry& a, const Entry& b) { return PopsLater{}(b, a); }
  std::vector<Entry> heap_;
};

}  // namespace ranav
