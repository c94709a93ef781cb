#include "runtime/gltf/rig_structure.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <glm/geometric.hpp>

#include "runtime/gltf/body_names.h"
#include "runtime/gltf/rig_tree.h"

namespace holostep::runtime::gltf {
namespace {

// A toe is the joint after the ankle when it lies at least this share of H ahead of it on the
// ground and not above it by more than kToeAboveAnkleShare.
constexpr double kMinToeShare = 0.015;
constexpr double kToeAboveAnkleShare = 0.01;
// The facing is taken from the toes or the knees when their horizontal offsets are at least
// this share of H.
constexpr double kMinToeFacingShare = 0.01;
constexpr double kMinKneeBendShare = 0.004;
// Two hips are apart when they are at least this share of H apart on the ground.
constexpr double kMinHipSeparationShare = 0.04;
// A hip stands at least this share of H above its ankle.
constexpr double kMinHipAboveAnkleShare = 0.25;
// An arm branch leaves the spine at least this share of H to one side.
constexpr double kMinArmSideShare = 0.04;

const glm::dvec3 kUp(0.0, 1.0, 0.0);

double horizontal_length(const glm::dvec3& v) { return std::hypot(v.x, v.z); }

struct Tree {
  const std::vector<int>& parents;
  const std::vector<glm::dvec3>& pos;
  std::vector<std::vector<int>> children;
  std::vector<int> order;    // parents first
  std::vector<double> low;   // lowest y in each joint's subtree
  std::vector<double> high;  // highest
  double ground = 0.0;
  double height = 0.0;  // H: the joints' height extent

  Tree(const std::vector<int>& p, const std::vector<glm::dvec3>& x)
      : parents(p), pos(x), children(children_of(p)) {
    const std::size_t n = p.size();
    std::vector<int> stack;
    for (std::size_t j = 0; j < n; ++j) {
      if (p[j] < 0) stack.push_back(static_cast<int>(j));
    }
    while (!stack.empty() && order.size() <= n) {
      const int j = stack.back();
      stack.pop_back();
      order.push_back(j);
      for (const int c : children[static_cast<std::size_t>(j)]) stack.push_back(c);
    }
    low.assign(n, std::numeric_limits<double>::infinity());
    high.assign(n, -std::numeric_limits<double>::infinity());
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      const auto j = static_cast<std::size_t>(*it);
      low[j] = std::min(low[j], pos[j].y);
      high[j] = std::max(high[j], pos[j].y);
      const int q = p[j];
      if (q >= 0) {
        low[static_cast<std::size_t>(q)] = std::min(low[static_cast<std::size_t>(q)], low[j]);
        high[static_cast<std::size_t>(q)] = std::max(high[static_cast<std::size_t>(q)], high[j]);
      }
    }
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const glm::dvec3& v : x) {
      lo = std::min(lo, v.y);
      hi = std::max(hi, v.y);
    }
    ground = lo;
    height = hi - lo;
  }

  const glm::dvec3& at(int j) const { return pos[static_cast<std::size_t>(j)]; }

  // From `start`, at each joint the child chosen by `better` (a strict "a beats b"), to a leaf.
  template <typename Better>
  std::vector<int> chain_from(int start, Better better) const {
    std::vector<int> chain = {start};
    int cur = start;
    while (chain.size() <= parents.size()) {
      const auto& ch = children[static_cast<std::size_t>(cur)];
      if (ch.empty()) break;
      int best = ch.front();
      for (const int c : ch) {
        if (better(c, best)) best = c;
      }
      chain.push_back(best);
      cur = best;
    }
    return chain;
  }

  // The farthest any joint of j's subtree is from `from`.
  double reach(int j, const glm::dvec3& from) const {
    double r = 0.0;
    std::vector<int> stack = {j};
    std::size_t visited = 0;
    while (!stack.empty() && visited++ <= parents.size()) {
      const int k = stack.back();
      stack.pop_back();
      r = std::max(r, glm::length(at(k) - from));
      for (const int c : children[static_cast<std::size_t>(k)]) stack.push_back(c);
    }
    return r;
  }
};

