// A pose on the ground plane: what a footprint or a pelvis target is to the planner.
#pragma once

#include <glm/vec2.hpp>

namespace holostep::runtime {

// Position in metres (x right, y forward in the frame it is expressed in) and heading in radians,
// counter-clockwise from +y seen from above.
struct GroundPose {
  glm::vec2 position{0.0f, 0.0f};
  float heading_rad = 0.0f;
};

// Wraps an angle to (-pi, pi].
float wrap_angle(float radians);
// `local` expressed in the frame of `frame` -> world.
GroundPose compose(const GroundPose& frame, const GroundPose& local);
// `world` expressed in the frame of `frame`.
GroundPose relative(const GroundPose& frame, const GroundPose& world);

}  // namespace holostep::runtime
