#include "runtime/gltf/clip_sampler.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "runtime/gltf/gltf_accessor.h"

namespace holostep::runtime::gltf {
namespace {

int width_of(ClipTrack::Path p) { return p == ClipTrack::Path::kRotation ? 4 : 3; }

// Element k (of `w` floats) of a track's values; for CUBICSPLINE element k of the key's
// (in-tangent, value, out-tangent) triple.
const float* element(const ClipTrack& t, std::size_t key, int part) {
  const auto w = static_cast<std::size_t>(width_of(t.path));
  if (t.interpolation == ClipTrack::Interpolation::kCubic) {
    return t.values.data() + (3 * key + static_cast<std::size_t>(part)) * w;
  }
  return t.values.data() + key * w;
}

}  // namespace

int find_animation(const tinygltf::Model& model, const std::string& name) {
  for (std::size_t i = 0; i < model.animations.size(); ++i) {
    if (model.animations[i].name == name) return static_cast<int>(i);
  }
  if (!name.empty() &&
      std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
      name.size() < 6) {
    const int i = std::stoi(name);
    if (i < static_cast<int>(model.animations.size())) return i;
  }
  return -1;
}

int find_idle_animation(const tinygltf::Model& model) {
  for (std::size_t i = 0; i < model.animations.size(); ++i) {
    // Words: split on anything not a letter, and at lower -> upper case steps (RobotIdle).
    const std::string& name = model.animations[i].name;
    std::vector<std::string> words;
    std::string cur;
    for (std::size_t k = 0; k < name.size(); ++k) {
      const auto c = static_cast<unsigned char>(name[k]);
      const bool letter = std::isalpha(c) != 0;
      const bool step = letter && std::isupper(c) != 0 && k > 0 &&
                        std::islower(static_cast<unsigned char>(name[k - 1])) != 0;
      if (!letter || step) {
        if (!cur.empty()) words.push_back(cur);
        cur.clear();
      }
      if (letter) cur.push_back(static_cast<char>(std::tolower(c)));
    }
    if (!cur.empty()) words.push_back(cur);
    const bool idle = std::any_of(words.begin(), words.end(), [](const std::string& w) {
      return w == "idle" || w == "breathing";
    });
    const bool transition = std::any_of(words.begin(), words.end(), [](const std::string& w) {
      return w == "to" || w == "walk" || w == "run" || w == "turn";
    });
    if (idle && !transition) return static_cast<int>(i);
  }
  return -1;
}

std::string read_clip(const tinygltf::Model& model, int index, const std::vector<int>& node_joints,
                      Clip* out) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.animations.size()) {
    return "animation " + std::to_string(index) + " does not exist";
  }
  const tinygltf::Animation& a = model.animations[static_cast<std::size_t>(index)];
  Clip clip;
  clip.name = a.name.empty() ? "animation " + std::to_string(index) : a.name;
  for (const tinygltf::AnimationChannel& ch : a.channels) {
    if (ch.target_node < 0 || static_cast<std::size_t>(ch.target_node) >= node_joints.size())
      continue;
    const int joint = node_joints[static_cast<std::size_t>(ch.target_node)];
    if (joint < 0) continue;
    ClipTrack t;
    t.joint = joint;
    if (ch.target_path == "translation") {
      t.path = ClipTrack::Path::kTranslation;
    } else if (ch.target_path == "rotation") {
      t.path = ClipTrack::Path::kRotation;
    } else if (ch.target_path == "scale") {
      t.path = ClipTrack::Path::kScale;
    } else {
      continue;  // morph weights
    }
    if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= a.samplers.size()) {
      return clip.name + ": a channel names a missing sampler";
    }
    const tinygltf::AnimationSampler& s = a.samplers[static_cast<std::size_t>(ch.sampler)];
    t.interpolation = s.interpolation == "STEP"          ? ClipTrack::Interpolation::kStep
                      : s.interpolation == "CUBICSPLINE" ? ClipTrack::Interpolation::kCubic
                                                         : ClipTrack::Interpolation::kLinear;
    std::string err = read_floats(model, s.input, 1, &t.times);
    if (err.empty()) err = read_floats(model, s.output, width_of(t.path), &t.values);
    if (!err.empty()) return clip.name + ": " + err;
    const std::size_t per_key = t.interpolation == ClipTrack::Interpolation::kCubic ? 3 : 1;
    if (t.times.empty() ||
        t.values.size() != t.times.size() * per_key * static_cast<std::size_t>(width_of(t.path))) {
      return clip.name + ": a sampler's input and output counts do not match";
    }
    for (std::size_t k = 0; k < t.times.size(); ++k) {
      if (!std::isfinite(t.times[k]) || (k > 0 && !(t.times[k] > t.times[k - 1]))) {
        return clip.name + ": key times are not finite and increasing";
      }
    }
    for (const float v : t.values) {
      if (!std::isfinite(v)) return clip.name + ": a key value is not finite";
    }
    clip.duration_s = std::max(clip.duration_s, t.times.back());
    clip.tracks.push_back(std::move(t));
  }
  *out = std::move(clip);
  return "";
}

