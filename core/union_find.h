// core/union_find.h — disjoint sets over 0..n-1 with deterministic roots.
#pragma once
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace sketchlift {

/// Union-find with path halving. The root of a set is always its smallest element, so
/// results never depend on the order of unions (same request, same answer).
class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }

  /// The smallest element of x's set.
  int find(int x) {
    while (parent_[static_cast<std::size_t>(x)] != x) {
      auto& p = parent_[static_cast<std::size_t>(x)];
      p = parent_[static_cast<std::size_t>(p)];
      x = p;
    }
    return x;
  }

  /// Merges the sets of a and b; false when they were already one set.
  bool unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    return true;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace sketchlift
