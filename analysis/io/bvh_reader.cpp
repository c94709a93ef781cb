// BVH skeleton captures: parse HIERARCHY and MOTION, pick the length unit, run forward kinematics,
// and expose every joint also as a marker trajectory so marker-based analysis runs on skeletons.
#include <cmath>
#include <string>
#include <vector>

#include "analysis/io/bvh_forward_kinematics.h"
#include "analysis/io/bvh_hierarchy.h"
#include "analysis/io/bvh_motion.h"
#include "analysis/io/bvh_units.h"
#include "analysis/io/readers.h"
#include "analysis/io/text_scan.h"

namespace holostep::io {

Result<Capture> read_bvh(const std::string& path, const BvhReadOptions& options) {
  if (!(options.metres_per_unit >= 0.0) || !std::isfinite(options.metres_per_unit)) {
    return ReadError{path, "", "BvhReadOptions::metres_per_unit must be >= 0 (0 = guess)"};
  }
  auto bytes = text::load_file(path);
  if (!bytes) return bytes.error();
  text::LineCursor cursor(*bytes);
  auto hierarchy = bvh::parse_hierarchy(path, cursor);
  if (!hierarchy) return hierarchy.error();

  // Kept joints (an end site with its parent), and what their world poses need: every ancestor.
  const std::size_t joints = hierarchy->joints.size();
  std::vector<char> keep(joints, 1);
  std::vector<char> needed;
  if (options.keep_joint) {
    needed.assign(joints, 0);
    std::vector<std::string> names(joints);
    for (std::size_t j = 0; j < joints; ++j) names[j] = hierarchy->joints[j].name;
    const std::vector<char> chosen = options.keep_joint.select(names);
    for (std::size_t j = 0; j < joints; ++j) {
      const bvh::Joint& joint = hierarchy->joints[j];
      keep[j] = joint.end_site && joint.parent >= 0 ? keep[static_cast<std::size_t>(joint.parent)]
                                                    : chosen[j];
      for (int a = static_cast<int>(j);
           keep[j] != 0 && a >= 0 && needed[static_cast<std::size_t>(a)] == 0;
           a = hierarchy->joints[static_cast<std::size_t>(a)].parent) {
        needed[static_cast<std::size_t>(a)] = 1;
      }
    }
  }
  // Only the needed joints' channels are parsed: a 30-60 joint rig's arms, spine and head are
  // most of each motion row.
  std::vector<char> wanted;
  if (!needed.empty()) {
    wanted.assign(hierarchy->channel_count, 0);
    for (std::size_t j = 0; j < joints; ++j) {
      const bvh::Joint& joint = hierarchy->joints[j];
      for (std::size_t k = 0; needed[j] != 0 && k < joint.channels.size(); ++k) {
        wanted[joint.first_channel + k] = 1;
      }
    }
  }
  auto motion = bvh::parse_motion(path, cursor, hierarchy->channel_count, wanted);
  if (!motion) return motion.error();

  Capture c;
  c.source_path = path;
  c.format = "bvh";
  c.rate_hz = 1.0 / motion->frame_time_s;
  c.frames = motion->frames;
  c.first_frame = 0;  // BVH rows are unnumbered; index them from 0 as dataset notes do
  c.up = UpAxis::kY;
  double scale = options.metres_per_unit;
  if (scale > 0.0) {
    c.source_units = bvh::unit_name(scale);
  } else {
    const bvh::UnitGuess guess = bvh::guess_units(*hierarchy);
    scale = guess.metres_per_unit;
    c.source_units = guess.unit;
    c.warnings.push_back(guess.warning);
  }

  Skeleton skeleton;
  bvh::forward_kinematics(*hierarchy, *motion, scale, skeleton, needed);
  for (std::size_t j = 0; j < joints; ++j) {
    if (keep[j] == 0) continue;
    c.markers.emplace_back();
    Trajectory& t = c.markers.back();
    t.label = skeleton.joint_names[j];
    t.xyz.resize(c.frames * 3);
    for (std::size_t f = 0; f < c.frames; ++f) {
      for (int k = 0; k < 3; ++k)
        t.xyz[3 * f + k] = skeleton.world_position[(f * joints + j) * 3 + k];
    }
  }
  c.skeleton = std::move(skeleton);
  return c;
}

}  // namespace holostep::io
