#include "runtime/motion/two_bone_ik.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace holostep::runtime {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

bool TwoBoneIkJob::Validate() const {
  return knee != nullptr && ankle != nullptr && finite(hip) && finite(target) && finite(pole) &&
         finite(fallback_hinge) && thigh_length_m > 0.0f && shin_length_m > 0.0f &&
         soften_start_fraction > 0.0f && soften_start_fraction < max_reach_fraction &&
         max_reach_fraction <= 1.0f;
}

bool TwoBoneIkJob::Run() const {
  if (!Validate()) return false;
  const float a = thigh_length_m;
  const float b = shin_length_m;
  const float length = a + b;
  const glm::vec3 to_target = target - hip;
  float d = glm::length(to_target);
  // Direction hip -> target; a target on the hip itself keeps the leg pointing down.
  const glm::vec3 dir = d > 1e-7f ? to_target / d : glm::vec3(0.0f, -1.0f, 0.0f);
  // Soft reach: d' = s + (m - s) (1 - exp(-(d - s) / (m - s))) beyond s, C1 at s, d' < m.
  const float s = soften_start_fraction * length;
  const float m = max_reach_fraction * length;
  bool exact = true;
  if (d > s) {
    d = s + (m - s) * (1.0f - std::exp(-(d - s) / (m - s)));
    exact = false;
  }
  // Too close: a folded leg cannot bring the ankle nearer than |a - b|.
  const float min_d = std::abs(a - b) + 1e-4f * length;
  if (d < min_d) {
    d = min_d;
    exact = false;
  }
  glm::vec3 h = glm::cross(dir, pole);
  const float hl = glm::length(h);
  h = hl > 1e-5f * glm::length(pole) ? h / hl : fallback_hinge;
  // In-plane direction toward the pole, perpendicular to hip -> target.
  const glm::vec3 bend = glm::normalize(glm::cross(h, dir));
  // Law of cosines: distance of the knee along dir and off it.
  const float along = (a * a - b * b + d * d) / (2.0f * d);
  const float off = std::sqrt(std::max(a * a - along * along, 0.0f));
  *knee = hip + along * dir + off * bend;
  *ankle = exact ? target : hip + d * dir;
  if (hinge != nullptr) *hinge = h;
  if (reach_fraction != nullptr) *reach_fraction = d / length;
  if (reached != nullptr) *reached = exact;
  return true;
}

}  // namespace holostep::runtime
