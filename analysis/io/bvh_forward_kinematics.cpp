#include "analysis/io/bvh_forward_kinematics.h"

#include <cmath>
#include <numbers>

namespace holostep::io::bvh {

Quat multiply(const Quat& a, const Quat& b) {
  return {
      a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
      a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

std::array<double, 3> rotate(const Quat& q, const std::array<double, 3>& v) {
  // v' = v + 2w (u x v) + 2 u x (u x v), u = (x, y, z): no matrix needed.
  const double tx = 2.0 * (q.y * v[2] - q.z * v[1]);
  const double ty = 2.0 * (q.z * v[0] - q.x * v[2]);
  const double tz = 2.0 * (q.x * v[1] - q.y * v[0]);
  return {v[0] + q.w * tx + (q.y * tz - q.z * ty), v[1] + q.w * ty + (q.z * tx - q.x * tz),
          v[2] + q.w * tz + (q.x * ty - q.y * tx)};
}

Quat axis_rotation(int axis, double degrees) {
  const double half = degrees * std::numbers::pi / 360.0;
  const double s = std::sin(half);
  Quat q{0, 0, 0, std::cos(half)};
  (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = s;
  return q;
}

void forward_kinematics(const Hierarchy& hierarchy, const Motion& motion, double metres_per_unit,
                        Skeleton& out, const std::vector<char>& needed) {
  const std::size_t joints = hierarchy.joints.size();
  out.joint_names.clear();
  out.parents.clear();
  out.offsets.clear();
  out.end_sites.clear();
  for (const Joint& j : hierarchy.joints) {
    out.joint_names.push_back(j.name);
    out.parents.push_back(j.parent);
    for (double o : j.offset) out.offsets.push_back(static_cast<float>(o * metres_per_unit));
    if (j.end_site) out.end_sites.push_back(j.name);
  }
  out.world_position.assign(motion.frames * joints * 3, 0.0f);
  out.world_rotation.assign(motion.frames * joints * 4, 0.0f);

  std::vector<Quat> rotation(joints);
  std::vector<std::array<double, 3>> position(joints);
  for (std::size_t f = 0; f < motion.frames; ++f) {
    for (std::size_t i = 0; i < joints; ++i) {
      if (!needed.empty() && needed[i] == 0) continue;
      const Joint& j = hierarchy.joints[i];
      std::array<double, 3> translation = j.offset;
      Quat local;
      bool turned = false;
      for (std::size_t c = 0; c < j.channels.size(); ++c) {
        const double v = motion.at(f, j.first_channel + c);
        const Channel ch = j.channels[c];
        if (is_rotation(ch)) {
          // A zero angle is the identity (rigs write "0.0000" for locked joints): skip it. The
          // first turn is taken as it is: the identity times it gives its very components (its
          // zero ones are +0, and x + 0 = x), so the product would only cost time.
          if (v == 0.0) continue;
          const Quat turn = axis_rotation(axis_of(ch), v);
          local = turned ? multiply(local, turn) : turn;
          turned = true;
        } else {
          translation[axis_of(ch)] = v;
        }
      }
      for (double& t : translation) t *= metres_per_unit;
      if (j.parent < 0) {
        position[i] = translation;
        rotation[i] = local;
      } else {
        const auto p = static_cast<std::size_t>(j.parent);
        const auto moved = rotate(rotation[p], translation);
        position[i] = {position[p][0] + moved[0], position[p][1] + moved[1],
                       position[p][2] + moved[2]};
        rotation[i] = multiply(rotation[p], local);
      }
      // Renormalise: hundreds of chained products drift off unit length in the last bits.
      Quat& q = rotation[i];
      const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
      q = {q.x / n, q.y / n, q.z / n, q.w / n};
      float* pos = &out.world_position[(f * joints + i) * 3];
      for (int k = 0; k < 3; ++k) pos[k] = static_cast<float>(position[i][k]);
      float* rot = &out.world_rotation[(f * joints + i) * 4];
      rot[0] = static_cast<float>(q.x);
      rot[1] = static_cast<float>(q.y);
      rot[2] = static_cast<float>(q.z);
      rot[3] = static_cast<float>(q.w);
    }
  }
}

}  // namespace holostep::io::bvh
