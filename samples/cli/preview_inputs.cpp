// Reading and checking a preview's inputs (see preview_inputs.h). Inside this file a failed check
// throws a Bad (the file, where, why); each public function turns it into a ReadError value.
#include "samples/cli/preview_inputs.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

namespace holostep::cli {
namespace {

using nlohmann::json;

struct Bad {
  std::string where;
  std::string reason;
};

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Bad{"", std::string("cannot open (") + std::strerror(errno) + ")"};
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Bad{"", "read error"};
  return bytes;
}

json parse_json(const std::string& text, const char* what) {
  json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw Bad{"", std::string("is not JSON, so not ") + what};
  return j;
}

// "holostep.plan/1" or "holostep.plan/1.2" -> ("holostep.plan", 1).
std::optional<std::pair<std::string, int>> split_schema(const std::string& schema) {
  static const std::regex re(R"(^(holostep\.[a-z-]+)/(\d+)(\.\d+)?$)");
  std::smatch m;
  if (!std::regex_match(schema, m, re)) return std::nullopt;
  return std::make_pair(m[1].str(), std::stoi(m[2].str()));
}

const char* family_name(const std::string& family) {
  if (family == "holostep.plan") return "a stepping plan";
  if (family == "holostep.take") return "an analysed take";
  if (family == "holostep.model") return "a stepping model";
  if (family == "holostep.preview") return "a preview manifest";
  if (family == "holostep.take-motion") return "a take's motion";
  return "another HoloStep file";
}

// A file of the wrong kind is named as what it is, so a swapped --plan and --take is plain.
void check_schema(const json& j, const std::string& family, const char* what) {
  const auto expected = family + "/1";
  if (!j.is_object() || !j.contains("schema") || !j["schema"].is_string()) {
    throw Bad{"", std::string("is not ") + what + ": no \"schema\" string (expected \"" + expected +
                      "\")"};
  }
  const std::string schema = j["schema"].get<std::string>();
  const auto parts = split_schema(schema);
  if (!parts || parts->first != family) {
    std::string reason = "is \"" + schema + "\"";
    if (parts) reason += std::string(" (") + family_name(parts->first) + ")";
    reason += std::string(", not ") + what + " (\"" + expected + "\")";
    if (parts && (parts->first == "holostep.plan" || parts->first == "holostep.take") &&
        (family == "holostep.plan" || family == "holostep.take")) {
      reason += ": were --plan and --take swapped?";
    }
    throw Bad{"", reason};
  }
  if (parts->second != 1) throw Bad{"", "is " + schema + ": only major version 1 is read"};
}

const json& field(const json& obj, const std::string& key, const std::string& where) {
  if (!obj.is_object() || !obj.contains(key)) throw Bad{where + key, "is missing"};
  return obj[key];
}

double finite(const json& obj, const std::string& key, const std::string& where) {
  const json& v = field(obj, key, where);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw Bad{where + key, "is not a finite number (" + v.dump() + ")"};
  }
  return v.get<double>();
}

int count(const json& obj, const std::string& key, const std::string& where) {
  const double v = finite(obj, key, where);
  if (v < 0 || v > 1e6 || v != std::floor(v)) throw Bad{where + key, "is not a count"};
  return static_cast<int>(v);
}

std::string foot(const json& obj, const std::string& key, const std::string& where) {
  const json& v = field(obj, key, where);
  if (!v.is_string() || (v != "left" && v != "right")) {
    throw Bad{where + key, "is " + v.dump() + ", not \"left\" or \"right\""};
  }
  return v.get<std::string>();
}

std::string text(const json& obj, const std::string& key, const std::string& where) {
  const json& v = field(obj, key, where);
  if (!v.is_string()) throw Bad{where + key, "is not a string"};
  return v.get<std::string>();
}

const json& list(const json& obj, const std::string& key) {
  const json& v = field(obj, key, "");
  if (!v.is_array()) throw Bad{key, "is not a list"};
  return v;
}

void ground_pose(const json& obj, const std::string& where) {
  for (const char* k : {"x_m", "y_m", "heading_deg"}) finite(obj, k, where);
}

void rest_pose(const json& obj, const std::string& where) {
  for (const char* part : {"pelvis", "left", "right"}) {
    ground_pose(field(obj, part, where), where + part + ".");
  }
}

template <typename T, typename F>
io::Result<T> guarded(const std::string& path, F&& body) {
  try {
    return body();
  } catch (const Bad& bad) {
    return io::ReadError{path, bad.where, bad.reason};
  } catch (const std::exception& e) {  // json type errors, allocation
    return io::ReadError{path, "", e.what()};
  }
}

// --- GLB ---

std::uint32_t u32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

