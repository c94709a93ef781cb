#include "runtime/gltf/gltf_character.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "runtime/gltf/clip_sampler.h"
#include "runtime/gltf/gltf_accessor.h"
#include "runtime/gltf/rig_finding.h"
#include "runtime/gltf/rig_names.h"
#include "runtime/gltf/rig_structure.h"
#include "runtime/gltf/rig_tree.h"
#include "runtime/gltf/vrm_humanoid.h"

namespace holostep::runtime::gltf {
namespace {

// A file larger than this is refused before it is read (tinygltf takes 32-bit lengths).
constexpr std::size_t kMaxFileBytes = std::size_t{1} << 30;
// Without a skinned mesh, the highest joint (the head) stands at about this share of the body
// height (Winter's anthropometry: top of the neck 0.87, head centre ~0.93).
constexpr double kHeadJointHeightShare = 0.94;
// Rest heights that read as a human in metres, centimetres or millimetres.
constexpr double kMinHumanM = 0.3;
constexpr double kMaxHumanM = 3.0;
// The layered clip is resampled at this rate.
constexpr float kLayerRateHz = 30.0f;

bool no_image_decoding(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                       const unsigned char*, int, void*) {
  return true;  // images are passed through untouched: the motion never needs their pixels
}

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

std::string node_label(const tinygltf::Model& m, int node) {
  const std::string& n = m.nodes[static_cast<std::size_t>(node)].name;
  return "node " + std::to_string(node) + (n.empty() ? std::string() : " '" + n + "'");
}

// A node's local transform (TRS or matrix), or "" error.
std::string node_local(const tinygltf::Model& m, int node, glm::dmat4* out) {
  const tinygltf::Node& n = m.nodes[static_cast<std::size_t>(node)];
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16 || !all_finite(n.matrix)) {
      return node_label(m, node) + " has a non-finite or malformed matrix";
    }
    *out = glm::make_mat4(n.matrix.data());
    return "";
  }
  if ((!n.translation.empty() && n.translation.size() != 3) ||
      (!n.rotation.empty() && n.rotation.size() != 4) ||
      (!n.scale.empty() && n.scale.size() != 3) || !all_finite(n.translation) ||
      !all_finite(n.rotation) || !all_finite(n.scale)) {
    return node_label(m, node) + " has a non-finite or malformed translation, rotation or scale";
  }
  glm::dmat4 t(1.0);
  if (!n.translation.empty()) {
    t = glm::translate(t, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
  }
  if (!n.rotation.empty()) {
    glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    const double len = glm::length(q);
    if (!(std::abs(len - 1.0) < 1e-2)) return node_label(m, node) + " has a non-unit rotation";
    t = t * glm::mat4_cast(q / len);
  }
  if (!n.scale.empty()) t = glm::scale(t, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
  *out = t;
  return "";
}

// A joint's rest TRS from its node (a matrix is decomposed; it must be a similarity).
std::string joint_rest(const tinygltf::Model& m, int node, JointTransform* out, bool* was_matrix) {
  const tinygltf::Node& n = m.nodes[static_cast<std::size_t>(node)];
  *was_matrix = !n.matrix.empty();
  if (n.matrix.empty()) {
    JointTransform r;
    if (!n.translation.empty()) {
      r.translation = {static_cast<float>(n.translation[0]), static_cast<float>(n.translation[1]),
                       static_cast<float>(n.translation[2])};
    }
    if (!n.rotation.empty()) {
      glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
      q /= glm::length(q);
      r.rotation = glm::quat(static_cast<float>(q.w), static_cast<float>(q.x),
                             static_cast<float>(q.y), static_cast<float>(q.z));
    }
    if (!n.scale.empty()) {
      r.scale = {static_cast<float>(n.scale[0]), static_cast<float>(n.scale[1]),
                 static_cast<float>(n.scale[2])};
    }
    *out = r;
    return "";
  }
  glm::dmat4 mat;
  std::string err = node_local(m, node, &mat);
  if (!err.empty()) return err;
  glm::dvec3 axes[3] = {glm::dvec3(mat[0]), glm::dvec3(mat[1]), glm::dvec3(mat[2])};
  const glm::dvec3 s(glm::length(axes[0]), glm::length(axes[1]), glm::length(axes[2]));
  if (!(s.x > 1e-12 && s.y > 1e-12 && s.z > 1e-12)) {
    return node_label(m, node) + " has a degenerate matrix";
  }
  glm::dmat3 r(axes[0] / s.x, axes[1] / s.y, axes[2] / s.z);
  if (glm::determinant(r) < 0.0 || std::abs(glm::dot(r[0], r[1])) > 1e-4 ||
      std::abs(glm::dot(r[0], r[2])) > 1e-4 || std::abs(glm::dot(r[1], r[2])) > 1e-4) {
    return node_label(m, node) + ": its matrix has shear or mirroring and cannot be animated";
  }
  const glm::dquat q = glm::normalize(glm::quat_cast(r));
  out->translation = glm::vec3(mat[3]);
  out->rotation = glm::quat(static_cast<float>(q.w), static_cast<float>(q.x),
                            static_cast<float>(q.y), static_cast<float>(q.z));
  out->scale = glm::vec3(s);
  return "";
}

std::string read_file(const std::string& path, std::string* bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open the file";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) return "cannot read the file";
  if (static_cast<std::size_t>(size) > kMaxFileBytes) return "the file is larger than 1 GiB";
  in.seekg(0, std::ios::beg);
  bytes->resize(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(bytes->data(), size)) return "cannot read the file";
  return "";
}

// Skinned-mesh extent of the rest pose in world units: lowest and highest vertex.
bool skinned_extent(const tinygltf::Model& m, int skin, const std::vector<glm::dmat4>& joint_world,
                    const std::vector<glm::dmat4>& inverse_bind, double* lo, double* hi,
                    std::string* error) {
  bool any = false;
  *lo = std::numeric_limits<double>::infinity();
  *hi = -std::numeric_limits<double>::infinity();
  for (const tinygltf::Node& node : m.nodes) {
    if (node.skin != skin || node.mesh < 0 ||
        static_cast<std::size_t>(node.mesh) >= m.meshes.size()) {
      continue;
    }
    for (const tinygltf::Primitive& prim :
         m.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
      const auto pos = prim.attributes.find("POSITION");
      const auto joints = prim.attributes.find("JOINTS_0");
      const auto weights = prim.attributes.find("WEIGHTS_0");
      if (pos == prim.attributes.end() || joints == prim.attributes.end() ||
          weights == prim.attributes.end()) {
        continue;
      }
      std::vector<float> p;
      std::vector<float> w;
      std::vector<std::uint32_t> j;
      std::string err = read_floats(m, pos->second, 3, &p);
      if (err.empty()) err = read_floats(m, weights->second, 4, &w);
      if (err.empty()) err = read_uints(m, joints->second, 4, &j);
      if (err.empty() && (w.size() != p.size() / 3 * 4 || j.size() != w.size())) {
        err = "POSITION, JOINTS_0 and WEIGHTS_0 have different counts";
      }
      if (!err.empty()) {
        *error = "mesh " + std::to_string(node.mesh) + ": " + err;
        return false;
      }
      for (std::size_t v = 0; v < p.size() / 3; ++v) {
        const glm::dvec4 x(p[3 * v], p[3 * v + 1], p[3 * v + 2], 1.0);
        glm::dvec4 world(0.0);
        double total = 0.0;
        for (int k = 0; k < 4; ++k) {
          const std::uint32_t ji = j[4 * v + static_cast<std::size_t>(k)];
          const double wk = w[4 * v + static_cast<std::size_t>(k)];
          if (wk == 0.0) continue;
          if (ji >= joint_world.size()) {
            *error = "mesh " + std::to_string(node.mesh) + ": a vertex names joint " +
                     std::to_string(ji) + " of a " + std::to_string(joint_world.size()) +
                     "-joint skin";
            return false;
          }
          world += wk * (joint_world[ji] * (inverse_bind[ji] * x));
          total += wk;
        }
        if (!(total > 0.0) || !std::isfinite(world.y)) continue;
        const double y = world.y / total;
        *lo = std::min(*lo, y);
        *hi = std::max(*hi, y);
        any = true;
      }
    }
  }
  return any;
}

std::string resolve_rig_name(const std::string& name, const std::vector<int>& node_joints,
                             const tinygltf::Model& m, const std::vector<int>& joint_nodes,
                             int* joint) {
  if (name.empty()) {
    *joint = -1;
    return "";
  }
  if (name[0] == '#') {
    const std::string digits = name.substr(1);
    if (digits.empty() || digits.size() > 7 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return "'" + name + "' is not #<node index>";
    }
    const int node = std::stoi(digits);
    if (static_cast<std::size_t>(node) >= node_joints.size() ||
        node_joints[static_cast<std::size_t>(node)] < 0) {
      return "node " + digits + " is not a joint of the skin";
    }
    *joint = node_joints[static_cast<std::size_t>(node)];
    return "";
  }
  int found = -1;
  for (std::size_t j = 0; j < joint_nodes.size(); ++j) {
    if (m.nodes[static_cast<std::size_t>(joint_nodes[j])].name == name) {
      if (found >= 0) return "two joints are named '" + name + "'; use #<node index>";
      found = static_cast<int>(j);
    }
  }
  if (found < 0) return "no joint is named '" + name + "'";
  *joint = found;
  return "";
}

// The rig map's joints as a candidate of rig_finding.h (legs only when the map has them).
std::string resolve_rig_map(const RigMap& map, const std::vector<int>& node_joints,
                            const tinygltf::Model& m, const std::vector<int>& joint_nodes,
                            const std::vector<int>& joint_parents, RigCandidate* out) {
  RigCandidate c;
  c.label = "rig map";
  const auto resolve = [&](const std::string& name, int* target) {
    return resolve_rig_name(name, node_joints, m, joint_nodes, target);
  };
  c.has_legs = map.has_legs;
  if (map.has_legs) {
    for (int side = 0; side < 2; ++side) {
      const RigMap::Leg& l = map.legs[static_cast<std::size_t>(side)];
      LegJoints& leg = c.rig.legs[static_cast<std::size_t>(side)];
      for (const auto& [name, target] : {std::pair<const std::string*, int*>{&l.hip, &leg.hip},
                                         {&l.knee, &leg.knee},
                                         {&l.ankle, &leg.ankle},
                                         {&l.toe, &leg.toe}}) {
        std::string e = resolve(*name, target);
        if (!e.empty()) return e;
      }
    }
    if (!map.pelvis.empty()) {
      std::string e = resolve(map.pelvis, &c.rig.pelvis);
      if (!e.empty()) return e;
    } else {
      c.rig.pelvis = common_ancestor(joint_parents, c.rig.legs[0].hip, c.rig.legs[1].hip);
      if (c.rig.pelvis < 0) return "the two hips have no common ancestor joint";
    }
  }
  for (int side = 0; side < 2; ++side) {
    const RigMap::Arm& a = map.arms[static_cast<std::size_t>(side)];
    ArmJoints& arm = c.body.arms[static_cast<std::size_t>(side)];
    for (const auto& [name, target] :
         {std::pair<const std::string*, int*>{&a.clavicle, &arm.clavicle},
          {&a.upper, &arm.upper},
          {&a.lower, &arm.lower},
          {&a.hand, &arm.hand}}) {
      std::string e = resolve(*name, target);
      if (!e.empty()) return e;
    }
  }
  for (const std::string& name : map.spine) {
    int j = -1;
    std::string e = resolve(name, &j);
    if (!e.empty()) return e;
    c.body.spine.push_back(j);
  }
  for (const auto& [name, target] :
       {std::pair<const std::string*, int*>{&map.neck, &c.body.neck}, {&map.head, &c.body.head}}) {
    std::string e = resolve(*name, target);
    if (!e.empty()) return e;
  }
  *out = c;
  return "";
}

}  // namespace

std::string parse_rig_map(const std::string& json_text, RigMap* out) {
  const nlohmann::json j = nlohmann::json::parse(json_text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return "not a JSON object";
  if (!j.contains("schema") || !j["schema"].is_string() || j["schema"] != "holostep.rig-map/1") {
    return "\"schema\" must be \"holostep.rig-map/1\"";
  }
  const auto name_of = [](const nlohmann::json& v, std::string* s) -> bool {
    if (v.is_string()) {
      *s = v.get<std::string>();
      return !s->empty();
    }
    if (v.is_number_unsigned()) {
      *s = "#" + std::to_string(v.get<std::uint64_t>());
      return true;
    }
    return false;
  };
  RigMap map;
  if (j.contains("pelvis") && !j["pelvis"].is_null() && !name_of(j["pelvis"], &map.pelvis)) {
    return "\"pelvis\" must be a joint name or a node index";
  }
  const auto optional_name = [&name_of](const nlohmann::json& obj, const char* field,
                                        std::string* target) {
    return !obj.contains(field) || obj[field].is_null() || name_of(obj[field], target);
  };
  const bool upper_body =
      j.contains("arms") || j.contains("spine") || j.contains("neck") || j.contains("head");
  // Legs: both or (with an upper-body part) neither, so a map naming only the arms is valid.
  map.has_legs = j.contains("left") || j.contains("right") || !upper_body;
  for (int side = 0; side < 2 && map.has_legs; ++side) {
    const char* key = side == 0 ? "left" : "right";
    if (!j.contains(key) || !j[key].is_object())
      return std::string("\"") + key + "\" must be an object";
    const nlohmann::json& leg = j[key];
    RigMap::Leg& l = map.legs[static_cast<std::size_t>(side)];
    for (const auto& [field, target] : {std::pair<const char*, std::string*>{"hip", &l.hip},
                                        {"knee", &l.knee},
                                        {"ankle", &l.ankle}}) {
      if (!leg.contains(field) || !name_of(leg[field], target)) {
        return std::string("\"") + key + "." + field + "\" must be a joint name or a node index";
      }
    }
    if (!optional_name(leg, "toe", &l.toe)) {
      return std::string("\"") + key + ".toe\" must be a joint name, a node index or null";
    }
  }
  if (j.contains("arms")) {
    const nlohmann::json& arms = j["arms"];
    if (!arms.is_object()) return "\"arms\" must be an object with \"left\" and/or \"right\"";
    for (int side = 0; side < 2; ++side) {
      const char* key = side == 0 ? "left" : "right";
      if (!arms.contains(key) || arms[key].is_null()) continue;
      if (!arms[key].is_object()) return std::string("\"arms.") + key + "\" must be an object";
      RigMap::Arm& a = map.arms[static_cast<std::size_t>(side)];
      for (const auto& [field, target] :
           {std::pair<const char*, std::string*>{"clavicle", &a.clavicle},
            {"upper", &a.upper},
            {"lower", &a.lower},
            {"hand", &a.hand}}) {
        if (!optional_name(arms[key], field, target)) {
          return std::string("\"arms.") + key + "." + field +
                 "\" must be a joint name, a node index or null";
        }
      }
      if (a.upper.empty() && (!a.lower.empty() || !a.hand.empty() || !a.clavicle.empty())) {
        return std::string("\"arms.") + key + ".upper\" is needed with the other arm joints";
      }
    }
  }
  if (j.contains("spine") && !j["spine"].is_null()) {
    if (!j["spine"].is_array()) return "\"spine\" must be an array of joints, lowest first";
    for (const nlohmann::json& v : j["spine"]) {
      std::string s;
      if (!name_of(v, &s)) return "\"spine\" must hold joint names or node indices";
      map.spine.push_back(s);
    }
  }
  if (!optional_name(j, "neck", &map.neck)) return "\"neck\" must be a joint name or a node index";
  if (!optional_name(j, "head", &map.head)) return "\"head\" must be a joint name or a node index";
  *out = map;
  return "";
}

LoadResult load_character_file(const std::string& path, const LoadOptions& options) {
  std::string bytes;
  const std::string err = read_file(path, &bytes);
  if (!err.empty()) return {nullptr, path + ": " + err};
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  return load_character_bytes(bytes, path, dir, options);
}

LoadResult load_character_bytes(const std::string& bytes, const std::string& source,
                                const std::string& base_dir, const LoadOptions& options) {
  if (bytes.size() > kMaxFileBytes) return {nullptr, source + ": the file is larger than 1 GiB"};
  if (bytes.empty()) return {nullptr, source + ": the file is empty"};
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&no_image_decoding, nullptr);
  tinygltf::Model model;
  std::string err;
  std::string warn;
  const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  bool ok = false;
  if (binary) {
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn,
                                     reinterpret_cast<const unsigned char*>(bytes.data()),
                                     static_cast<unsigned int>(bytes.size()), base_dir);
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                    static_cast<unsigned int>(bytes.size()), base_dir);
  }
  if (!ok) {
    std::string reason = err.empty() ? "not a glTF 2.0 file" : err;
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == ' ')) reason.pop_back();
    return {nullptr, source + ": cannot read as glTF (" + reason + ")"};
  }
  return load_character_model(std::move(model), source, options);
}

