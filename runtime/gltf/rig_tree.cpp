#include "runtime/gltf/rig_tree.h"

#include <algorithm>
#include <cstddef>

namespace holostep::runtime::gltf {

bool descends(const std::vector<int>& parents, int joint, int ancestor) {
  if (joint < 0 || static_cast<std::size_t>(joint) >= parents.size()) return false;
  int steps = 0;
  for (int p = parents[static_cast<std::size_t>(joint)];
       p >= 0 && steps <= static_cast<int>(parents.size());
       p = parents[static_cast<std::size_t>(p)], ++steps) {
    if (p == ancestor) return true;
  }
  return false;
}

int depth_between(const std::vector<int>& parents, int joint, int ancestor) {
  int d = 0;
  for (int p = joint; p >= 0 && p != ancestor && d <= static_cast<int>(parents.size());
       p = parents[static_cast<std::size_t>(p)]) {
    ++d;
  }
  return d;
}

int common_ancestor(const std::vector<int>& parents, int a, int b) {
  int steps = 0;
  for (int x = a; x >= 0 && steps <= static_cast<int>(parents.size());
       x = parents[static_cast<std::size_t>(x)], ++steps) {
    if (x == b || descends(parents, b, x)) return x;
  }
  return -1;
}

std::vector<int> path_between(const std::vector<int>& parents, int ancestor, int joint) {
  std::vector<int> path;
  if (!descends(parents, joint, ancestor)) return path;
  for (int p = parents[static_cast<std::size_t>(joint)]; p >= 0 && p != ancestor;
       p = parents[static_cast<std::size_t>(p)]) {
    path.push_back(p);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<std::vector<int>> children_of(const std::vector<int>& parents) {
  std::vector<std::vector<int>> children(parents.size());
  for (std::size_t j = 0; j < parents.size(); ++j) {
    const int p = parents[j];
    if (p >= 0 && static_cast<std::size_t>(p) < parents.size()) {
      children[static_cast<std::size_t>(p)].push_back(static_cast<int>(j));
    }
  }
  return children;
}

}  // namespace holostep::runtime::gltf
