// Walks of a joint forest given as parent indices (-1 = a root), shared by the rig finders
// (names, structure, VRM map): ancestry, distances along the parents, paths and children.
// Every walk is bounded by the joint count, so a cycle in the input cannot hang it.
#pragma once

#include <vector>

namespace holostep::runtime::gltf {

// True when `ancestor` is a strict ancestor of `joint`.
bool descends(const std::vector<int>& parents, int joint, int ancestor);
// Steps from `joint` up to `ancestor` (0 when they are the same joint).
int depth_between(const std::vector<int>& parents, int joint, int ancestor);
// Lowest common ancestor of two joints (a joint counts as its own ancestor), or -1.
int common_ancestor(const std::vector<int>& parents, int a, int b);
// The joints strictly between `ancestor` and `joint`, from the ancestor's side down; empty when
// `joint` does not descend from `ancestor`.
std::vector<int> path_between(const std::vector<int>& parents, int ancestor, int joint);
// Each joint's children, in index order.
std::vector<std::vector<int>> children_of(const std::vector<int>& parents);

}  // namespace holostep::runtime::gltf
