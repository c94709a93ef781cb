#include "plugin/wasm/skeleton_json.h"

#include <cmath>
#include <exception>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "runtime/planner/json_number.h"

namespace holostep::runtime {
namespace {

using nlohmann::json;

// ---- writer ----------------------------------------------------------------------------------

void number(std::string& out, float v) { detail::append_number(out, v); }

void numbers(std::string& out, const float* v, int n) {
  out += '[';
  for (int i = 0; i < n; ++i) {
    if (i > 0) out += ',';
    number(out, v[i]);
  }
  out += ']';
}

void vec3(std::string& out, const glm::vec3& v) {
  const float a[3] = {v.x, v.y, v.z};
  numbers(out, a, 3);
}

void quat(std::string& out, const glm::quat& q) {  // glTF order x, y, z, w
  const float a[4] = {q.x, q.y, q.z, q.w};
  numbers(out, a, 4);
}

// A JSON string: names come from glTF files, so quotes, backslashes and controls are escaped.
void text(std::string& out, const std::string& s) {
  out += json(s).dump(-1, ' ', false, json::error_handler_t::replace);
}

void leg(std::string& out, const LegJoints& l) {
  out += "{\"hip\":" + std::to_string(l.hip) + ",\"knee\":" + std::to_string(l.knee) +
         ",\"ankle\":" + std::to_string(l.ankle) + ",\"toe\":" + std::to_string(l.toe) + "}";
}

void arm(std::string& out, const ArmJoints& a) {
  out += "{\"clavicle\":" + std::to_string(a.clavicle) + ",\"upper\":" + std::to_string(a.upper) +
         ",\"lower\":" + std::to_string(a.lower) + ",\"hand\":" + std::to_string(a.hand) + "}";
}

// ---- reader ----------------------------------------------------------------------------------

struct FieldError {
  std::string where;
  std::string why;
};

const json& member(const json& obj, const char* key, const std::string& where) {
  if (!obj.is_object() || !obj.contains(key)) throw FieldError{where + key, "missing"};
  return obj[key];
}

float finite_float(const json& v, const std::string& where) {
  if (!v.is_number()) throw FieldError{where, "expected a number"};
  const double d = v.get<double>();
  if (!std::isfinite(d) || std::abs(d) > 3.0e38) throw FieldError{where, "not a finite number"};
  return static_cast<float>(d);
}

int index(const json& v, const std::string& where, int count) {
  if (!v.is_number_integer()) throw FieldError{where, "expected a joint index (integer)"};
  const auto i = v.get<long long>();
  if (i < -1 || i >= count) {
    throw FieldError{
        where, std::to_string(i) + " is not -1 or a joint index below " + std::to_string(count)};
  }
  return static_cast<int>(i);
}

void floats(const json& v, float* out, int n, const std::string& where) {
  if (!v.is_array() || v.size() != static_cast<std::size_t>(n)) {
    throw FieldError{where, "expected " + std::to_string(n) + " numbers"};
  }
  for (int i = 0; i < n; ++i) {
    out[i] = finite_float(v[static_cast<std::size_t>(i)], where + "[" + std::to_string(i) + "]");
  }
}

glm::vec3 read_vec3(const json& v, const std::string& where) {
  float a[3];
  floats(v, a, 3, where);
  return {a[0], a[1], a[2]};
}

glm::quat read_quat(const json& v, const std::string& where) {
  float a[4];
  floats(v, a, 4, where);
  return {a[3], a[0], a[1], a[2]};  // glm (w, x, y, z) from glTF (x, y, z, w)
}

LegJoints read_leg(const json& v, const std::string& where, int count) {
  LegJoints l;
  l.hip = index(member(v, "hip", where), where + "hip", count);
  l.knee = index(member(v, "knee", where), where + "knee", count);
  l.ankle = index(member(v, "ankle", where), where + "ankle", count);
  l.toe = index(member(v, "toe", where), where + "toe", count);
  return l;
}

ArmJoints read_arm(const json& v, const std::string& where, int count) {
  ArmJoints a;
  a.clavicle = index(member(v, "clavicle", where), where + "clavicle", count);
  a.upper = index(member(v, "upper", where), where + "upper", count);
  a.lower = index(member(v, "lower", where), where + "lower", count);
  a.hand = index(member(v, "hand", where), where + "hand", count);
  return a;
}

void parse(const json& doc, RawCharacter& raw, SkeletonPlacement& placement) {
  if (!doc.is_object()) throw FieldError{"character", "expected a JSON object"};
  const json& schema = member(doc, "schema", "");
  if (!schema.is_string() || schema.get<std::string>().rfind("holostep.skeleton/1", 0) != 0) {
    throw FieldError{"schema", "expected \"holostep.skeleton/1\""};
  }
  if (doc.contains("source") && doc["source"].is_string()) {
    placement.source = doc["source"].get<std::string>();
  }
  placement.scene_scale = finite_float(member(doc, "scene_scale", ""), "scene_scale");
  if (!(placement.scene_scale > 0.0f)) throw FieldError{"scene_scale", "not positive"};
  const json& joints = member(doc, "joints", "");
  if (!joints.is_array() || joints.empty()) throw FieldError{"joints", "expected a non-empty list"};
  if (joints.size() > static_cast<std::size_t>(kMaxCharacterJoints)) {
    throw FieldError{"joints", "more than " + std::to_string(kMaxCharacterJoints) + " joints"};
  }
  const int n = static_cast<int>(joints.size());
  raw.joints.resize(static_cast<std::size_t>(n));
  placement.nodes.assign(static_cast<std::size_t>(n), -1);
  for (int j = 0; j < n; ++j) {
    const json& jj = joints[static_cast<std::size_t>(j)];
    const std::string where = "joints[" + std::to_string(j) + "].";
    RawJoint& rj = raw.joints[static_cast<std::size_t>(j)];
    const json& name = member(jj, "name", where);
    if (!name.is_string()) throw FieldError{where + "name", "expected a string"};
    rj.name = name.get<std::string>();
    const json& node = member(jj, "node", where);
    if (!node.is_number_integer() || node.get<long long>() < 0 ||
        node.get<long long>() > (1LL << 30)) {
      throw FieldError{where + "node", "expected a glTF node index"};
    }
    placement.nodes[static_cast<std::size_t>(j)] = static_cast<int>(node.get<long long>());
    rj.parent = index(member(jj, "parent", where), where + "parent", n);
    const json& offset = member(jj, "offset", where);
    const glm::vec3 t = read_vec3(member(offset, "t", where + "offset."), where + "offset.t");
    const glm::quat r = read_quat(member(offset, "r", where + "offset."), where + "offset.r");
    const float s = finite_float(member(offset, "s", where + "offset."), where + "offset.s");
    rj.parent_offset = glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(r) *
                       glm::scale(glm::mat4(1.0f), glm::vec3(s));
    const json& rest = member(jj, "rest", where);
    rj.rest.translation = read_vec3(member(rest, "t", where + "rest."), where + "rest.t");
    rj.rest.rotation = read_quat(member(rest, "r", where + "rest."), where + "rest.r");
    rj.rest.scale = read_vec3(member(rest, "s", where + "rest."), where + "rest.s");
  }
  raw.pelvis = index(member(doc, "pelvis", ""), "pelvis", n);
  const json& legs = member(doc, "legs", "");
  raw.legs[0] = read_leg(member(legs, "left", "legs."), "legs.left.", n);
  raw.legs[1] = read_leg(member(legs, "right", "legs."), "legs.right.", n);
  const json& body = member(doc, "body", "");
  const json& arms = member(body, "arms", "body.");
  raw.body.arms[0] = read_arm(member(arms, "left", "body.arms."), "body.arms.left.", n);
  raw.body.arms[1] = read_arm(member(arms, "right", "body.arms."), "body.arms.right.", n);
  const json& spine = member(body, "spine", "body.");
  if (!spine.is_array()) throw FieldError{"body.spine", "expected a list of joint indices"};
  raw.body.spine.clear();
  for (std::size_t i = 0; i < spine.size(); ++i) {
    raw.body.spine.push_back(index(spine[i], "body.spine[" + std::to_string(i) + "]", n));
  }
  raw.body.neck = index(member(body, "neck", "body."), "body.neck", n);
  raw.body.head = index(member(body, "head", "body."), "body.head", n);
  raw.ground_height_m = finite_float(member(doc, "ground_height_m", ""), "ground_height_m");
  raw.rest_height_m = finite_float(member(doc, "rest_height_m", ""), "rest_height_m");
  raw.layer_rotations.clear();
  raw.layer_rate_hz = 0.0f;
  raw.layer_name.clear();
  const json& layer = member(doc, "layer", "");
  if (!layer.is_null()) {
    const json& name = member(layer, "name", "layer.");
    if (!name.is_string()) throw FieldError{"layer.name", "expected a string"};
    raw.layer_name = name.get<std::string>();
    raw.layer_rate_hz = finite_float(member(layer, "rate_hz", "layer."), "layer.rate_hz");
    const json& rotations = member(layer, "rotations", "layer.");
    if (!rotations.is_array() || rotations.size() % static_cast<std::size_t>(n) != 0) {
      throw FieldError{"layer.rotations", "expected frames x joints quaternions"};
    }
    raw.layer_rotations.reserve(rotations.size());
    for (std::size_t i = 0; i < rotations.size(); ++i) {
      raw.layer_rotations.push_back(
          read_quat(rotations[i], "layer.rotations[" + std::to_string(i) + "]"));
    }
  }
}

}  // namespace

RawCharacter raw_character_of(const Character& c) {
  RawCharacter raw;
  const int n = c.joint_count();
  raw.joints.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const auto u = static_cast<std::size_t>(j);
    RawJoint& rj = raw.joints[u];
    rj.name = c.names[u];
    rj.parent = c.parents[u];
    const ModelTransform& o = c.parent_offsets[u];
    rj.parent_offset = glm::translate(glm::mat4(1.0f), o.translation) * glm::mat4_cast(o.rotation) *
                       glm::scale(glm::mat4(1.0f), glm::vec3(o.scale));
    rj.rest = c.rest_locals[u];
  }
  raw.pelvis = c.pelvis;
  for (int side = 0; side < 2; ++side) {
    raw.legs[static_cast<std::size_t>(side)] = c.legs[static_cast<std::size_t>(side)].joints;
  }
  raw.body = c.body;
  raw.ground_height_m = c.ground_height_m;
  raw.rest_height_m = c.rest_height_m;
  raw.layer_rotations = c.layer_rotations;
  raw.layer_rate_hz = c.layer_rate_hz;
  raw.layer_name = c.layer_name;
  return raw;
}

