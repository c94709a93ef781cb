#include "runtime/gltf/gltf_buffer.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace holostep::runtime::gltf {
namespace {

int components_of(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

void pad_to_4(std::vector<unsigned char>& data) {
  while (data.size() % 4 != 0) data.push_back(0);
}

}  // namespace

int append_view(tinygltf::Model& model, const void* bytes, std::size_t size, int target) {
  if (model.buffers.empty()) model.buffers.emplace_back();
  std::vector<unsigned char>& data = model.buffers[0].data;
  pad_to_4(data);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = size;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(bytes);
  data.insert(data.end(), p, p + size);
  pad_to_4(data);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int append_float_accessor(tinygltf::Model& model, const std::vector<float>& values, int type,
                          int target, bool bounds) {
  const int c = components_of(type);
  tinygltf::Accessor a;
  a.bufferView = append_view(model, values.data(), values.size() * sizeof(float), target);
  a.byteOffset = 0;
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = type;
  a.count = values.size() / static_cast<std::size_t>(c);
  if (bounds) {
    a.minValues.assign(static_cast<std::size_t>(c), std::numeric_limits<double>::infinity());
    a.maxValues.assign(static_cast<std::size_t>(c), -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::size_t k = i % static_cast<std::size_t>(c);
      a.minValues[k] = std::min(a.minValues[k], static_cast<double>(values[i]));
      a.maxValues[k] = std::max(a.maxValues[k], static_cast<double>(values[i]));
    }
  }
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}

void merge_buffers(tinygltf::Model& model) {
  if (model.buffers.empty()) return;
  std::vector<std::size_t> start(model.buffers.size(), 0);
  std::vector<unsigned char> merged = std::move(model.buffers[0].data);
  for (std::size_t b = 1; b < model.buffers.size(); ++b) {
    while (merged.size() % 8 != 0) merged.push_back(0);
    start[b] = merged.size();
    merged.insert(merged.end(), model.buffers[b].data.begin(), model.buffers[b].data.end());
  }
  for (tinygltf::BufferView& v : model.bufferViews) {
    if (v.buffer > 0 && static_cast<std::size_t>(v.buffer) < start.size()) {
      v.byteOffset += start[static_cast<std::size_t>(v.buffer)];
      v.buffer = 0;
    }
  }
  tinygltf::Buffer one;
  one.name = model.buffers[0].name;
  one.data = std::move(merged);
  model.buffers.clear();
  model.buffers.push_back(std::move(one));
}

}  // namespace holostep::runtime::gltf