void sample_clip(const Clip& clip, float t_s, std::span<JointTransform> locals) {
  float t = t_s;
  if (clip.duration_s > 0.0f) {
    t = std::fmod(t_s, clip.duration_s);
    if (t < 0.0f) t += clip.duration_s;
  }
  for (const ClipTrack& tr : clip.tracks) {
    if (tr.joint < 0 || static_cast<std::size_t>(tr.joint) >= locals.size()) continue;
    const int w = width_of(tr.path);
    float v[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const std::size_t n = tr.times.size();
    if (t <= tr.times.front() || n == 1) {
      const float* e = element(tr, 0, 1);
      std::copy(e, e + w, v);
    } else if (t >= tr.times.back()) {
      const float* e = element(tr, n - 1, 1);
      std::copy(e, e + w, v);
    } else {
      const std::size_t k1 = static_cast<std::size_t>(
          std::upper_bound(tr.times.begin(), tr.times.end(), t) - tr.times.begin());
      const std::size_t k0 = k1 - 1;
      const float dt = tr.times[k1] - tr.times[k0];
      const float u = (t - tr.times[k0]) / dt;
      if (tr.interpolation == ClipTrack::Interpolation::kStep) {
        const float* e = element(tr, k0, 1);
        std::copy(e, e + w, v);
      } else if (tr.interpolation == ClipTrack::Interpolation::kCubic) {
        const float u2 = u * u;
        const float u3 = u2 * u;
        const float* p0 = element(tr, k0, 1);
        const float* m0 = element(tr, k0, 2);
        const float* p1 = element(tr, k1, 1);
        const float* m1 = element(tr, k1, 0);
        for (int c = 0; c < w; ++c) {
          v[c] = (2 * u3 - 3 * u2 + 1) * p0[c] + (u3 - 2 * u2 + u) * dt * m0[c] +
                 (-2 * u3 + 3 * u2) * p1[c] + (u3 - u2) * dt * m1[c];
        }
      } else if (tr.path == ClipTrack::Path::kRotation) {
        const float* a = element(tr, k0, 1);
        const float* b = element(tr, k1, 1);
        const glm::quat qa(a[3], a[0], a[1], a[2]);
        const glm::quat qb(b[3], b[0], b[1], b[2]);
        const glm::quat q = glm::slerp(qa, glm::dot(qa, qb) < 0.0f ? -qb : qb, u);
        v[0] = q.x;
        v[1] = q.y;
        v[2] = q.z;
        v[3] = q.w;
      } else {
        const float* a = element(tr, k0, 1);
        const float* b = element(tr, k1, 1);
        for (int c = 0; c < w; ++c) v[c] = a[c] + u * (b[c] - a[c]);
      }
    }
    JointTransform& l = locals[static_cast<std::size_t>(tr.joint)];
    switch (tr.path) {
      case ClipTrack::Path::kTranslation:
        l.translation = {v[0], v[1], v[2]};
        break;
      case ClipTrack::Path::kScale:
        l.scale = {v[0], v[1], v[2]};
        break;
      case ClipTrack::Path::kRotation: {
        const glm::quat q(v[3], v[0], v[1], v[2]);
        const float len = glm::length(q);
        if (len > 1e-6f) l.rotation = q / len;
        break;
      }
    }
  }
}

}  // namespace holostep::runtime::gltf
