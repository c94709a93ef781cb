#include "runtime/gltf/gltf_repack.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>

#include "runtime/gltf/gltf_buffer.h"

namespace holostep::runtime::gltf {
namespace {

// The validator sums a vertex's non-zero weights in float32, in order, and allows 2e-7 per
// weight summed. Weights are renormalised when off by more than half that.
constexpr float kWeightSumTolerancePerWeight = 1e-7f;

// The validator's sum: float32, in component order, non-zero weights only; `count` = how many.
float float_sum(const std::vector<float>& w, int* count) {
  float sum = 0.0f;
  *count = 0;
  for (const float x : w) {
    if (x == 0.0f) continue;
    sum += x;
    ++*count;
  }
  return sum;
}

int component_bytes(int type) {
  switch (type) {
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

// Where an accessor's elements lie in its buffer, checked; false when they do not fit.
struct Layout {
  std::vector<unsigned char>* data = nullptr;
  std::size_t first = 0;   // byte of element 0
  std::size_t stride = 0;  // bytes between elements
  std::size_t element = 0;
  int components = 0;
  int component_size = 0;
};

bool layout_of(tinygltf::Model& m, int accessor, Layout* out) {
  if (accessor < 0 || static_cast<std::size_t>(accessor) >= m.accessors.size()) return false;
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(accessor)];
  if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= m.bufferViews.size()) {
    return false;
  }
  const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
  if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= m.buffers.size()) return false;
  const int comps = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  const int size = component_bytes(a.componentType);
  if (comps <= 0 || size <= 0) return false;
  Layout l;
  l.data = &m.buffers[static_cast<std::size_t>(v.buffer)].data;
  l.components = comps;
  l.component_size = size;
  l.element = static_cast<std::size_t>(comps) * static_cast<std::size_t>(size);
  l.stride = v.byteStride != 0 ? v.byteStride : l.element;
  l.first = v.byteOffset + a.byteOffset;
  if (l.stride < l.element || a.byteOffset > v.byteLength) return false;
  const std::size_t max = std::numeric_limits<std::size_t>::max() / 4;
  if (a.count > max / l.stride || l.first > max) return false;
  const std::size_t need = a.count == 0 ? 0 : a.byteOffset + (a.count - 1) * l.stride + l.element;
  if (need > v.byteLength || v.byteOffset + v.byteLength > l.data->size()) return false;
  *out = l;
  return true;
}

// A tightly packed copy of an accessor on a new bufferView (no target, no stride).
bool unstride(tinygltf::Model& m, int accessor) {
  Layout l;
  if (!layout_of(m, accessor, &l)) return false;
  tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(accessor)];
  std::vector<unsigned char> packed(a.count * l.element);
  for (std::size_t i = 0; i < a.count; ++i) {
    std::memcpy(packed.data() + i * l.element, l.data->data() + l.first + i * l.stride, l.element);
  }
  a.bufferView = append_view(m, packed.data(), packed.size(), 0);
  a.byteOffset = 0;
  return true;
}

double read_weight(const unsigned char* p, int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return *p / 255.0;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v / 65535.0;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// The weights of one primitive (all WEIGHTS_n sets), renormalised in place.
void renormalise(tinygltf::Model& m, const std::vector<int>& sets, RepackReport* report) {
  std::vector<Layout> layouts;
  std::size_t count = 0;
  for (const int s : sets) {
    Layout l;
    const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(s)];
    if (a.sparse.isSparse || !layout_of(m, s, &l) || l.components != 4 ||
        (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
         a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
         a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)) {
      report->skipped.push_back("weights accessor " + std::to_string(s) +
                                " (sparse, misplaced or of an unexpected type) left as it is");
      return;
    }
    if (!layouts.empty() && a.count != count) {
      report->skipped.push_back("weights accessors of different counts left as they are");
      return;
    }
    count = a.count;
    layouts.push_back(l);
  }
  const int type = m.accessors[static_cast<std::size_t>(sets[0])].componentType;
  for (std::size_t s = 1; s < sets.size(); ++s) {
    if (m.accessors[static_cast<std::size_t>(sets[s])].componentType != type) {
      report->skipped.push_back("weights sets of different component types left as they are");
      return;
    }
  }
  const std::size_t n = 4 * layouts.size();
  std::vector<double> w(n);
  const auto at = [&layouts](std::size_t v, std::size_t k) {
    const Layout& l = layouts[k / 4];
    return l.data->data() + l.first + v * l.stride +
           (k % 4) * static_cast<std::size_t>(l.component_size);
  };
  std::vector<float> f(n);
  for (std::size_t v = 0; v < count; ++v) {
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      w[k] = std::max(0.0, read_weight(at(v, k), type));
      if (!std::isfinite(w[k])) w[k] = 0.0;
      sum += w[k];
      f[k] = static_cast<float>(w[k]);
    }
    int used = 0;
    const float stored = float_sum(f, &used);
    if (type == TINYGLTF_COMPONENT_TYPE_FLOAT &&
        std::abs(stored - 1.0f) <= kWeightSumTolerancePerWeight * static_cast<float>(used)) {
      continue;
    }
    if (type != TINYGLTF_COMPONENT_TYPE_FLOAT && std::abs(sum - 1.0) < 1e-9) continue;
    ++report->renormalised_vertices;
    if (!(sum > 0.0)) {
      // No weight at all: bound fully to the first joint listed for it.
      ++report->unweighted_vertices;
      std::fill(w.begin(), w.end(), 0.0);
      w[0] = 1.0;
    } else {
      for (double& x : w) x /= sum;
    }
    // The largest weight takes the rounding, so the stored sum is 1 to the last bit possible.
    const auto big = static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin());
    if (type == TINYGLTF_COMPONENT_TYPE_FLOAT) {
      double rest = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        f[k] = static_cast<float>(w[k]);
        if (k != big) rest += f[k];
      }
      f[big] = static_cast<float>(1.0 - rest);
      // Nudge the largest by ulps until the validator's float32 sum is 1 within its tolerance.
      for (int step = 0; step < 8; ++step) {
        const float got = float_sum(f, &used);
        if (std::abs(got - 1.0f) <= kWeightSumTolerancePerWeight * static_cast<float>(used)) break;
        f[big] = std::nextafter(f[big], got > 1.0f ? 0.0f : 2.0f);
      }
      for (std::size_t k = 0; k < n; ++k) std::memcpy(at(v, k), &f[k], 4);
    } else {
      const double full = type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 255.0 : 65535.0;
      long rest = 0;
      for (std::size_t k = 0; k < n; ++k) {
        if (k == big) continue;
        const long q = std::lround(w[k] * full);
        rest += q;
        if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
          *at(v, k) = static_cast<unsigned char>(q);
        } else {
          const auto s16 = static_cast<std::uint16_t>(q);
          std::memcpy(at(v, k), &s16, 2);
        }
      }
      const long q = std::max(0L, static_cast<long>(full) - rest);
      if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
        *at(v, big) = static_cast<unsigned char>(q);
      } else {
        const auto s16 = static_cast<std::uint16_t>(q);
        std::memcpy(at(v, big), &s16, 2);
      }
    }
  }
  // min/max no longer hold for the changed values.
  for (const int s : sets) {
    m.accessors[static_cast<std::size_t>(s)].minValues.clear();
    m.accessors[static_cast<std::size_t>(s)].maxValues.clear();
  }
}

}  // namespace