LoadResult load_character_model(tinygltf::Model model, const std::string& source,
                                const LoadOptions& options) {
  auto file = std::make_unique<CharacterFile>();
  const auto fail = [&source](const std::string& why) {
    return LoadResult{nullptr, source + ": " + why};
  };
  const tinygltf::Model& m = model;
  const int node_count = static_cast<int>(m.nodes.size());

  // Node hierarchy: one parent per node, no cycles.
  std::vector<int> parent(static_cast<std::size_t>(node_count), -1);
  for (int i = 0; i < node_count; ++i) {
    for (const int c : m.nodes[static_cast<std::size_t>(i)].children) {
      if (c < 0 || c >= node_count)
        return fail(node_label(m, i) + " has a child index out of range");
      if (parent[static_cast<std::size_t>(c)] >= 0 || c == i) {
        return fail(node_label(m, c) +
                    " has two parents (or is its own child): the node hierarchy "
                    "is not a tree (joint cycle)");
      }
      parent[static_cast<std::size_t>(c)] = i;
    }
  }
  for (int i = 0; i < node_count; ++i) {
    int steps = 0;
    for (int p = parent[static_cast<std::size_t>(i)]; p >= 0;
         p = parent[static_cast<std::size_t>(p)]) {
      if (++steps > node_count)
        return fail(node_label(m, i) + " is part of a node cycle (joint cycle)");
    }
  }

  // World transforms of every node (double precision); a node whose transform is broken counts
  // as the identity until the skin is known (below: refused if a joint depends on it).
  std::vector<glm::dmat4> local(static_cast<std::size_t>(node_count));
  std::vector<std::string> local_error(static_cast<std::size_t>(node_count));
  for (int i = 0; i < node_count; ++i) {
    local_error[static_cast<std::size_t>(i)] =
        node_local(m, i, &local[static_cast<std::size_t>(i)]);
    if (!local_error[static_cast<std::size_t>(i)].empty()) {
      local[static_cast<std::size_t>(i)] = glm::dmat4(1.0);
    }
  }
  std::vector<glm::dmat4> world(static_cast<std::size_t>(node_count));
  std::vector<char> done(static_cast<std::size_t>(node_count), 0);
  for (int i = 0; i < node_count; ++i) {
    std::vector<int> chain;
    for (int p = i; p >= 0 && !done[static_cast<std::size_t>(p)];
         p = parent[static_cast<std::size_t>(p)]) {
      chain.push_back(p);
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int p = parent[static_cast<std::size_t>(*it)];
      world[static_cast<std::size_t>(*it)] =
          p < 0 ? local[static_cast<std::size_t>(*it)]
                : world[static_cast<std::size_t>(p)] * local[static_cast<std::size_t>(*it)];
      done[static_cast<std::size_t>(*it)] = 1;
    }
  }

  // The skin.
  if (m.skins.empty()) return fail("the file has no skin (no skinned character to drive)");
  int skin = -1;
  if (!options.skin.empty()) {
    for (std::size_t s = 0; s < m.skins.size(); ++s) {
      if (m.skins[s].name == options.skin) skin = static_cast<int>(s);
    }
    const std::string& o = options.skin;
    if (skin < 0 && o.size() < 6 &&
        std::all_of(o.begin(), o.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      skin = std::stoi(o);
      if (skin >= static_cast<int>(m.skins.size())) skin = -1;
    }
    if (skin < 0) return fail("no skin named or numbered '" + options.skin + "'");
  }
  std::vector<std::string> notes;
  const VrmHumanoid vrm = read_vrm_humanoid(m);
  notes.insert(notes.end(), vrm.notes.begin(), vrm.notes.end());
  if (skin < 0) {
    // The skin that has two legs (a rig map or VRM map given, by joint names, else by shape);
    // among those the one with the most joints.
    int best_joints = -1;
    for (std::size_t s = 0; s < m.skins.size(); ++s) {
      std::vector<std::string> names;
      std::vector<int> parents;
      std::vector<int> local(static_cast<std::size_t>(node_count), -1);
      bool valid = true;
      for (std::size_t k = 0; k < m.skins[s].joints.size(); ++k) {
        const int nd = m.skins[s].joints[k];
        if (nd < 0 || nd >= node_count) {
          valid = false;
          break;
        }
        local[static_cast<std::size_t>(nd)] = static_cast<int>(k);
      }
      if (!valid) continue;
      for (const int nd : m.skins[s].joints) {
        names.push_back(m.nodes[static_cast<std::size_t>(nd)].name);
        int p = parent[static_cast<std::size_t>(nd)];
        while (p >= 0 && local[static_cast<std::size_t>(p)] < 0)
          p = parent[static_cast<std::size_t>(p)];
        parents.push_back(p < 0 ? -1 : local[static_cast<std::size_t>(p)]);
      }
      FoundRig rig;
      const int vrm_hips = vrm_bone_node(vrm, "hips");
      bool legs = options.rig_map != nullptr ||
                  (vrm_hips >= 0 && vrm_hips < node_count &&
                   local[static_cast<std::size_t>(vrm_hips)] >= 0) ||
                  find_rig_by_names(names, parents, &rig).empty();
      if (!legs) {
        std::vector<glm::dvec3> positions;
        for (const int nd : m.skins[s].joints)
          positions.emplace_back(world[static_cast<std::size_t>(nd)][3]);
        StructureRig shape;
        legs = find_legs_by_structure(parents, positions, &shape).empty();
      }
      const int count = static_cast<int>(m.skins[s].joints.size());
      if (legs && count > best_joints) {
        best_joints = count;
        skin = static_cast<int>(s);
      }
    }
    if (skin < 0) skin = 0;  // none has legs: the first, and the rig step says why
    if (m.skins.size() > 1) {
      notes.push_back("the file has " + std::to_string(m.skins.size()) + " skins; using skin " +
                      std::to_string(skin) +
                      (m.skins[static_cast<std::size_t>(skin)].name.empty()
                           ? std::string()
                           : " '" + m.skins[static_cast<std::size_t>(skin)].name + "'") +
                      " (--skin chooses another)");
    }
  }
  const tinygltf::Skin& sk = m.skins[static_cast<std::size_t>(skin)];
  const int n = static_cast<int>(sk.joints.size());
  if (n == 0) return fail("skin " + std::to_string(skin) + " has no joints");
  if (n > kMaxCharacterJoints) return fail("skin " + std::to_string(skin) + " has too many joints");
  std::vector<int> node_joints(static_cast<std::size_t>(node_count), -1);
  for (int j = 0; j < n; ++j) {
    const int nd = sk.joints[static_cast<std::size_t>(j)];
    if (nd < 0 || nd >= node_count)
      return fail("skin joint " + std::to_string(j) + " names a missing node");
    if (node_joints[static_cast<std::size_t>(nd)] >= 0) {
      return fail(node_label(m, nd) + " is listed twice in the skin's joints");
    }
    node_joints[static_cast<std::size_t>(nd)] = j;
  }

  // A broken transform matters only on the way to a joint: the skin's joints and their
  // ancestors. Elsewhere (a camera, a prop) it is left alone.
  for (int i = 0; i < node_count; ++i) {
    const std::string& e = local_error[static_cast<std::size_t>(i)];
    if (e.empty()) continue;
    bool on_path = node_joints[static_cast<std::size_t>(i)] >= 0;
    for (int j = 0; j < n && !on_path; ++j) {
      for (int p = parent[static_cast<std::size_t>(sk.joints[static_cast<std::size_t>(j)])]; p >= 0;
           p = parent[static_cast<std::size_t>(p)]) {
        on_path = on_path || p == i;
      }
    }
    if (on_path) return fail(e);
  }
  RawCharacter raw;
  raw.joints.resize(static_cast<std::size_t>(n));
  std::vector<glm::dmat4> root_offset(static_cast<std::size_t>(n), glm::dmat4(1.0));
  std::vector<int> joint_parents(static_cast<std::size_t>(n), -1);
  int matrix_joints = 0;
  for (int j = 0; j < n; ++j) {
    const int nd = sk.joints[static_cast<std::size_t>(j)];
    RawJoint& rj = raw.joints[static_cast<std::size_t>(j)];
    rj.name = m.nodes[static_cast<std::size_t>(nd)].name;
    bool was_matrix = false;
    const std::string e = joint_rest(m, nd, &rj.rest, &was_matrix);
    if (!e.empty()) return fail(e);
    matrix_joints += was_matrix ? 1 : 0;
    glm::dmat4 offset(1.0);
    int p = parent[static_cast<std::size_t>(nd)];
    while (p >= 0 && node_joints[static_cast<std::size_t>(p)] < 0) {
      offset = local[static_cast<std::size_t>(p)] * offset;
      p = parent[static_cast<std::size_t>(p)];
    }
    rj.parent = p < 0 ? -1 : node_joints[static_cast<std::size_t>(p)];
    joint_parents[static_cast<std::size_t>(j)] = rj.parent;
    root_offset[static_cast<std::size_t>(j)] = offset;  // for a root: its ancestors' world
  }
  if (sk.skeleton < 0)
    notes.push_back("the skin names no skeleton root; the joints' own hierarchy is used");

  // Inverse bind matrices (identity when absent, as the spec says).
  std::vector<glm::dmat4> inverse_bind(static_cast<std::size_t>(n), glm::dmat4(1.0));
  if (sk.inverseBindMatrices >= 0) {
    std::vector<float> ibm;
    const std::string e = read_floats(m, sk.inverseBindMatrices, 16, &ibm);
    if (!e.empty()) return fail("inverse bind matrices: " + e);
    if (ibm.size() != static_cast<std::size_t>(n) * 16) {
      return fail("the skin has " + std::to_string(n) + " joints but " +
                  std::to_string(ibm.size() / 16) + " inverse bind matrices");
    }
    for (const float v : ibm) {
      if (!std::isfinite(v)) return fail("an inverse bind matrix is not finite");
    }
    for (int j = 0; j < n; ++j) {
      inverse_bind[static_cast<std::size_t>(j)] =
          glm::dmat4(glm::make_mat4(ibm.data() + 16 * static_cast<std::size_t>(j)));
    }
  } else {
    notes.push_back("the skin has no inverse bind matrices (identity, per the glTF spec)");
  }

  // Rest extent in file units: the skinned mesh, else the joints.
  std::vector<glm::dmat4> joint_world(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    joint_world[static_cast<std::size_t>(j)] =
        world[static_cast<std::size_t>(sk.joints[static_cast<std::size_t>(j)])];
  }
  double lo = 0.0;
  double hi = 0.0;
  std::string mesh_error;
  const bool from_mesh = skinned_extent(m, skin, joint_world, inverse_bind, &lo, &hi, &mesh_error);
  if (!mesh_error.empty()) return fail(mesh_error);
  if (!from_mesh) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (const glm::dmat4& w : joint_world) {
      lo = std::min(lo, w[3].y);
      hi = std::max(hi, w[3].y);
    }
    hi = lo + (hi - lo) / kHeadJointHeightShare;
    notes.push_back("no mesh is skinned to the skin: ground and height estimated from the joints");
  }
  const double height_units = hi - lo;
  if (!(height_units > 0.0) || !std::isfinite(height_units)) {
    return fail("the character has no height in its rest pose");
  }
  double mpu = options.metres_per_unit;
  if (mpu == 0.0) {
    if (height_units >= kMinHumanM && height_units <= kMaxHumanM) {
      mpu = 1.0;
    } else if (height_units >= 100 * kMinHumanM && height_units <= 100 * kMaxHumanM) {
      mpu = 0.01;
    } else if (height_units >= 1000 * kMinHumanM && height_units <= 1000 * kMaxHumanM) {
      mpu = 0.001;
    } else {
      std::ostringstream os;
      os << "the rest height is " << height_units
         << " units, not a human height in metres, centimetres or millimetres; give "
            "--metres-per-unit";
      return fail(os.str());
    }
    if (mpu != 1.0) {
      notes.push_back("rest height " + std::to_string(height_units) + " units: read as " +
                      (mpu == 0.01 ? "centimetres" : "millimetres"));
    }
  } else if (!(mpu > 0.0) || !std::isfinite(mpu)) {
    return fail("--metres-per-unit must be a positive number");
  }
  const glm::dmat4 units = glm::scale(glm::dmat4(1.0), glm::dvec3(mpu));
  for (int j = 0; j < n; ++j) {
    RawJoint& rj = raw.joints[static_cast<std::size_t>(j)];
    const glm::dmat4 offset = rj.parent < 0 ? units * root_offset[static_cast<std::size_t>(j)]
                                            : root_offset[static_cast<std::size_t>(j)];
    rj.parent_offset = glm::mat4(offset);
  }
  raw.ground_height_m = static_cast<float>(lo * mpu);
  raw.rest_height_m = static_cast<float>(height_units * mpu);

  // Pelvis, legs and upper body (rig_finding.h): the rig map, the VRM map, names, the shape.
  std::vector<RigCandidate> given;
  if (options.rig_map != nullptr) {
    RigCandidate c;
    const std::string e =
        resolve_rig_map(*options.rig_map, node_joints, m, sk.joints, joint_parents, &c);
    if (!e.empty()) return fail("rig map: " + e);
    given.push_back(c);
  }
  if (!vrm.extension.empty()) {
    const VrmRig v = vrm_rig(vrm, node_joints, &notes);
    RigCandidate c;
    c.label = "VRM humanoid (" + vrm.extension + ")";
    c.has_legs = v.legs_ok;
    c.rig = v.rig;
    c.body = v.body;
    given.push_back(c);
  }
  RigFinding found;
  {
    std::vector<std::string> names;
    std::vector<glm::dvec3> positions;
    names.reserve(raw.joints.size());
    positions.reserve(joint_world.size());
    for (const RawJoint& rj : raw.joints) names.push_back(rj.name);
    for (const glm::dmat4& w : joint_world) positions.emplace_back(w[3]);
    const std::string e = find_rig(names, joint_parents, positions, given, &found, &notes);
    if (!e.empty()) return fail(e);
  }
  raw.pelvis = found.rig.pelvis;
  raw.legs = found.rig.legs;
  raw.body = found.body;

  // The layered clip.
  if (!options.layer_clip.empty()) {
    const int a = find_animation(m, options.layer_clip);
    if (a < 0) return fail("no animation named '" + options.layer_clip + "' to layer");
    Clip clip;
    const std::string e = read_clip(m, a, node_joints, &clip);
    if (!e.empty()) return fail(e);
    const int frames = std::max(1, static_cast<int>(std::lround(clip.duration_s * kLayerRateHz)));
    std::vector<JointTransform> pose(static_cast<std::size_t>(n));
    raw.layer_rotations.reserve(static_cast<std::size_t>(frames) * static_cast<std::size_t>(n));
    for (int f = 0; f < frames; ++f) {
      for (int j = 0; j < n; ++j)
        pose[static_cast<std::size_t>(j)] = raw.joints[static_cast<std::size_t>(j)].rest;
      sample_clip(clip, static_cast<float>(f) / kLayerRateHz, pose);
      for (const JointTransform& p : pose) raw.layer_rotations.push_back(p.rotation);
    }
    raw.layer_rate_hz = kLayerRateHz;
    raw.layer_name = clip.name;
  }

  Character character;
  const std::string e = build_character(raw, &character);
  if (!e.empty()) return fail(e);

  // The document as it will be written: joints as TRS, and a metre scale above the scene.
  if (matrix_joints > 0) {
    for (int j = 0; j < n; ++j) {
      tinygltf::Node& node =
          model.nodes[static_cast<std::size_t>(sk.joints[static_cast<std::size_t>(j)])];
      if (node.matrix.empty()) continue;
      const JointTransform& r = raw.joints[static_cast<std::size_t>(j)].rest;
      node.matrix.clear();
      node.translation = {r.translation.x, r.translation.y, r.translation.z};
      node.rotation = {r.rotation.x, r.rotation.y, r.rotation.z, r.rotation.w};
      node.scale = {r.scale.x, r.scale.y, r.scale.z};
    }
    notes.push_back(std::to_string(matrix_joints) +
                    " joint(s) given as a matrix were rewritten as TRS");
  }
  if (mpu != 1.0) {
    tinygltf::Node units_node;
    units_node.name = "holostep_metres";
    units_node.scale = {mpu, mpu, mpu};
    // Every root node goes under it (so whichever scene a viewer shows is in metres).
    for (int i = 0; i < node_count; ++i) {
      if (parent[static_cast<std::size_t>(i)] < 0) units_node.children.push_back(i);
    }
    model.nodes.push_back(units_node);
    file->units_node = node_count;
    for (tinygltf::Scene& scene : model.scenes) {
      scene.nodes = {node_count};
    }
    if (model.scenes.empty()) {
      tinygltf::Scene scene;
      scene.nodes = {node_count};
      model.scenes.push_back(scene);
      model.defaultScene = 0;
    }
  }
  file->source = source;
  file->skin = skin;
  file->joint_nodes = sk.joints;
  file->node_joints = node_joints;
  file->node_joints.resize(model.nodes.size(), -1);
  file->metres_per_unit = static_cast<float>(mpu);
  file->rest_from_mesh = from_mesh;
  file->legs_from = found.legs_from;
  file->arms_from = found.arms_from;
  file->spine_from = found.spine_from;
  file->head_from = found.head_from;
  file->character = std::move(character);
  file->notes = std::move(notes);
  file->model = std::move(model);
  return {std::move(file), ""};
}

}  // namespace holostep::runtime::gltf
