#include "runtime/gltf/rig_finding.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/gltf/body_names.h"
#include "runtime/gltf/rig_structure.h"
#include "runtime/gltf/rig_tree.h"

namespace holostep::runtime::gltf {
namespace {

const glm::dvec3 kUp(0.0, 1.0, 0.0);
// The pelvis -> head (or neck, or top of the spine) direction of a standing humanoid's rest pose
// is within this of vertical; a quadruped's is near 90.
constexpr double kMaxTrunkFromVerticalDeg = 50.0;

// A part of a source's upper body is usable when its joints hang below the pelvis, outside the
// legs.
bool below_pelvis(const std::vector<int>& parents, const FoundRig& rig, int joint) {
  return joint >= 0 && descends(parents, joint, rig.pelvis) && !in_leg(parents, rig.legs, joint);
}

bool arm_usable(const std::vector<int>& parents, const FoundRig& rig, const ArmJoints& a) {
  if (!below_pelvis(parents, rig, a.upper)) return false;
  for (const int j : {a.clavicle, a.lower, a.hand}) {
    if (j >= 0 && !below_pelvis(parents, rig, j)) return false;
  }
  if (a.lower >= 0 && !descends(parents, a.lower, a.upper)) return false;
  if (a.hand >= 0 && a.lower >= 0 && !descends(parents, a.hand, a.lower)) return false;
  return a.clavicle < 0 || descends(parents, a.upper, a.clavicle);
}

}  // namespace

std::string find_rig(const std::vector<std::string>& names, const std::vector<int>& parents,
                     const std::vector<glm::dvec3>& positions,
                     const std::vector<RigCandidate>& given, RigFinding* out,
                     std::vector<std::string>* notes) {
  RigFinding f;
  std::vector<RigCandidate> sources = given;
  // Legs: the first source that gives both.
  bool legs = false;
  for (const RigCandidate& c : sources) {
    if (c.has_legs) {
      f.rig = c.rig;
      f.legs_from = c.label;
      legs = true;
      break;
    }
  }
  std::string name_error;
  FoundRig by_names;
  name_error = find_rig_by_names(names, parents, &by_names);
  if (!legs && name_error.empty()) {
    f.rig = by_names;
    f.legs_from = "joint names";
    legs = true;
  }
  StructureRig shape;
  const std::string shape_error = find_legs_by_structure(parents, positions, &shape);
  if (!legs) {
    if (!shape_error.empty()) return name_error + "; " + shape_error;
    f.rig = shape.rig;
    f.legs_from = "the skeleton's shape (facing from " + shape.facing_from + ")";
    f.facing = shape.facing;
    legs = true;
  } else {
    glm::dvec3 right = positions[static_cast<std::size_t>(f.rig.legs[1].hip)] -
                       positions[static_cast<std::size_t>(f.rig.legs[0].hip)];
    right.y = 0.0;
    if (glm::length(right) > 0.0) f.facing = glm::normalize(glm::cross(kUp, right));
  }
  // Upper body: names and shape answer after the given maps.
  {
    RigCandidate n;
    n.label = "joint names";
    n.rig = f.rig;
    n.body = find_body_by_names(names, parents, f.rig.pelvis, f.rig.legs);
    n.body.spine.clear();  // the spine is the path to the neck chosen below
    sources.push_back(n);
    RigCandidate s;
    s.label = "the skeleton's shape";
    s.rig = f.rig;
    s.body = find_body_by_structure(parents, positions, f.rig.pelvis, f.rig.legs, f.facing);
    sources.push_back(s);
  }
  std::array<std::string, 2> arm_from = {"not found", "not found"};
  for (int side = 0; side < 2; ++side) {
    for (const RigCandidate& c : sources) {
      const ArmJoints& a = c.body.arms[static_cast<std::size_t>(side)];
      if (a.upper < 0) continue;
      if (!arm_usable(parents, f.rig, a)) {
        notes->push_back(std::string("the ") + c.label + "'s " + (side == 0 ? "left" : "right") +
                         " arm is not a chain below the pelvis outside the legs; ignored");
        continue;
      }
      f.body.arms[static_cast<std::size_t>(side)] = a;
      arm_from[static_cast<std::size_t>(side)] = c.label;
      break;
    }
  }
  f.arms_from =
      arm_from[0] == arm_from[1] ? arm_from[0] : "left " + arm_from[0] + ", right " + arm_from[1];
  f.head_from = "not found";
  for (const RigCandidate& c : sources) {
    if (c.body.head < 0 && c.body.neck < 0) continue;
    const bool ok =
        (c.body.head < 0 || below_pelvis(parents, f.rig, c.body.head)) &&
        (c.body.neck < 0 || below_pelvis(parents, f.rig, c.body.neck)) &&
        (c.body.head < 0 || c.body.neck < 0 || descends(parents, c.body.head, c.body.neck));
    if (!ok) {
      notes->push_back("the " + c.label +
                       "'s neck and head are not a chain below the pelvis; ignored");
      continue;
    }
    f.body.neck = c.body.neck;
    f.body.head = c.body.head;
    f.head_from = c.label;
    break;
  }
  // The spine: as a map lists it, else every joint between the pelvis and the neck found above,
  // else the shape's.
  f.spine_from = "not found";
  for (const RigCandidate& c : sources) {
    if (c.body.spine.empty() || &c == &sources.back()) continue;
    bool ok = true;
    int below = f.rig.pelvis;
    for (const int j : c.body.spine) {
      ok = ok && below_pelvis(parents, f.rig, j) && descends(parents, j, below);
      below = j;
    }
    if (!ok) {
      notes->push_back("the " + c.label +
                       "'s spine is not a chain up from the pelvis (lowest first); ignored");
      continue;
    }
    f.body.spine = c.body.spine;
    f.spine_from = c.label;
    break;
  }
  if (f.body.spine.empty()) {
    f.body.spine = spine_path(parents, f.rig.pelvis, f.body);
    if (!f.body.spine.empty()) f.spine_from = "the joints between the pelvis and the neck";
  }
  if (f.body.spine.empty() && !sources.back().body.spine.empty()) {
    f.body.spine = sources.back().body.spine;
    f.spine_from = sources.back().label;
  }
  // A standing humanoid's trunk rises from the pelvis; a quadruped's runs level.
  const int top = f.body.head >= 0        ? f.body.head
                  : f.body.neck >= 0      ? f.body.neck
                  : !f.body.spine.empty() ? f.body.spine.back()
                                          : -1;
  if (top >= 0) {
    const glm::dvec3 v = positions[static_cast<std::size_t>(top)] -
                         positions[static_cast<std::size_t>(f.rig.pelvis)];
    const double from_vertical = std::atan2(std::hypot(v.x, v.z), v.y) * 180.0 / 3.14159265358979;
    if (from_vertical > kMaxTrunkFromVerticalDeg) {
      const std::string label = names[static_cast<std::size_t>(top)].empty()
                                    ? "joint " + std::to_string(top)
                                    : "'" + names[static_cast<std::size_t>(top)] + "'";
      return "not a humanoid: from the pelvis the trunk runs " +
             std::to_string(static_cast<int>(std::lround(from_vertical))) +
             " degrees from vertical to " + label +
             " (a standing two-legged character's rises within " +
             std::to_string(static_cast<int>(kMaxTrunkFromVerticalDeg)) +
             "), as a four-legged animal's does; HoloStep drives humanoids only";
    }
  }
  *out = f;
  return "";
}

}  // namespace holostep::runtime::gltf
