#include "runtime/gltf/body_names.h"

#include <algorithm>
#include <limits>

#include "runtime/gltf/rig_names.h"
#include "runtime/gltf/rig_tree.h"

namespace holostep::runtime::gltf {
namespace {

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

template <typename List>
bool in_list(const List& list, const std::string& base) {
  return std::find(std::begin(list), std::end(list), base) != std::end(list);
}

// Arm roles of a name's remainder once the side is read off.
int arm_role_of(const std::string& base) {
  // Mixamo's "Arm" is the upper arm (its forearm is "ForeArm"); RiggedFigure numbers its arm.
  static const char* const kClavicle[] = {"shoulder", "clavicle", "collar", "collarbone", "clav"};
  static const char* const kUpper[] = {"arm",      "upperarm",  "uparm",  "humerus",
                                       "armupper", "armjoint1", "uprarm", "upperarmjoint"};
  static const char* const kLower[] = {"forearm", "lowerarm",  "lowarm", "elbow",
                                       "radius",  "armjoint2", "lwrarm", "armlower"};
  static const char* const kHand[] = {"hand", "wrist", "armjoint3"};
  if (in_list(kClavicle, base)) return static_cast<int>(BodyRole::kClavicle);
  if (in_list(kUpper, base)) return static_cast<int>(BodyRole::kUpperArm);
  if (in_list(kLower, base)) return static_cast<int>(BodyRole::kLowerArm);
  if (in_list(kHand, base)) return static_cast<int>(BodyRole::kHand);
  return 0;
}

// Neck and head: "neck", "neck1", "neck_01" (UE5 also has neck_02: the lowest is taken),
// RiggedFigure's neck_joint_1 / neck_joint_2 (its head), "head".
BodyRole centre_role_of(const std::string& base) {
  if (base == "head" || base == "neckjoint2") return BodyRole::kHead;
  if (base == "neck" || base == "neckjoint1") return BodyRole::kNeck;
  if (base.size() > 4 && base.compare(0, 4, "neck") == 0 && all_digits(base.substr(4))) {
    return BodyRole::kNeck;
  }
  return BodyRole::kNone;
}

int nearest(const std::vector<int>& parents, const std::vector<int>& candidates, int ancestor) {
  int best = -1;
  int best_depth = std::numeric_limits<int>::max();
  for (const int c : candidates) {
    if (!descends(parents, c, ancestor)) continue;
    const int d = depth_between(parents, c, ancestor);
    if (d < best_depth) {
      best = c;
      best_depth = d;
    }
  }
  return best;
}

}  // namespace

BodyNameReading read_body_name(const std::string& name) {
  std::vector<std::string> t = name_tokens(name);
  if (t.empty()) return {};
  int role = 0;
  const int side = read_side_and_role(t, &arm_role_of, &role);
  if (role != 0) return {side, static_cast<BodyRole>(role)};
  // Centre joints: no side token; VRM 0.x marks them with a "C" token (J_Bip_C_Head).
  std::string whole;
  for (const std::string& w : t) {
    if (w == "c" || w == "center" || w == "centre") continue;
    if (w == "l" || w == "r" || w == "left" || w == "right") return {};
    whole += w;
  }
  const BodyRole r = centre_role_of(whole);
  if (r == BodyRole::kNone) return {};
  return {-1, r};
}

bool in_leg(const std::vector<int>& parents, const std::array<LegJoints, 2>& legs, int joint) {
  for (const LegJoints& l : legs) {
    for (const int root : {l.hip, l.ankle}) {
      if (root >= 0 && (joint == root || descends(parents, joint, root))) return true;
    }
  }
  return false;
}

std::vector<int> spine_path(const std::vector<int>& parents, int pelvis, const BodyJoints& body) {
  if (pelvis < 0) return {};
  const int top = body.neck >= 0 ? body.neck : body.head;
  if (top >= 0) return path_between(parents, pelvis, top);
  const int l = body.arms[0].upper;
  const int r = body.arms[1].upper;
  if (l < 0 || r < 0) return {};
  const int chest = common_ancestor(parents, l, r);
  if (chest < 0 || !descends(parents, chest, pelvis)) return {};
  std::vector<int> path = path_between(parents, pelvis, chest);
  path.push_back(chest);
  return path;
}

BodyJoints find_body_by_names(const std::vector<std::string>& names,
                              const std::vector<int>& parents, int pelvis,
                              const std::array<LegJoints, 2>& legs) {
  BodyJoints body;
  if (pelvis < 0 || names.size() != parents.size()) return body;
  const int n = static_cast<int>(names.size());
  // candidates[side + 1][role]: side -1 (centre) at 0.
  std::array<std::array<std::vector<int>, 7>, 3> candidates;
  for (int j = 0; j < n; ++j) {
    if (!descends(parents, j, pelvis) || in_leg(parents, legs, j)) continue;
    const BodyNameReading r = read_body_name(names[static_cast<std::size_t>(j)]);
    if (r.role == BodyRole::kNone) continue;
    const int slot = r.side + 1;  // centre (-1) first
    candidates[static_cast<std::size_t>(slot)][static_cast<std::size_t>(r.role)].push_back(j);
  }
  const auto& centre = candidates[0];
  body.head = nearest(parents, centre[static_cast<std::size_t>(BodyRole::kHead)], pelvis);
  // The neck: the lowest neck-named joint, on the way to the head when there is one.
  int neck_depth = std::numeric_limits<int>::max();
  for (const int c : centre[static_cast<std::size_t>(BodyRole::kNeck)]) {
    if (body.head >= 0 && !descends(parents, body.head, c)) continue;
    const int d = depth_between(parents, c, pelvis);
    if (d < neck_depth) {
      body.neck = c;
      neck_depth = d;
    }
  }
  for (int side = 0; side < 2; ++side) {
    const int slot = side + 1;
    const auto& c = candidates[static_cast<std::size_t>(slot)];
    const auto& uppers = c[static_cast<std::size_t>(BodyRole::kUpperArm)];
    // The chain with the most parts, then the fewest joints in between.
    int best_cost = std::numeric_limits<int>::max();
    for (const int upper : uppers) {
      ArmJoints a;
      a.upper = upper;
      a.lower = nearest(parents, c[static_cast<std::size_t>(BodyRole::kLowerArm)], upper);
      a.hand = a.lower >= 0
                   ? nearest(parents, c[static_cast<std::size_t>(BodyRole::kHand)], a.lower)
                   : -1;
      int clavicle_depth = std::numeric_limits<int>::max();
      for (const int k : c[static_cast<std::size_t>(BodyRole::kClavicle)]) {
        if (!descends(parents, upper, k)) continue;
        const int d = depth_between(parents, upper, k);
        if (d < clavicle_depth) {
          a.clavicle = k;
          clavicle_depth = d;
        }
      }
      const int missing = (a.lower < 0) + (a.hand < 0) + (a.clavicle < 0);
      const int cost = 1000 * missing +
                       (a.lower >= 0 ? depth_between(parents, a.lower, upper) : 0) +
                       (a.hand >= 0 ? depth_between(parents, a.hand, a.lower) : 0) +
                       depth_between(parents, upper, pelvis);
      if (cost < best_cost) {
        best_cost = cost;
        body.arms[static_cast<std::size_t>(side)] = a;
      }
    }
  }
  body.spine = spine_path(parents, pelvis, body);
  return body;
}

}  // namespace holostep::runtime::gltf
