#include "runtime/model/placement_model.h"

#include <cmath>

#include "runtime/model/stepping_model.h"

namespace holostep::runtime {

const PlacementModel& placement_model(const SteppingModel& model, int subject) {
  return model.sub_model(subject).placement;
}

const MovePlacement* find_move(const PlacementModel& p, int count, int move) {
  if (!p.fitted || count < 0 || count > kMaxFootprints || move < 0 || move >= kMaxFootprints) {
    return nullptr;
  }
  const int i = p.index[count][move];
  return i >= 0 ? &p.moves[i] : nullptr;
}

float canonical_turn_rad(const PlacementModel& p, float gamma_rad) {
  constexpr float kPi = 3.14159265358979323846f;
  const float wide = p.wide_turn_deg * kPi / 180.0f;
  return gamma_rad < -wide ? gamma_rad + 2.0f * kPi : gamma_rad;
}

GroundPose nominal_footprint(const GroundPose& start_left, const GroundPose& start_right,
                             const GroundPose& goal, float planned_turn_rad, Foot foot, float w) {
  const GroundPose centre{0.5f * (start_left.position + start_right.position), 0.0f};
  const glm::vec2 end = compose(goal, centre).position;
  // Not compose(): the heading turns by the planned turn, which may exceed a half turn.
  const GroundPose along{centre.position + (end - centre.position) * w, planned_turn_rad * w};
  const GroundPose rel = relative(centre, foot == Foot::kLeft ? start_left : start_right);
  const float c = std::cos(along.heading_rad);
  const float s = std::sin(along.heading_rad);
  return {along.position + glm::vec2{c * rel.position.x - s * rel.position.y,
                                     s * rel.position.x + c * rel.position.y},
          along.heading_rad + rel.heading_rad};
}

}  // namespace holostep::runtime
