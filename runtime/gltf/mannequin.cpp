#include "runtime/gltf/mannequin.h"

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "runtime/gltf/gltf_buffer.h"

namespace holostep::runtime::gltf {
namespace {

struct JointSpec {
  const char* name;
  int parent;        // index in this table, -1 for the root
  glm::vec3 offset;  // from the parent, metres (rest rotations are all identity)
};

// Proportions of a 1.75 m adult (hip 0.92 m, knee 0.50 m, ankle 0.09 m, shoulder 1.42 m).
constexpr std::array<JointSpec, kMannequinJointCount> kJoints = {{
    {"root", -1, {0.0f, 0.0f, 0.0f}},           {"pelvis", 0, {0.0f, 0.98f, 0.0f}},
    {"spine_01", 1, {0.0f, 0.10f, -0.01f}},     {"spine_02", 2, {0.0f, 0.13f, 0.0f}},
    {"spine_03", 3, {0.0f, 0.13f, 0.01f}},      {"neck_01", 4, {0.0f, 0.15f, 0.0f}},
    {"head", 5, {0.0f, 0.08f, 0.01f}},          {"clavicle_l", 4, {0.03f, 0.09f, 0.0f}},
    {"upperarm_l", 7, {0.15f, -0.01f, 0.0f}},   {"lowerarm_l", 8, {0.04f, -0.28f, 0.0f}},
    {"hand_l", 9, {0.02f, -0.26f, 0.02f}},      {"clavicle_r", 4, {-0.03f, 0.09f, 0.0f}},
    {"upperarm_r", 11, {-0.15f, -0.01f, 0.0f}}, {"lowerarm_r", 12, {-0.04f, -0.28f, 0.0f}},
    {"hand_r", 13, {-0.02f, -0.26f, 0.02f}},    {"thigh_l", 1, {0.09f, -0.06f, 0.0f}},
    {"calf_l", 15, {0.0f, -0.42f, 0.015f}},     {"foot_l", 16, {0.0f, -0.41f, -0.015f}},
    {"ball_l", 17, {0.0f, -0.065f, 0.13f}},     {"thigh_r", 1, {-0.09f, -0.06f, 0.0f}},
    {"calf_r", 19, {0.0f, -0.42f, 0.015f}},     {"foot_r", 20, {0.0f, -0.41f, -0.015f}},
    {"ball_r", 21, {0.0f, -0.065f, 0.13f}},
}};

struct BoxSpec {
  int joint;
  glm::vec3 centre;  // rest world position, metres
  glm::vec3 half;    // half extents
};

constexpr std::array<BoxSpec, 21> kBoxes = {{
    {1, {0.0f, 0.95f, 0.0f}, {0.14f, 0.07f, 0.09f}},           // pelvis
    {2, {0.0f, 1.14f, -0.005f}, {0.13f, 0.06f, 0.085f}},       // belly
    {3, {0.0f, 1.27f, 0.0f}, {0.15f, 0.07f, 0.095f}},          // chest
    {4, {0.0f, 1.39f, 0.005f}, {0.16f, 0.06f, 0.095f}},        // upper chest
    {5, {0.0f, 1.52f, 0.005f}, {0.04f, 0.04f, 0.04f}},         // neck
    {6, {0.0f, 1.655f, 0.02f}, {0.08f, 0.095f, 0.10f}},        // head (top at 1.75 m)
    {7, {0.10f, 1.43f, 0.0f}, {0.07f, 0.03f, 0.04f}},          // shoulder l
    {8, {0.20f, 1.28f, 0.0f}, {0.04f, 0.14f, 0.045f}},         // upper arm l
    {9, {0.23f, 1.01f, 0.01f}, {0.035f, 0.13f, 0.04f}},        // forearm l
    {10, {0.245f, 0.82f, 0.025f}, {0.02f, 0.06f, 0.045f}},     // hand l
    {11, {-0.10f, 1.43f, 0.0f}, {0.07f, 0.03f, 0.04f}},        // shoulder r
    {12, {-0.20f, 1.28f, 0.0f}, {0.04f, 0.14f, 0.045f}},       // upper arm r
    {13, {-0.23f, 1.01f, 0.01f}, {0.035f, 0.13f, 0.04f}},      // forearm r
    {14, {-0.245f, 0.82f, 0.025f}, {0.02f, 0.06f, 0.045f}},    // hand r
    {15, {0.09f, 0.71f, 0.0075f}, {0.065f, 0.21f, 0.07f}},     // thigh l
    {16, {0.09f, 0.295f, 0.0075f}, {0.05f, 0.205f, 0.055f}},   // shin l
    {17, {0.09f, 0.05f, 0.035f}, {0.045f, 0.05f, 0.095f}},     // foot l (heel -0.06 .. ball 0.13)
    {18, {0.09f, 0.02f, 0.165f}, {0.045f, 0.02f, 0.035f}},     // toes l
    {19, {-0.09f, 0.71f, 0.0075f}, {0.065f, 0.21f, 0.07f}},    // thigh r
    {20, {-0.09f, 0.295f, 0.0075f}, {0.05f, 0.205f, 0.055f}},  // shin r
    {21, {-0.09f, 0.05f, 0.035f}, {0.045f, 0.05f, 0.095f}},    // foot r
}};
// The right toes: kept apart so the table above stays one line per box.
constexpr BoxSpec kRightToes = {22, {-0.09f, 0.02f, 0.165f}, {0.045f, 0.02f, 0.035f}};

struct MeshData {
  std::vector<float> positions, normals, weights;
  std::vector<std::uint8_t> joints;
  std::vector<std::uint16_t> indices;
};

void add_box(const BoxSpec& b, MeshData& m) {
  // Six faces, four vertices each (flat normals), two triangles each, counter-clockwise outside.
  static const int kAxes[6][3] = {{0, 1, 2}, {0, 1, 2}, {1, 2, 0}, {1, 2, 0}, {2, 0, 1}, {2, 0, 1}};
  for (int f = 0; f < 6; ++f) {
    const int n = kAxes[f][0];
    const int u = kAxes[f][1];
    const int v = kAxes[f][2];
    const float sign = f % 2 == 0 ? 1.0f : -1.0f;
    const auto base = static_cast<std::uint16_t>(m.positions.size() / 3);
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      glm::vec3 p = b.centre;
      p[n] += sign * b.half[n];
      p[u] += c[0] * b.half[u];
      p[v] += sign * c[1] * b.half[v];  // mirrored on the negative face keeps the winding outward
      glm::vec3 normal(0.0f);
      normal[n] = sign;
      m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
      m.normals.insert(m.normals.end(), {normal.x, normal.y, normal.z});
      m.joints.insert(m.joints.end(), {static_cast<std::uint8_t>(b.joint), 0, 0, 0});
      m.weights.insert(m.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    }
    for (const int k : {0, 1, 2, 0, 2, 3})
      m.indices.push_back(static_cast<std::uint16_t>(base + k));
  }
}

}  // namespace

tinygltf::Model make_mannequin() {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "HoloStep mannequin";
  model.buffers.emplace_back();

  MeshData mesh;
  for (const BoxSpec& b : kBoxes) add_box(b, mesh);
  add_box(kRightToes, mesh);

  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = append_float_accessor(model, mesh.positions, TINYGLTF_TYPE_VEC3,
                                                      TINYGLTF_TARGET_ARRAY_BUFFER, true);
  prim.attributes["NORMAL"] = append_float_accessor(model, mesh.normals, TINYGLTF_TYPE_VEC3,
                                                    TINYGLTF_TARGET_ARRAY_BUFFER, false);
  {
    tinygltf::Accessor a;
    a.bufferView =
        append_view(model, mesh.joints.data(), mesh.joints.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    a.type = TINYGLTF_TYPE_VEC4;
    a.count = mesh.joints.size() / 4;
    model.accessors.push_back(a);
    prim.attributes["JOINTS_0"] = static_cast<int>(model.accessors.size()) - 1;
  }
  prim.attributes["WEIGHTS_0"] = append_float_accessor(model, mesh.weights, TINYGLTF_TYPE_VEC4,
                                                       TINYGLTF_TARGET_ARRAY_BUFFER, false);
  {
    tinygltf::Accessor a;
    a.bufferView = append_view(model, mesh.indices.data(), mesh.indices.size() * 2,
                               TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = mesh.indices.size();
    model.accessors.push_back(a);
    prim.indices = static_cast<int>(model.accessors.size()) - 1;
  }
  prim.material = 0;
  tinygltf::Mesh m;
  m.name = "mannequin_body";
  m.primitives.push_back(prim);
  model.meshes.push_back(m);

  tinygltf::Material mat;
  mat.name = "mannequin_grey";
  mat.pbrMetallicRoughness.baseColorFactor = {0.62, 0.66, 0.72, 1.0};
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = 0.7;
  model.materials.push_back(mat);

  // Node 0: the skinned mesh (a scene root, as the spec recommends); nodes 1..: the joints.
  tinygltf::Node body;
  body.name = "mannequin";
  body.mesh = 0;
  body.skin = 0;
  model.nodes.push_back(body);
  std::array<glm::vec3, kMannequinJointCount> world{};
  tinygltf::Skin skin;
  skin.name = "mannequin_skeleton";
  std::vector<float> ibm;
  for (int j = 0; j < kMannequinJointCount; ++j) {
    const JointSpec& s = kJoints[static_cast<std::size_t>(j)];
    tinygltf::Node node;
    node.name = s.name;
    if (s.offset != glm::vec3(0.0f)) node.translation = {s.offset.x, s.offset.y, s.offset.z};
    model.nodes.push_back(node);
    world[static_cast<std::size_t>(j)] =
        s.offset + (s.parent < 0 ? glm::vec3(0.0f) : world[static_cast<std::size_t>(s.parent)]);
    if (s.parent >= 0)
      model.nodes[static_cast<std::size_t>(s.parent) + 1].children.push_back(j + 1);
    skin.joints.push_back(j + 1);
    const glm::vec3 w = world[static_cast<std::size_t>(j)];
    const float m4[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -w.x, -w.y, -w.z, 1};
    ibm.insert(ibm.end(), m4, m4 + 16);
  }
  skin.inverseBindMatrices = append_float_accessor(model, ibm, TINYGLTF_TYPE_MAT4, 0, false);
  skin.skeleton = 1;
  model.skins.push_back(skin);

  tinygltf::Scene scene;
  scene.name = "mannequin";
  scene.nodes = {0, 1};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return model;
}

}  // namespace holostep::runtime::gltf