// The leg hanging from `start` (see the header), or false.
bool leg_below(const Tree& t, int start, LegJoints* out) {
  const std::vector<int> chain = t.chain_from(start, [&t](int a, int b) {
    return t.low[static_cast<std::size_t>(a)] < t.low[static_cast<std::size_t>(b)];
  });
  const double h = t.height;
  std::size_t a = chain.size();
  for (std::size_t i = 0; i < chain.size(); ++i) {
    if (t.at(chain[i]).y - t.ground <= kAnkleHeightShare * h) {
      a = i;
      break;
    }
  }
  if (a == chain.size() || a < 2) return false;
  LegJoints leg;
  leg.ankle = chain[a];
  const glm::dvec3 ankle = t.at(leg.ankle);
  if (a + 1 < chain.size()) {
    const glm::dvec3 d = t.at(chain[a + 1]) - ankle;
    if (horizontal_length(d) >= kMinToeShare * h && d.y <= kToeAboveAnkleShare * h) {
      leg.toe = chain[a + 1];
    }
  }
  std::size_t k = a;
  for (std::size_t i = a; i-- > 0;) {
    if (glm::length(t.at(chain[i]) - ankle) >= kLongBoneShare * h) {
      k = i;
      break;
    }
  }
  if (k == a) return false;
  leg.knee = chain[k];
  for (std::size_t i = k; i-- > 0;) {
    if (glm::length(t.at(chain[i]) - t.at(leg.knee)) >= kLongBoneShare * h) {
      leg.hip = chain[i];
      break;
    }
  }
  if (leg.hip < 0) return false;
  const double hip_y = t.at(leg.hip).y;
  const double knee_y = t.at(leg.knee).y;
  if (!(hip_y - ankle.y >= kMinHipAboveAnkleShare * h) || !(knee_y < hip_y) ||
      !(ankle.y < knee_y)) {
    return false;
  }
  *out = leg;
  return true;
}

}  // namespace

std::string find_legs_by_structure(const std::vector<int>& parents,
                                   const std::vector<glm::dvec3>& positions, StructureRig* out) {
  if (parents.size() != positions.size() || parents.empty()) return "no joints";
  const Tree t(parents, positions);
  if (!(t.height > 0.0) || !std::isfinite(t.height)) return "the joints have no height";
  const double h = t.height;
  for (const int p : t.order) {
    const auto& ch = t.children[static_cast<std::size_t>(p)];
    if (ch.size() < 2) continue;
    std::vector<LegJoints> legs;
    for (const int c : ch) {
      LegJoints l;
      if (leg_below(t, c, &l)) legs.push_back(l);
    }
    // The two legs most alike (hips level, same length) whose hips are apart on the ground.
    double best = std::numeric_limits<double>::infinity();
    int li = -1;
    int ri = -1;
    const auto length = [&t](const LegJoints& l) {
      return glm::length(t.at(l.knee) - t.at(l.hip)) + glm::length(t.at(l.ankle) - t.at(l.knee));
    };
    for (std::size_t i = 0; i < legs.size(); ++i) {
      for (std::size_t k = i + 1; k < legs.size(); ++k) {
        const glm::dvec3 d = t.at(legs[i].hip) - t.at(legs[k].hip);
        if (horizontal_length(d) < kMinHipSeparationShare * h) continue;
        const double unlike = std::abs(d.y) + std::abs(length(legs[i]) - length(legs[k]));
        if (unlike < best) {
          best = unlike;
          li = static_cast<int>(i);
          ri = static_cast<int>(k);
        }
      }
    }
    if (li < 0) continue;
    std::array<LegJoints, 2> pair = {legs[static_cast<std::size_t>(li)],
                                     legs[static_cast<std::size_t>(ri)]};
    // The facing: toes, else knees, else glTF's front (+Z).
    StructureRig s;
    glm::dvec3 f(0.0);
    for (const LegJoints& l : pair) {
      if (l.toe >= 0) f += t.at(l.toe) - t.at(l.ankle);
    }
    f.y = 0.0;
    if (horizontal_length(f) >= kMinToeFacingShare * h) {
      s.facing_from = "the toes";
    } else {
      f = glm::dvec3(0.0);
      for (const LegJoints& l : pair) {
        f += t.at(l.knee) - 0.5 * (t.at(l.hip) + t.at(l.ankle));
      }
      f.y = 0.0;
      if (horizontal_length(f) >= kMinKneeBendShare * h) {
        s.facing_from = "the knees";
      } else {
        f = glm::dvec3(0.0, 0.0, 1.0);
        s.facing_from = "glTF's +Z front";
      }
    }
    s.facing = glm::normalize(f);
    const glm::dvec3 right = glm::cross(s.facing, kUp);
    if (glm::dot(t.at(pair[0].hip) - t.at(pair[1].hip), right) > 0.0) std::swap(pair[0], pair[1]);
    s.rig.pelvis = p;
    s.rig.legs = pair;
    *out = s;
    return "";
  }
  return "no two legs found by the skeleton's shape (two chains from one joint down to the "
         "ground, each with a hip, knee and ankle at least " +
         std::to_string(static_cast<int>(kLongBoneShare * 100)) + "% of the height apart)";
}

