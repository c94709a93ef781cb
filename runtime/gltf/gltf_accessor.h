// Reading a glTF accessor's elements with every offset and length checked against its buffer
// (real files have wrong counts; a bad one is an error, never a read past the end).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace holostep::runtime::gltf {

// The accessor's elements as floats, `components` per element (1 SCALAR, 3 VEC3, 4 VEC4,
// 16 MAT4), element-major. Float, and normalised or plain integer components; sparse
// substitutions applied. Returns "" or the reason.
std::string read_floats(const tinygltf::Model& model, int accessor, int components,
                        std::vector<float>* out);
// Integer components (JOINTS_n, indices).
std::string read_uints(const tinygltf::Model& model, int accessor, int components,
                       std::vector<std::uint32_t>* out);

}  // namespace holostep::runtime::gltf
