#include "runtime/gltf/rig_names.h"

#include <algorithm>
#include <cctype>

#include "runtime/gltf/rig_tree.h"

namespace holostep::runtime::gltf {

std::vector<std::string> name_tokens(const std::string& raw) {
  std::string s = raw;
  // Namespaces and paths: "mixamorig:LeftUpLeg", "Armature|thigh_l".
  const auto cut = s.find_last_of(":|");
  if (cut != std::string::npos) s = s.substr(cut + 1);
  std::string lower;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    lower.push_back(std::isalnum(c) != 0 ? static_cast<char>(std::tolower(c)) : '_');
  }
  std::vector<std::string> tokens;
  std::string cur;
  for (const char ch : lower) {
    if (ch == '_') {
      if (!cur.empty()) tokens.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(ch);
    }
  }
  if (!cur.empty()) tokens.push_back(cur);
  // Rig prefixes that say nothing about the joint.
  static const char* const kPrefixes[] = {"mixamorig", "def", "org", "mch", "bip01", "bip001",
                                          "bip",       "j",   "b",   "bn",  "bone",  "jnt"};
  while (tokens.size() > 1 && std::find(std::begin(kPrefixes), std::end(kPrefixes),
                                        tokens.front()) != std::end(kPrefixes)) {
    tokens.erase(tokens.begin());
  }
  return tokens;
}

namespace {

LegRole role_of(const std::string& base) {
  static const char* const kHip[] = {"upleg",     "thigh",  "upperleg", "femur",    "hip",
                                     "legjoint1", "uprleg", "legupper", "thighbone"};
  static const char* const kKnee[] = {"leg",    "calf",     "lowerleg",  "shin",
                                      "knee",   "tibia",    "legjoint2", "lowleg",
                                      "lwrleg", "leglower", "crus"};
  static const char* const kAnkle[] = {"foot", "ankle", "legjoint3"};
  static const char* const kToe[] = {"toebase",   "toe",       "toes",     "ball",    "toe0",
                                     "legjoint5", "legjoint4", "toesbase", "football"};
  const auto in = [&base](const auto& list) {
    return std::find(std::begin(list), std::end(list), base) != std::end(list);
  };
  if (in(kHip)) return LegRole::kHip;
  if (in(kKnee)) return LegRole::kKnee;
  if (in(kAnkle)) return LegRole::kAnkle;
  if (in(kToe)) return LegRole::kToe;
  return LegRole::kNone;
}

std::string join(const std::vector<std::string>& t) {
  std::string s;
  for (const std::string& x : t) s += x;
  return s;
}

}  // namespace

int read_side_and_role(const std::vector<std::string>& t, int (*role_of)(const std::string&),
                       int* role) {
  *role = 0;
  if (t.empty()) return -1;
  // A whole side token anywhere: thigh_l, UpperLeg.L, leg_joint_L_1, Bip01 L Thigh.
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string& w = t[i];
    const int side = w == "l" || w == "left" ? 0 : w == "r" || w == "right" ? 1 : -1;
    if (side < 0) continue;
    std::vector<std::string> rest = t;
    rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
    *role = role_of(join(rest));
    if (*role != 0) return side;
  }
  // A glued side: LeftUpLeg, RightFoot, lfemur, LHip.
  const std::string whole = join(t);
  for (const auto& [prefix, side] :
       {std::pair<const char*, int>{"left", 0}, {"right", 1}, {"l", 0}, {"r", 1}}) {
    const std::string p = prefix;
    if (whole.size() > p.size() && whole.compare(0, p.size(), p) == 0) {
      *role = role_of(whole.substr(p.size()));
      if (*role != 0) return side;
    }
  }
  // Suffix: UpLegLeft, thighL (tokens already split on separators only).
  for (const auto& [suffix, side] :
       {std::pair<const char*, int>{"left", 0}, {"right", 1}, {"l", 0}, {"r", 1}}) {
    const std::string s = suffix;
    if (whole.size() > s.size() && whole.compare(whole.size() - s.size(), s.size(), s) == 0) {
      *role = role_of(whole.substr(0, whole.size() - s.size()));
      if (*role != 0) return side;
    }
  }
  *role = 0;
  return -1;
}