BodyJoints find_body_by_structure(const std::vector<int>& parents,
                                  const std::vector<glm::dvec3>& positions, int pelvis,
                                  const std::array<LegJoints, 2>& legs, const glm::dvec3& facing) {
  BodyJoints body;
  if (parents.size() != positions.size() || pelvis < 0 ||
      static_cast<std::size_t>(pelvis) >= parents.size()) {
    return body;
  }
  const Tree t(parents, positions);
  const double h = t.height;
  if (!(h > 0.0)) return body;
  glm::dvec3 f(facing.x, 0.0, facing.z);
  if (!(horizontal_length(f) > 0.0)) f = glm::dvec3(0.0, 0.0, 1.0);
  const glm::dvec3 right = glm::cross(glm::normalize(f), kUp);
  // The chain going up from the pelvis.
  int up = -1;
  for (const int c : t.children[static_cast<std::size_t>(pelvis)]) {
    if (in_leg(parents, legs, c)) continue;
    bool leads_to_leg = false;
    for (const LegJoints& l : legs) leads_to_leg = leads_to_leg || descends(parents, l.hip, c);
    if (leads_to_leg) continue;
    if (up < 0 || t.high[static_cast<std::size_t>(c)] > t.high[static_cast<std::size_t>(up)]) {
      up = c;
    }
  }
  if (up < 0) return body;
  const std::vector<int> spine = t.chain_from(up, [&t](int a, int b) {
    return t.high[static_cast<std::size_t>(a)] > t.high[static_cast<std::size_t>(b)];
  });
  // Side branches: the longest on each side.
  std::array<int, 2> branch = {-1, -1};
  std::array<std::size_t, 2> branch_at = {0, 0};
  std::array<double, 2> branch_reach = {kArmReachShare * h, kArmReachShare * h};
  for (std::size_t i = 0; i < spine.size(); ++i) {
    const glm::dvec3 from = t.at(spine[i]);
    for (const int c : t.children[static_cast<std::size_t>(spine[i])]) {
      if (i + 1 < spine.size() && c == spine[i + 1]) continue;
      const double r = t.reach(c, from);
      // Which side: the branch's far end (its farthest joint from the spine).
      const std::vector<int> chain = t.chain_from(
          c, [&t, &from](int a, int b) { return t.reach(a, from) > t.reach(b, from); });
      const double side = glm::dot(t.at(chain.back()) - from, right);
      if (std::abs(side) < kMinArmSideShare * h) continue;
      const std::size_t s = side < 0.0 ? 0 : 1;
      if (r > branch_reach[s]) {
        branch_reach[s] = r;
        branch[s] = c;
        branch_at[s] = i;
      }
    }
  }
  std::size_t chest = spine.size();
  for (int s = 0; s < 2; ++s) {
    const int b = branch[static_cast<std::size_t>(s)];
    if (b < 0) continue;
    const glm::dvec3 from = t.at(spine[branch_at[static_cast<std::size_t>(s)]]);
    const std::vector<int> arm =
        t.chain_from(b, [&t, &from](int x, int y) { return t.reach(x, from) > t.reach(y, from); });
    // The two longest consecutive bones are the upper arm and the forearm.
    std::size_t k = 0;
    double best = -1.0;
    for (std::size_t i = 0; i + 2 < arm.size(); ++i) {
      const double len = glm::length(t.at(arm[i + 1]) - t.at(arm[i])) +
                         glm::length(t.at(arm[i + 2]) - t.at(arm[i + 1]));
      if (len > best) {
        best = len;
        k = i;
      }
    }
    ArmJoints& a = body.arms[static_cast<std::size_t>(s)];
    a.upper = arm[k];
    a.lower = k + 1 < arm.size() ? arm[k + 1] : -1;
    a.hand = k + 2 < arm.size() ? arm[k + 2] : -1;
    a.clavicle = k >= 1 ? arm[k - 1] : -1;
    chest = chest == spine.size() ? branch_at[static_cast<std::size_t>(s)]
                                  : std::max(chest, branch_at[static_cast<std::size_t>(s)]);
  }
  if (chest == spine.size()) {
    // No arms: the top joint is the head, the rest the spine.
    if (spine.size() < 2) return body;
    body.head = spine.back();
    body.spine.assign(spine.begin(), spine.end() - 1);
    return body;
  }
  body.spine.assign(spine.begin(), spine.begin() + static_cast<std::ptrdiff_t>(chest) + 1);
  const std::size_t above = spine.size() - chest - 1;
  if (above == 1) {
    body.head = spine[chest + 1];
  } else if (above >= 2) {
    body.neck = spine[chest + 1];
    body.head = spine[chest + 2];
  }
  return body;
}

}  // namespace holostep::runtime::gltf