std::string skeleton_to_json(const Character& c, const SkeletonPlacement& placement) {
  std::string out;
  const int n = c.joint_count();
  out.reserve(512 + 220 * static_cast<std::size_t>(n) + 40 * c.layer_rotations.size());
  out += "{\"schema\":\"";
  out += kSkeletonSchema;
  out += "\",\"source\":";
  text(out, placement.source);
  out += ",\"scene_scale\":";
  number(out, placement.scene_scale);
  out += ",\"joints\":[";
  for (int j = 0; j < n; ++j) {
    const auto u = static_cast<std::size_t>(j);
    if (j > 0) out += ',';
    out += "\n{\"name\":";
    text(out, c.names[u]);
    out += ",\"node\":" + std::to_string(u < placement.nodes.size() ? placement.nodes[u] : j);
    out += ",\"parent\":" + std::to_string(c.parents[u]);
    const ModelTransform& o = c.parent_offsets[u];
    out += ",\"offset\":{\"t\":";
    vec3(out, o.translation);
    out += ",\"r\":";
    quat(out, o.rotation);
    out += ",\"s\":";
    number(out, o.scale);
    out += "},\"rest\":{\"t\":";
    const JointTransform& r = c.rest_locals[u];
    vec3(out, r.translation);
    out += ",\"r\":";
    quat(out, r.rotation);
    out += ",\"s\":";
    vec3(out, r.scale);
    out += "}}";
  }
  out += "],\n\"pelvis\":" + std::to_string(c.pelvis);
  out += ",\"legs\":{\"left\":";
  leg(out, c.legs[0].joints);
  out += ",\"right\":";
  leg(out, c.legs[1].joints);
  out += "},\"body\":{\"arms\":{\"left\":";
  arm(out, c.body.arms[0]);
  out += ",\"right\":";
  arm(out, c.body.arms[1]);
  out += "},\"spine\":[";
  for (std::size_t i = 0; i < c.body.spine.size(); ++i) {
    if (i > 0) out += ',';
    out += std::to_string(c.body.spine[i]);
  }
  out += "],\"neck\":" + std::to_string(c.body.neck) + ",\"head\":" + std::to_string(c.body.head);
  out += "},\"ground_height_m\":";
  number(out, c.ground_height_m);
  out += ",\"rest_height_m\":";
  number(out, c.rest_height_m);
  out += ",\"layer\":";
  if (c.layer_rotations.empty()) {
    out += "null";
  } else {
    out += "{\"name\":";
    text(out, c.layer_name);
    out += ",\"rate_hz\":";
    number(out, c.layer_rate_hz);
    out += ",\"rotations\":[";
    for (std::size_t i = 0; i < c.layer_rotations.size(); ++i) {
      if (i > 0) out += ',';
      quat(out, c.layer_rotations[i]);
    }
    out += "]}";
  }
  out += "}\n";
  return out;
}

SkeletonJsonResult parse_skeleton_json(std::string_view text, RawCharacter* raw,
                                       SkeletonPlacement* placement) {
  SkeletonJsonResult result;
  try {
    const json doc = json::parse(text.begin(), text.end(), nullptr, false);
    if (doc.is_discarded()) {
      result.error = "not JSON";
      return result;
    }
    RawCharacter r;
    SkeletonPlacement p;
    parse(doc, r, p);
    *raw = std::move(r);
    *placement = std::move(p);
    result.ok = true;
  } catch (const FieldError& e) {
    result.error = e.where + ": " + e.why;
  } catch (const std::exception& e) {
    result.error = std::string("character: ") + e.what();
  }
  return result;
}

}  // namespace holostep::runtime