NameReading read_joint_name(const std::string& name) {
  int role = 0;
  const int side = read_side_and_role(
      name_tokens(name), [](const std::string& base) { return static_cast<int>(role_of(base)); },
      &role);
  if (role == 0) return {};
  return {side, static_cast<LegRole>(role)};
}

std::string find_rig_by_names(const std::vector<std::string>& names,
                              const std::vector<int>& parents, FoundRig* out) {
  const int n = static_cast<int>(names.size());
  std::array<std::array<std::vector<int>, 5>, 2> candidates;
  for (int j = 0; j < n; ++j) {
    const NameReading r = read_joint_name(names[static_cast<std::size_t>(j)]);
    if (r.side >= 0 && r.role != LegRole::kNone) {
      candidates[static_cast<std::size_t>(r.side)][static_cast<std::size_t>(r.role)].push_back(j);
    }
  }
  FoundRig rig;
  for (int side = 0; side < 2; ++side) {
    const auto& c = candidates[static_cast<std::size_t>(side)];
    const std::string leg = side == 0 ? "left" : "right";
    // The complete chain with the fewest joints in between.
    int best = -1;
    LegJoints chosen;
    for (const int hip : c[static_cast<std::size_t>(LegRole::kHip)]) {
      for (const int knee : c[static_cast<std::size_t>(LegRole::kKnee)]) {
        if (!descends(parents, knee, hip)) continue;
        for (const int ankle : c[static_cast<std::size_t>(LegRole::kAnkle)]) {
          const bool chained = descends(parents, ankle, knee);
          if (!chained && descends(parents, ankle, hip)) continue;
          // IK-style feet (hung elsewhere) rank after any chained one.
          int cost = depth_between(parents, knee, hip) +
                     (chained ? depth_between(parents, ankle, knee) : 1000);
          int toe = -1;
          for (const int t : c[static_cast<std::size_t>(LegRole::kToe)]) {
            if (descends(parents, t, ankle) &&
                (toe < 0 ||
                 depth_between(parents, t, ankle) < depth_between(parents, toe, ankle))) {
              toe = t;
            }
          }
          if (best < 0 || cost < best) {
            best = cost;
            chosen = {hip, knee, ankle, toe};
          }
        }
      }
    }
    if (best < 0) {
      std::string seen;
      for (int role = 1; role <= 3; ++role) {
        for (const int j : c[static_cast<std::size_t>(role)]) {
          seen += (seen.empty() ? "" : ", ") + names[static_cast<std::size_t>(j)];
        }
      }
      return "no " + leg + " leg found by joint names (need a hip, knee and ankle chain such as " +
             (side == 0 ? "LeftUpLeg/LeftLeg/LeftFoot, thigh_l/calf_l/foot_l, "
                          "UpperLeg.L/LowerLeg.L/Foot.L or leg_joint_L_1/2/3"
                        : "RightUpLeg/RightLeg/RightFoot, thigh_r/calf_r/foot_r, "
                          "UpperLeg.R/LowerLeg.R/Foot.R or leg_joint_R_1/2/3") +
             (seen.empty() ? std::string("; none of its joints matched")
                           : "; matched only: " + seen) +
             "); name the joints with --rig-map";
    }
    rig.legs[static_cast<std::size_t>(side)] = chosen;
  }
  rig.pelvis = common_ancestor(parents, rig.legs[0].hip, rig.legs[1].hip);
  if (rig.pelvis < 0) return "the two legs have no common ancestor joint to serve as the pelvis";
  *out = rig;
  return "";
}

}  // namespace holostep::runtime::gltf