// The JSON chunk of a glTF binary (glTF 2.0 §4.4: 12-byte header, then chunks, JSON first).
json glb_json(const std::string& b) {
  constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
  constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
  if (b.size() < 20 || u32(b, 0) != kMagic) {
    throw Bad{"", "is not a glTF binary (.glb): no \"glTF\" magic at byte 0"};
  }
  if (u32(b, 4) != 2)
    throw Bad{"byte 4", "glTF binary version " + std::to_string(u32(b, 4)) + ", only 2 is read"};
  if (u32(b, 8) != b.size()) {
    throw Bad{"byte 8", "header says " + std::to_string(u32(b, 8)) + " bytes, the file has " +
                            std::to_string(b.size()) + " (truncated?)"};
  }
  const std::uint32_t length = u32(b, 12);
  if (u32(b, 16) != kJsonChunk || length > b.size() - 20) {
    throw Bad{"byte 12", "the first chunk is not a JSON chunk within the file"};
  }
  json j = json::parse(b.begin() + 20, b.begin() + 20 + length, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw Bad{"JSON chunk", "is not a JSON object"};
  return j;
}

const json& array_or_empty(const json& j, const char* key) {
  static const json empty = json::array();
  return j.contains(key) && j[key].is_array() ? j[key] : empty;
}

}  // namespace

std::string normalise_joint_name(const std::string& name) {
  std::string out;
  for (const char c : name) {
    if (std::strchr("[].:/", c) != nullptr && c != '\0') continue;
    out += std::isspace(static_cast<unsigned char>(c))
               ? '_'
               : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

io::Result<FootJointPairs> read_foot_joint_names(const std::string& path) {
  return guarded<FootJointPairs>(path, [&] {
    const json j = parse_json(read_bytes(path), "a foot joint list");
    check_schema(j, "holostep.foot-joints", "a foot joint list");
    FootJointPairs pairs;
    const json& all = list(j, "pairs");
    for (std::size_t i = 0; i < all.size(); ++i) {
      const json& p = all[i];
      if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string()) {
        throw Bad{"pairs[" + std::to_string(i) + "]", "is not [left name, right name]"};
      }
      pairs.emplace_back(p[0].get<std::string>(), p[1].get<std::string>());
    }
    return pairs;
  });
}

io::Result<PlanSummary> read_plan_summary(const std::string& path) {
  return guarded<PlanSummary>(path, [&] {
    const json j = parse_json(read_bytes(path), "a stepping plan");
    check_schema(j, "holostep.plan", "a stepping plan");
    PlanSummary s;
    s.starting_foot = foot(j, "starting_foot", "");
    s.step_count = count(j, "step_count", "");
    s.strategy = text(j, "strategy", "");
    s.duration_s = finite(j, "duration_s", "");
    if (s.duration_s <= 0) throw Bad{"duration_s", "is not positive"};
    rest_pose(field(j, "start", ""), "start.");
    rest_pose(field(j, "final", ""), "final.");
    const json& footprints = list(j, "footprints");
    for (std::size_t i = 0; i < footprints.size(); ++i) {
      const std::string where = "footprints[" + std::to_string(i) + "].";
      const json& fp = footprints[i];
      foot(fp, "foot", where);
      ground_pose(fp, where);
      if (finite(fp, "land_s", where) < finite(fp, "lift_s", where)) {
        throw Bad{where + "land_s", "is before lift_s"};
      }
    }
    if (static_cast<std::size_t>(s.step_count) != footprints.size()) {
      throw Bad{"step_count", "is " + std::to_string(s.step_count) + " but there are " +
                                  std::to_string(footprints.size()) + " footprints"};
    }
    if (j.contains("foot_joints") && !j["foot_joints"].is_null()) {
      const json& fj = j["foot_joints"];
      s.foot_joints =
          std::make_pair(text(fj, "left", "foot_joints."), text(fj, "right", "foot_joints."));
    }
    return s;
  });
}

io::Result<TakeSummary> read_take_summary(const std::string& path) {
  return guarded<TakeSummary>(path, [&] {
    const json j = parse_json(read_bytes(path), "an analysed take");
    check_schema(j, "holostep.take", "an analysed take");
    TakeSummary s;
    const json& start = field(j, "starting_foot", "");
    if (!start.is_null()) s.starting_foot = foot(j, "starting_foot", "");
    s.step_count = count(j, "step_count", "");
    if (j.contains("strategy") && j["strategy"].is_string()) s.strategy = j["strategy"];
    const json& stances = list(j, "stances");
    for (std::size_t i = 0; i < stances.size(); ++i) {
      const std::string where = "stances[" + std::to_string(i) + "].";
      foot(stances[i], "foot", where);
      ground_pose(stances[i], where);
      finite(stances[i], "start_s", where);
      finite(stances[i], "end_s", where);
    }
    s.stance_count = static_cast<int>(stances.size());
    return s;
  });
}

io::Result<TakeMotionSummary> read_take_motion_summary(const std::string& path) {
  return guarded<TakeMotionSummary>(path, [&] {
    const json j = parse_json(read_bytes(path), "a take's motion");
    check_schema(j, "holostep.take-motion", "a take's motion (holostep analyze --motion)");
    TakeMotionSummary s;
    s.rate_hz = finite(j, "rate_hz", "");
    if (!(s.rate_hz > 0.0)) throw Bad{"rate_hz", "is not positive"};
    finite(j, "start_s", "");
    s.samples = count(j, "samples", "");
    const json& points = field(j, "points", "");
    for (const char* part : {"left_foot", "right_foot", "pelvis", "head"}) {
      const std::string where = std::string("points.") + part;
      const json& v = field(points, part, "points.");
      if (std::string(part) == "head" && v.is_null()) continue;
      if (!v.is_array() || v.size() != static_cast<std::size_t>(s.samples)) {
        throw Bad{where, "is not a list of " + std::to_string(s.samples) + " samples"};
      }
      for (std::size_t i = 0; i < v.size(); ++i) {
        const json& p = v[i];
        if (p.is_null()) continue;
        if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
            !p[2].is_number() || !std::isfinite(p[0].get<double>()) ||
            !std::isfinite(p[1].get<double>()) || !std::isfinite(p[2].get<double>())) {
          throw Bad{where + "[" + std::to_string(i) + "]", "is not [x, y, z] or null"};
        }
      }
      if (std::string(part) == "head") s.has_head = true;
    }
    return s;
  });
}

