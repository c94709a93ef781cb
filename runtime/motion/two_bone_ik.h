// Analytic two-bone IK (hip -> knee -> ankle) in the job style: plain inputs, outputs through
// caller-owned pointers, Validate() / Run(). Everything in model space.
//
// The knee is put in the plane through the hip, the (softened) target and the pole direction,
// on the pole's side (a knee follows the foot's heading, so the pole is the foot's forward
// direction). The soft reach limit (ozz's `soften`, here with an explicit asymptote): up to
// `soften_start_fraction` of the leg's length the chain reaches the target exactly; beyond it
// the reach approaches `max_reach_fraction` smoothly and never passes it, so a knee never snaps
// straight and never hyper-extends.
#pragma once

#include <glm/vec3.hpp>

namespace holostep::runtime {

struct TwoBoneIkJob {
  glm::vec3 hip{0.0f};
  glm::vec3 target{0.0f};            // where the ankle should be
  glm::vec3 pole{0.0f, 0.0f, 1.0f};  // direction the knee bends toward (any length > 0)
  // Used when the pole is parallel to hip -> target: the hinge axis to keep (unit).
  glm::vec3 fallback_hinge{1.0f, 0.0f, 0.0f};
  float thigh_length_m = 0.0f;
  float shin_length_m = 0.0f;
  float soften_start_fraction = 0.992f;
  float max_reach_fraction = 0.995f;

  // Outputs (knee and ankle required, the rest optional).
  glm::vec3* knee = nullptr;        // new knee position
  glm::vec3* ankle = nullptr;       // where the ankle ends up (the target when reached)
  glm::vec3* hinge = nullptr;       // unit knee axis: (hip->ankle) x pole, normalised
  float* reach_fraction = nullptr;  // |hip -> ankle| / leg length, after softening
  bool* reached = nullptr;          // the ankle is at the target (not softened)

  bool Validate() const;
  bool Run() const;
};

}  // namespace holostep::runtime
