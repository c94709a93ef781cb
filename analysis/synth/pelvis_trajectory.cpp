#include "analysis/synth/pelvis_trajectory.h"

#include <algorithm>

#include "analysis/synth/min_jerk.h"

namespace holostep::synth {

PlanarPose PelvisTrajectory::at(double t_s) const {
  PlanarPose p = start_;
  for (const PelvisRamp& r : ramps_) {
    const double b = min_jerk(progress(t_s, r.start_s, r.end_s));
    p.x_m += r.delta.x_m * b;
    p.y_m += r.delta.y_m * b;
    p.heading_rad += r.delta.heading_rad * b;
  }
  return p;
}

double PelvisTrajectory::settled_s() const {
  double end = 0.0;
  for (const PelvisRamp& r : ramps_) end = std::max(end, r.end_s);
  return end;
}

}  // namespace holostep::synth