io::Result<GlbSummary> read_glb_summary(const std::string& path, const FootJointPairs& candidates) {
  return guarded<GlbSummary>(path, [&] {
    const json j = glb_json(read_bytes(path));
    const json& nodes = array_or_empty(j, "nodes");
    const json& skins = array_or_empty(j, "skins");
    const json& animations = array_or_empty(j, "animations");
    if (skins.empty()) throw Bad{"", "has no skin: nothing to animate"};
    // three.js skins a node that has both a mesh and a skin; the page needs one.
    std::set<std::size_t> used_skins;
    for (const json& n : nodes) {
      if (n.contains("mesh") && n.contains("skin") && n["skin"].is_number_unsigned() &&
          n["skin"].get<std::size_t>() < skins.size()) {
        used_skins.insert(n["skin"].get<std::size_t>());
      }
    }
    if (used_skins.empty()) {
      throw Bad{"", "has a skin but no skinned mesh (no node with both a mesh and a skin)"};
    }
    if (animations.empty()) throw Bad{"", "has no animation"};

    GlbSummary s;
    std::size_t chosen = 0;
    for (std::size_t i = 0; i < animations.size(); ++i) {
      if (animations[i].value("name", "") == "holostep") {
        chosen = i;
        s.clip_named = true;
        break;
      }
    }
    s.clip = animations[chosen].value("name", "");
    // The clip lasts until its last key: the max of its samplers' input accessors (glTF
    // requires min/max on animation inputs).
    const json& accessors = array_or_empty(j, "accessors");
    for (const json& sampler : array_or_empty(animations[chosen], "samplers")) {
      if (!sampler.contains("input") || !sampler["input"].is_number_unsigned()) continue;
      const std::size_t a = sampler["input"].get<std::size_t>();
      if (a < accessors.size() && accessors[a].contains("max") && accessors[a]["max"].is_array() &&
          !accessors[a]["max"].empty() && accessors[a]["max"][0].is_number()) {
        s.clip_duration_s = std::max(s.clip_duration_s, accessors[a]["max"][0].get<double>());
      }
    }

    std::map<std::string, std::string> joints;  // normalised -> name as written
    for (const std::size_t skin : used_skins) {
      for (const json& joint : array_or_empty(skins[skin], "joints")) {
        if (!joint.is_number_unsigned() || joint.get<std::size_t>() >= nodes.size()) continue;
        const std::string name = nodes[joint.get<std::size_t>()].value("name", "");
        if (!name.empty()) joints.emplace(normalise_joint_name(name), name);
      }
    }
    for (const auto& [left, right] : candidates) {
      const auto l = joints.find(normalise_joint_name(left));
      const auto r = joints.find(normalise_joint_name(right));
      if (l != joints.end() && r != joints.end() && l != r) {
        s.left_foot = l->second;
        s.right_foot = r->second;
        return s;
      }
    }
    std::ostringstream names;
    for (const auto& [key, name] : joints) names << (names.tellp() > 0 ? ", " : "") << name;
    throw Bad{"", "has no left/right foot joints with a known name (its joints: " + names.str() +
                      "); name them with --left-foot and --right-foot"};
  });
}

}  // namespace holostep::cli
