// glTF documents with the quirks real files have, made from the built-in mannequin so that the
// expected answer is known: each keeps the mannequin's world rest pose (and so its motion).
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include <tiny_gltf.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "runtime/gltf/gltf_accessor.h"
#include "runtime/gltf/mannequin.h"

namespace holostep::test {

inline int node_named(const tinygltf::Model& m, const std::string& name) {
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    if (m.nodes[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

inline void set_floats(tinygltf::Model& m, int accessor, const std::vector<float>& values) {
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(accessor)];
  const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
  std::memcpy(m.buffers[0].data.data() + v.byteOffset + a.byteOffset, values.data(),
              values.size() * sizeof(float));
}

// The mannequin under a non-joint "Z_UP" node carrying RiggedFigure's matrix (Z-up -> Y-up), its
// root joint turned back so the world is unchanged.
inline tinygltf::Model z_up_mannequin() {
  tinygltf::Model m = runtime::gltf::make_mannequin();
  const int root = node_named(m, "root");
  tinygltf::Node z;
  z.name = "Z_UP";
  z.matrix = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1};
  z.children = {root};
  // Z_UP rotates -90 degrees about X; the root carries +90 (x, y, z, w).
  const double s = std::sqrt(0.5);
  m.nodes[static_cast<std::size_t>(root)].rotation = {s, 0.0, 0.0, s};
  m.nodes.push_back(z);
  m.scenes[0].nodes = {0, static_cast<int>(m.nodes.size()) - 1};
  m.skins[0].skeleton = -1;
  return m;
}

// Everything `factor` times larger: joint offsets, vertices and inverse bind matrices.
inline tinygltf::Model scaled_mannequin(double factor) {
  tinygltf::Model m = runtime::gltf::make_mannequin();
  for (tinygltf::Node& n : m.nodes) {
    for (double& t : n.translation) t *= factor;
  }
  const int pos = m.meshes[0].primitives[0].attributes.at("POSITION");
  std::vector<float> p;
  runtime::gltf::read_floats(m, pos, 3, &p);
  for (float& v : p) v *= static_cast<float>(factor);
  set_floats(m, pos, p);
  for (double& v : m.accessors[static_cast<std::size_t>(pos)].minValues) v *= factor;
  for (double& v : m.accessors[static_cast<std::size_t>(pos)].maxValues) v *= factor;
  std::vector<float> ibm;
  runtime::gltf::read_floats(m, m.skins[0].inverseBindMatrices, 16, &ibm);
  for (std::size_t k = 0; k < ibm.size(); k += 16) {
    for (int c = 12; c < 15; ++c)
      ibm[k + static_cast<std::size_t>(c)] *= static_cast<float>(factor);
  }
  set_floats(m, m.skins[0].inverseBindMatrices, ibm);
  return m;
}

// Everything in centimetres.
inline tinygltf::Model centimetre_mannequin() { return scaled_mannequin(100.0); }

// No inverse bind matrices: the vertices are moved into their (rigid) joint's space instead, as
// an exporter that omits them must do.
inline tinygltf::Model mannequin_without_ibms() {
  tinygltf::Model m = runtime::gltf::make_mannequin();
  std::vector<float> ibm;
  runtime::gltf::read_floats(m, m.skins[0].inverseBindMatrices, 16, &ibm);
  const tinygltf::Primitive& prim = m.meshes[0].primitives[0];
  std::vector<float> p;
  std::vector<std::uint32_t> j;
  runtime::gltf::read_floats(m, prim.attributes.at("POSITION"), 3, &p);
  runtime::gltf::read_uints(m, prim.attributes.at("JOINTS_0"), 4, &j);
  for (std::size_t v = 0; v < p.size() / 3; ++v) {
    const float* b = ibm.data() + 16 * j[4 * v];
    for (int c = 0; c < 3; ++c) p[3 * v + static_cast<std::size_t>(c)] += b[12 + c];
  }
  set_floats(m, prim.attributes.at("POSITION"), p);
  m.skins[0].inverseBindMatrices = -1;
  return m;
}

inline std::string to_glb_bytes(const tinygltf::Model& m) {
  tinygltf::TinyGLTF w;
  std::ostringstream os;
  w.WriteGltfSceneToStream(&m, os, false, true);
  return os.str();
}

}  // namespace holostep::test
