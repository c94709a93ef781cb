#include "runtime/gltf/gltf_accessor.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <type_traits>

namespace holostep::runtime::gltf {
namespace {

int size_of(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

double component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<std::int8_t>(*p);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? v / 4294967295.0 : v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// A checked view of `count` elements of `element_bytes` starting at byte_offset in a view.
std::string locate(const tinygltf::Model& model, int view_index, std::size_t byte_offset,
                   std::size_t count, std::size_t element_bytes, std::size_t* stride,
                   const unsigned char** base) {
  if (view_index < 0 || static_cast<std::size_t>(view_index) >= model.bufferViews.size()) {
    return "bufferView " + std::to_string(view_index) + " does not exist";
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(view_index)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    return "bufferView " + std::to_string(view_index) + " names a missing buffer";
  }
  const std::vector<unsigned char>& data =
      model.buffers[static_cast<std::size_t>(view.buffer)].data;
  *stride = view.byteStride != 0 ? view.byteStride : element_bytes;
  if (*stride < element_bytes)
    return "bufferView " + std::to_string(view_index) + ": stride too small";
  const std::size_t max = std::numeric_limits<std::size_t>::max() / 4;
  if (count > max / *stride || byte_offset > max || view.byteOffset > max ||
      view.byteLength > max) {
    return "accessor size overflows";
  }
  const std::size_t need = count == 0 ? 0 : byte_offset + (count - 1) * *stride + element_bytes;
  if (need > view.byteLength || view.byteOffset + view.byteLength > data.size()) {
    return "accessor reads past the end of bufferView " + std::to_string(view_index) +
           " or of its buffer (truncated file?)";
  }
  *base = data.data() + view.byteOffset + byte_offset;
  return "";
}

template <class T>
std::string read_any(const tinygltf::Model& model, int accessor, int components,
                     std::vector<T>* out) {
  if (accessor < 0 || static_cast<std::size_t>(accessor) >= model.accessors.size()) {
    return "accessor " + std::to_string(accessor) + " does not exist";
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(accessor)];
  const std::string label = "accessor " + std::to_string(accessor);
  if (tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)) != components) {
    return label + " has " +
           std::to_string(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type))) +
           " components, expected " + std::to_string(components);
  }
  const int csize = size_of(a.componentType);
  if (csize == 0) return label + " has an unknown component type";
  if constexpr (std::is_integral_v<T>) {
    if (a.normalized || (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                         a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                         a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
      return label + " must hold unsigned integers";
    }
  }
  if (a.count > (std::size_t{1} << 28)) return label + " is implausibly large";
  const std::size_t element =
      static_cast<std::size_t>(csize) * static_cast<std::size_t>(components);
  out->assign(a.count * static_cast<std::size_t>(components), T(0));
  if (a.bufferView >= 0) {
    std::size_t stride = 0;
    const unsigned char* base = nullptr;
    const std::string err =
        locate(model, a.bufferView, a.byteOffset, a.count, element, &stride, &base);
    if (!err.empty()) return label + ": " + err;
    for (std::size_t i = 0; i < a.count; ++i) {
      for (int c = 0; c < components; ++c) {
        (*out)[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
            static_cast<T>(component(base + i * stride + static_cast<std::size_t>(c * csize),
                                     a.componentType, a.normalized));
      }
    }
  }
  if (a.sparse.isSparse) {
    const auto n = static_cast<std::size_t>(std::max(a.sparse.count, 0));
    const int itype = a.sparse.indices.componentType;
    const int isize = size_of(itype);
    if (itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      return label + ": bad sparse index type";
    }
    std::size_t istride = 0;
    std::size_t vstride = 0;
    const unsigned char* ibase = nullptr;
    const unsigned char* vbase = nullptr;
    std::string err = locate(model, a.sparse.indices.bufferView,
                             static_cast<std::size_t>(std::max(a.sparse.indices.byteOffset, 0)), n,
                             static_cast<std::size_t>(isize), &istride, &ibase);
    if (err.empty()) {
      err = locate(model, a.sparse.values.bufferView,
                   static_cast<std::size_t>(std::max(a.sparse.values.byteOffset, 0)), n, element,
                   &vstride, &vbase);
    }
    if (!err.empty()) return label + " (sparse): " + err;
    istride = static_cast<std::size_t>(isize);
    vstride = element;
    for (std::size_t k = 0; k < n; ++k) {
      const auto index = static_cast<std::size_t>(
          component(ibase + k * istride, a.sparse.indices.componentType, false));
      if (index >= a.count) return label + ": sparse index out of range";
      for (int c = 0; c < components; ++c) {
        (*out)[index * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
            static_cast<T>(component(vbase + k * vstride + static_cast<std::size_t>(c * csize),
                                     a.componentType, a.normalized));
      }
    }
  }
  return "";
}

}  // namespace

std::string read_floats(const tinygltf::Model& model, int accessor, int components,
                        std::vector<float>* out) {
  return read_any(model, accessor, components, out);
}

std::string read_uints(const tinygltf::Model& model, int accessor, int components,
                       std::vector<std::uint32_t>* out) {
  return read_any(model, accessor, components, out);
}

}  // namespace holostep::runtime::gltf
