#include "runtime/core/ground_pose.h"

#include <cmath>

namespace holostep::runtime {
namespace {
constexpr float kPi = 3.14159265358979323846f;

// Rotates v by heading h (counter-clockwise, heading 0 = +y).
glm::vec2 rotate(glm::vec2 v, float h) {
  const float c = std::cos(h);
  const float s = std::sin(h);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}
}  // namespace

float wrap_angle(float radians) {
  float a = std::fmod(radians + kPi, 2.0f * kPi);
  if (a <= 0.0f) a += 2.0f * kPi;
  return a - kPi;
}

GroundPose compose(const GroundPose& frame, const GroundPose& local) {
  return {frame.position + rotate(local.position, frame.heading_rad),
          wrap_angle(frame.heading_rad + local.heading_rad)};
}

GroundPose relative(const GroundPose& frame, const GroundPose& world) {
  return {rotate(world.position - frame.position, -frame.heading_rad),
          wrap_angle(world.heading_rad - frame.heading_rad)};
}

}  // namespace holostep::runtime
