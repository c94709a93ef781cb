#include "runtime/gltf/gltf_buffer.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace holostep::runtime::gltf {
namespace {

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
  const int c = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(type));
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

void drop_unused_data(tinygltf::Model& model) {
  if (!model.extensionsUsed.empty() || model.buffers.size() != 1) return;
  const std::size_t na = model.accessors.size();
  const std::size_t nv = model.bufferViews.size();
  std::vector<char> keep_accessor(na, 0);
  const auto use = [&keep_accessor, na](int a) {
    if (a >= 0 && static_cast<std::size_t>(a) < na) keep_accessor[static_cast<std::size_t>(a)] = 1;
  };
  for (const tinygltf::Mesh& m : model.meshes) {
    for (const tinygltf::Primitive& p : m.primitives) {
      for (const auto& [name, a] : p.attributes) use(a);
      use(p.indices);
      for (const auto& target : p.targets) {
        for (const auto& [name, a] : target) use(a);
      }
    }
  }
  for (const tinygltf::Skin& s : model.skins) use(s.inverseBindMatrices);
  for (const tinygltf::Animation& a : model.animations) {
    for (const tinygltf::AnimationSampler& s : a.samplers) {
      use(s.input);
      use(s.output);
    }
  }
  std::vector<char> keep_view(nv, 0);
  const auto use_view = [&keep_view, nv](int v) {
    if (v >= 0 && static_cast<std::size_t>(v) < nv) keep_view[static_cast<std::size_t>(v)] = 1;
  };
  for (std::size_t i = 0; i < na; ++i) {
    if (!keep_accessor[i]) continue;
    const tinygltf::Accessor& a = model.accessors[i];
    use_view(a.bufferView);
    if (a.sparse.isSparse) {
      use_view(a.sparse.indices.bufferView);
      use_view(a.sparse.values.bufferView);
    }
  }
  for (const tinygltf::Image& im : model.images) use_view(im.bufferView);
  // New indices, then the repacked buffer.
  std::vector<int> accessor_at(na, -1);
  std::vector<tinygltf::Accessor> accessors;
  for (std::size_t i = 0; i < na; ++i) {
    if (!keep_accessor[i]) continue;
    accessor_at[i] = static_cast<int>(accessors.size());
    accessors.push_back(std::move(model.accessors[i]));
  }
  std::vector<int> view_at(nv, -1);
  std::vector<tinygltf::BufferView> views;
  const std::vector<unsigned char>& old = model.buffers[0].data;
  std::vector<unsigned char> data;
  for (std::size_t v = 0; v < nv; ++v) {
    if (!keep_view[v]) continue;
    tinygltf::BufferView view = model.bufferViews[v];
    pad_to_4(data);
    const std::size_t begin = std::min(view.byteOffset, old.size());
    const std::size_t end = std::min(view.byteOffset + view.byteLength, old.size());
    view.byteOffset = data.size();
    data.insert(data.end(), old.begin() + static_cast<std::ptrdiff_t>(begin),
                old.begin() + static_cast<std::ptrdiff_t>(end));
    view_at[v] = static_cast<int>(views.size());
    views.push_back(view);
  }
  pad_to_4(data);
  const auto remap = [](const std::vector<int>& at, int i) {
    return i >= 0 && static_cast<std::size_t>(i) < at.size() ? at[static_cast<std::size_t>(i)] : i;
  };
  for (tinygltf::Accessor& a : accessors) {
    a.bufferView = remap(view_at, a.bufferView);
    if (a.sparse.isSparse) {
      a.sparse.indices.bufferView = remap(view_at, a.sparse.indices.bufferView);
      a.sparse.values.bufferView = remap(view_at, a.sparse.values.bufferView);
    }
  }
  for (tinygltf::Image& im : model.images) im.bufferView = remap(view_at, im.bufferView);
  for (tinygltf::Mesh& m : model.meshes) {
    for (tinygltf::Primitive& p : m.primitives) {
      for (auto& [name, a] : p.attributes) a = remap(accessor_at, a);
      p.indices = remap(accessor_at, p.indices);
      for (auto& target : p.targets) {
        for (auto& [name, a] : target) a = remap(accessor_at, a);
      }
    }
  }
  for (tinygltf::Skin& s : model.skins)
    s.inverseBindMatrices = remap(accessor_at, s.inverseBindMatrices);
  for (tinygltf::Animation& a : model.animations) {
    for (tinygltf::AnimationSampler& s : a.samplers) {
      s.input = remap(accessor_at, s.input);
      s.output = remap(accessor_at, s.output);
    }
  }
  model.accessors = std::move(accessors);
  model.bufferViews = std::move(views);
  model.buffers[0].data = std::move(data);
}

}  // namespace holostep::runtime::gltf
