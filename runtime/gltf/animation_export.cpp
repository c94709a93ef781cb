#include "runtime/gltf/animation_export.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/gltf/clip_sampler.h"
#include "runtime/gltf/gltf_buffer.h"
#include "runtime/motion/evaluate_pose.h"
#include "runtime/planner/pelvis_curve.h"

namespace holostep::runtime::gltf {
namespace {

// A grid time this close to a lift or land time gives way to it (keys stay strictly
// increasing once stored as float).
constexpr float kKeyMergeS = 1e-4f;

bool image_passthrough(const std::string*, const std::string*, const tinygltf::Image*, bool,
                       std::string*, void*) {
  return false;  // "not written": the image keeps its bufferView or original URI
}

// One animated property of one node, keyed at the shared times.
struct Track {
  int node = -1;
  bool rotation = true;
  std::vector<float> values;
};

void push(Track& t, const JointTransform& l) {
  if (t.rotation) {
    glm::quat q = l.rotation;
    // Neighbouring keys on the same hemisphere: any slerp then takes the short way.
    if (t.values.size() >= 4) {
      const float* p = t.values.data() + t.values.size() - 4;
      if (p[0] * q.x + p[1] * q.y + p[2] * q.z + p[3] * q.w < 0.0f) q = -q;
    }
    t.values.insert(t.values.end(), {q.x, q.y, q.z, q.w});
  } else {
    t.values.insert(t.values.end(), {l.translation.x, l.translation.y, l.translation.z});
  }
}

void write_animation(CharacterFile& file, const std::string& name, bool keep_clips,
                     const std::vector<float>& times, const std::vector<Track>& tracks) {
  tinygltf::Model& m = file.model;
  if (!keep_clips) m.animations.clear();
  m.animations.erase(
      std::remove_if(m.animations.begin(), m.animations.end(),
                     [&name](const tinygltf::Animation& a) { return a.name == name; }),
      m.animations.end());
  tinygltf::Animation anim;
  anim.name = name;
  const int input = append_float_accessor(m, times, TINYGLTF_TYPE_SCALAR, 0, true);
  for (const Track& t : tracks) {
    tinygltf::AnimationSampler s;
    s.input = input;
    s.output = append_float_accessor(
        m, t.values, t.rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3, 0, false);
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel ch;
    ch.sampler = static_cast<int>(anim.samplers.size()) - 1;
    ch.target_node = t.node;
    ch.target_path = t.rotation ? "rotation" : "translation";
    anim.channels.push_back(ch);
  }
  m.animations.push_back(anim);
}

}  // namespace

std::vector<float> plan_key_times(const Plan& plan, const PlanTimeline& timeline, float fps) {
  const float duration = timeline.duration_s;
  std::vector<float> events;
  for (int i = 0; i < plan.footprint_count; ++i) {
    const Footprint& f = plan.footprints[static_cast<std::size_t>(i)];
    for (const float t : {f.lift_s, f.land_s}) {
      if (t >= 0.0f && t <= duration) events.push_back(t);
    }
  }
  std::vector<float> times = events;
  const auto grid = static_cast<long>(std::floor(static_cast<double>(duration) * fps + 1e-4));
  for (long k = 0; k <= grid; ++k) {
    const auto t = static_cast<float>(static_cast<double>(k) / fps);
    const bool near_event = std::any_of(events.begin(), events.end(),
                                        [t](float e) { return std::abs(e - t) < kKeyMergeS; });
    if (!near_event) times.push_back(t);
  }
  if (std::none_of(times.begin(), times.end(),
                   [duration](float t) { return std::abs(t - duration) < kKeyMergeS; })) {
    times.push_back(duration);
  }
  std::sort(times.begin(), times.end());
  std::vector<float> out;
  for (const float t : times) {
    if (out.empty() || t - out.back() >= kKeyMergeS) out.push_back(t);
  }
  return out;
}

std::string add_plan_animation(CharacterFile& file, const Plan& plan,
                               const MotionSettings& settings, const ExportOptions& options,
                               ExportSummary* summary) {
  if (!(options.fps >= 1.0f && options.fps <= 1000.0f)) return "--fps must be within 1..1000";
  const Character& c = file.character;
  MotionAgent agent;
  const std::string err = start_plan(c, plan, settings, &agent);
  if (!err.empty()) return "the plan cannot be animated: " + err;
  const std::vector<float> times = plan_key_times(plan, agent.timeline, options.fps);

  std::vector<Track> tracks;
  std::vector<int> track_joint;
  for (const std::int16_t j : c.driven) {
    const JointRole role = c.roles[static_cast<std::size_t>(j)];
    const int node = file.joint_nodes[static_cast<std::size_t>(j)];
    const bool loose_ankle =
        role == JointRole::kAnkle &&
        !c.legs[static_cast<std::size_t>(c.leg_of[static_cast<std::size_t>(j)])].ankle_below_knee;
    if (role == JointRole::kRootMotion || role == JointRole::kPelvis || loose_ankle) {
      tracks.push_back({node, false, {}});
      track_joint.push_back(j);
    }
    tracks.push_back({node, true, {}});
    track_joint.push_back(j);
  }
  const auto n = static_cast<std::size_t>(c.joint_count());
  std::vector<JointTransform> locals(n);
  std::vector<ModelTransform> models(n);
  ExportSummary s;
  s.min_knee_flexion_deg = 180.0f;
  for (const float t : times) {
    agent.time_s = t;
    PoseReport report;
    EvaluatePoseJob job;
    job.character = &c;
    job.agent = &agent;
    job.locals = locals;
    job.models = models;
    job.report = &report;
    if (!job.Run()) return "the pose evaluation failed";
    for (std::size_t k = 0; k < tracks.size(); ++k) {
      push(tracks[k], locals[static_cast<std::size_t>(track_joint[k])]);
    }
    for (int side = 0; side < 2; ++side) {
      const auto u = static_cast<std::size_t>(side);
      s.max_reach_fraction = std::max(s.max_reach_fraction, report.reach_fraction[u]);
      s.min_knee_flexion_deg = std::min(s.min_knee_flexion_deg, report.knee_flexion_deg[u]);
      s.max_knee_flexion_deg = std::max(s.max_knee_flexion_deg, report.knee_flexion_deg[u]);
    }
    if (!report.reached[0] || !report.reached[1]) ++s.reach_limited_keys;
  }
  for (const float v : tracks.empty() ? std::vector<float>() : tracks.front().values) {
    if (!std::isfinite(v)) return "the motion produced a non-finite transform";
  }
  write_animation(file, options.animation_name, options.keep_clips, times, tracks);
  s.key_count = static_cast<int>(times.size());
  s.channel_count = static_cast<int>(tracks.size());
  s.duration_s = times.back();
  if (summary != nullptr) *summary = s;
  return "";
}

std::string add_baseline_animation(CharacterFile& file, const Plan& plan,
                                   const std::string& clip_name, const ExportOptions& options) {
  if (!(options.fps >= 1.0f && options.fps <= 1000.0f)) return "--fps must be within 1..1000";
  const Character& c = file.character;
  PlanTimeline timeline;
  const std::string err = build_timeline(plan, MotionSettings{}, c.rest_height_m, &timeline);
  if (!err.empty()) return "the plan cannot be animated: " + err;
  Clip clip;
  if (!clip_name.empty()) {
    const int a = find_animation(file.model, clip_name);
    if (a < 0) return "no animation named '" + clip_name + "' for the baseline";
    std::string e = read_clip(file.model, a, file.node_joints, &clip);
    if (!e.empty()) return e;
  }
  const std::vector<float> times = plan_key_times(plan, timeline, options.fps);
  // The joint the engine's capsule carries: the skeleton's root above the pelvis.
  const int root = c.root_motion >= 0 ? c.root_motion : c.pelvis;
  const ModelTransform root_placement =
      root == c.pelvis ? c.pelvis_in_placement : c.root_in_placement;
  const ModelTransform rest_root = c.rest_models[static_cast<std::size_t>(root)];
  const auto n = static_cast<std::size_t>(c.joint_count());
  std::vector<bool> animated(n, false);
  for (const ClipTrack& t : clip.tracks) animated[static_cast<std::size_t>(t.joint)] = true;
  animated[static_cast<std::size_t>(root)] = true;
  std::vector<Track> tracks;
  std::vector<int> track_joint;
  for (std::size_t j = 0; j < n; ++j) {
    if (!animated[j]) continue;
    if (static_cast<int>(j) == root) {
      tracks.push_back({file.joint_nodes[j], false, {}});
      track_joint.push_back(static_cast<int>(j));
    }
    tracks.push_back({file.joint_nodes[j], true, {}});
    track_joint.push_back(static_cast<int>(j));
  }
  // The clip's net travel per loop, removed so it plays in place.
  std::vector<JointTransform> locals(n);
  glm::vec3 loop_travel(0.0f);
  if (clip.duration_s > 0.0f) {
    std::vector<JointTransform> a = c.rest_locals;
    std::vector<JointTransform> b = c.rest_locals;
    sample_clip(clip, 0.0f, a);
    sample_clip(clip, clip.duration_s * 0.99999f, b);
    const ModelTransform& off = c.parent_offsets[static_cast<std::size_t>(root)];
    loop_travel = apply(off, b[static_cast<std::size_t>(root)].translation) -
                  apply(off, a[static_cast<std::size_t>(root)].translation);
    loop_travel.y = 0.0f;
  }
  for (const float t : times) {
    locals = c.rest_locals;
    sample_clip(clip, t, locals);
    // The root's clip pose in model space, in place, then carried by the plan's trajectory.
    ModelTransform clip_root = compose(c.parent_offsets[static_cast<std::size_t>(root)],
                                       to_model(locals[static_cast<std::size_t>(root)]));
    if (clip.duration_s > 0.0f) {
      const float phase = std::fmod(t, clip.duration_s) / clip.duration_s;
      clip_root.translation -= phase * loop_travel;
    }
    // rest_root -> root_placement maps the rest root to the rest ground frame; the clip's pose
    // rides on the same map.
    const ModelTransform to_ground = compose(root_placement, inverse(rest_root));
    const GroundPose traj = evaluate_pelvis(plan.pelvis, t).pose;
    const ModelTransform carried = compose(ground_placement(traj), compose(to_ground, clip_root));
    const ModelTransform local =
        compose(inverse(c.parent_offsets[static_cast<std::size_t>(root)]), carried);
    locals[static_cast<std::size_t>(root)].translation = local.translation;
    locals[static_cast<std::size_t>(root)].rotation = glm::normalize(local.rotation);
    for (std::size_t k = 0; k < tracks.size(); ++k) {
      push(tracks[k], locals[static_cast<std::size_t>(track_joint[k])]);
    }
  }
  write_animation(file, options.animation_name, options.keep_clips, times, tracks);
  return "";
}

std::string to_glb(CharacterFile& file, std::string* bytes) {
  merge_buffers(file.model);
  drop_unused_data(file.model);
  tinygltf::TinyGLTF writer;
  writer.SetImageWriter(&image_passthrough, nullptr);
  std::ostringstream os;
  if (!writer.WriteGltfSceneToStream(&file.model, os, false, true)) {
    return "tinygltf could not serialise the document";
  }
  *bytes = os.str();
  return "";
}

}  // namespace holostep::runtime::gltf