void repack_for_validator(tinygltf::Model& model, RepackReport* report) {
  RepackReport r;
  // Animation and IBM accessors on strided views.
  std::set<int> tight;
  for (const tinygltf::Animation& a : model.animations) {
    for (const tinygltf::AnimationSampler& s : a.samplers) {
      tight.insert(s.input);
      tight.insert(s.output);
    }
  }
  for (const tinygltf::Skin& s : model.skins) tight.insert(s.inverseBindMatrices);
  for (const int a : tight) {
    if (a < 0 || static_cast<std::size_t>(a) >= model.accessors.size()) continue;
    const int v = model.accessors[static_cast<std::size_t>(a)].bufferView;
    if (v < 0 || static_cast<std::size_t>(v) >= model.bufferViews.size() ||
        model.bufferViews[static_cast<std::size_t>(v)].byteStride == 0) {
      continue;
    }
    if (unstride(model, a)) {
      ++r.unstrided_accessors;
    } else {
      r.skipped.push_back("accessor " + std::to_string(a) + " does not fit its buffer");
    }
  }
  // Weights, once per distinct set of accessors.
  std::set<std::vector<int>> done;
  for (const tinygltf::Mesh& mesh : model.meshes) {
    for (const tinygltf::Primitive& p : mesh.primitives) {
      std::vector<int> sets;
      for (int k = 0;; ++k) {
        const auto it = p.attributes.find("WEIGHTS_" + std::to_string(k));
        if (it == p.attributes.end()) break;
        if (it->second < 0 || static_cast<std::size_t>(it->second) >= model.accessors.size()) {
          sets.clear();
          break;
        }
        sets.push_back(it->second);
      }
      if (sets.empty() || !done.insert(sets).second) continue;
      renormalise(model, sets, &r);
    }
  }
  // Data-URI images (kept undecoded by the loader in image.image).
  for (tinygltf::Image& im : model.images) {
    if (im.bufferView >= 0 || !im.uri.empty() || im.image.empty()) continue;
    im.bufferView = append_view(model, im.image.data(), im.image.size(), 0);
    if (im.mimeType.empty()) im.mimeType = "image/png";
    im.image.clear();
    ++r.embedded_images;
  }
  *report = r;
}

std::vector<std::string> repack_notes(const RepackReport& r) {
  std::vector<std::string> notes;
  std::string what;
  const auto add = [&what](int count, const std::string& text) {
    if (count == 0) return;
    what += (what.empty() ? "" : "; ") + std::to_string(count) + " " + text;
  };
  add(r.unstrided_accessors, "animation / inverse-bind accessor(s) copied off strided views");
  add(r.renormalised_vertices, "vertices' skin weights renormalised to sum to 1");
  add(r.unweighted_vertices, "of them without any weight, bound to their first joint");
  add(r.embedded_images, "data-URI image(s) embedded");
  if (!what.empty()) notes.push_back("repacked for the glTF validator: " + what);
  for (const std::string& s : r.skipped) notes.push_back("not repacked: " + s);
  return notes;
}

}  // namespace holostep::runtime::gltf
