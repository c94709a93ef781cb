#include "analysis/synth/step_script.h"

namespace holostep::synth {

Step step_to(Foot foot, double start_s, double swing_s, double x_m, double y_m, double heading_deg,
             TargetFrame frame) {
  Step s;
  s.foot = foot;
  s.kind = StepKind::kStep;
  s.frame = frame;
  s.target = {x_m, y_m, deg_to_rad(heading_deg)};
  s.start_s = start_s;
  s.swing_s = swing_s;
  return s;
}

Step pivot_on(Foot foot, PivotPoint point, double start_s, double swing_s, double heading_deg,
              TargetFrame frame) {
  Step s;
  s.foot = foot;
  s.kind = StepKind::kPivot;
  s.frame = frame;
  s.target = {0.0, 0.0, deg_to_rad(heading_deg)};
  s.pivot = point;
  s.start_s = start_s;
  s.swing_s = swing_s;
  // A pivot slides on the floor: the sole barely clears it and the foot stays level.
  s.lift_height_m = 0.008;
  s.pitch_deg = 0.0;
  return s;
}

}  // namespace holostep::synth
