// Ground motion of the pelvis: it follows the midpoint and mean heading of the feet with a lag,
// as a sum of min-jerk ramps (one per step) so that overlapping steps blend smoothly and the
// pelvis is exactly still once every ramp has finished.
#pragma once

#include <vector>

#include "analysis/synth/planar_pose.h"

namespace holostep::synth {

struct PelvisRamp {
  double start_s = 0.0;
  double end_s = 0.0;
  PlanarPose delta;  // change of position and (unwrapped) heading over the ramp
};

class PelvisTrajectory {
 public:
  explicit PelvisTrajectory(PlanarPose start) : start_(start) {}
  void add_ramp(const PelvisRamp& ramp) { ramps_.push_back(ramp); }

  PlanarPose at(double t_s) const;
  const PlanarPose& start_pose() const { return start_; }
  double settled_s() const;  // end of the last ramp (0 without ramps)
  const std::vector<PelvisRamp>& ramps() const { return ramps_; }

 private:
  PlanarPose start_;
  std::vector<PelvisRamp> ramps_;
};

}  // namespace holostep::synth
