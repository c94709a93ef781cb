// What a synthetic take is known to contain: the stances, the step count and starting foot the
// analysis must recover, and the body's displacement and re-orientation.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/synth/planar_pose.h"
#include "analysis/synth/step_motion.h"
#include "analysis/synth/step_script.h"

namespace holostep::synth {

// A time span during which a foot is exactly fixed.
struct TruthStance {
  Foot foot = Foot::kLeft;
  double start_s = 0.0;         // landing (0 for the initial stance)
  double end_s = 0.0;           // lift-off (the take's duration for the final stance)
  std::size_t start_frame = 0;  // first frame with time >= start_s at the take's rate
  std::size_t end_frame = 0;    // last frame with time <= end_s
  PlanarPose pose;              // world, heading unwrapped
  // Reached by a micro-adjustment (< 3 cm and < 5 deg): the analysis must merge it into the
  // previous stance of the same foot.
  bool merged = false;
};

struct TruthSwing {
  Foot foot = Foot::kLeft;
  StepKind kind = StepKind::kStep;
  double start_s = 0.0;
  double end_s = 0.0;
  double distance_m = 0.0;  // foot centre, lift-off to landing
  double turn_deg = 0.0;    // signed, counter-clockwise positive
  bool micro = false;
};

struct TakeTruth {
  std::string scenario;
  double rate_hz = 0.0;
  std::size_t frames = 0;
  double duration_s = 0.0;
  double body_height_m = 0.0;
  double head_top_m = 0.0;  // highest head marker (what an analysis may take as body height)

  std::vector<TruthStance> stances;  // every stance, ordered by start then left before right
  std::vector<TruthSwing> swings;    // in time order
  // Foot of the first swing that is not a micro-adjustment; none for a take without steps.
  std::optional<Foot> starting_foot;
  int stance_count = 0;  // after merging micro-adjustments
  int step_count = 0;    // stance_count - 2
  int micro_adjustments = 0;

  PlanarPose pelvis_initial;  // world, at t = 0
  PlanarPose pelvis_final;    // world, at the end
  Vec2 displacement_m;        // final pelvis in the initial body frame (x right, y forward)
  double gamma_deg = 0.0;     // re-orientation, wrapped to (-180, 180]
  double turn_deg = 0.0;      // the same, unwrapped (e.g. -180 for a half turn to the right)

  // The pelvis keeps settling after the last landing (it lags the feet), so an analysis that
  // averages the pelvis over the final common rest of both feet (from the later of their last
  // merged stance starts to the end) measures this mean rather than pelvis_final.
  double final_rest_start_s = 0.0;
  PlanarPose pelvis_final_rest_mean;  // mean over the frames of that window, heading unwrapped
  double gamma_final_rest_mean_deg = 0.0;
};

// Truth of `motion` sampled at `rate_hz` (frames and frame indices depend on the rate only).
TakeTruth make_truth(const StepMotion& motion, double rate_hz, double head_top_m);
// Number of samples of a take of `duration_s` at `rate_hz` (both ends included).
std::size_t frame_count(double duration_s, double rate_hz);
// The stances an analysis reports: micro-adjustment stances merged into the previous stance of
// the same foot (which keeps its start and pose and takes the merged stance's end).
std::vector<TruthStance> merged_stances(const TakeTruth& truth);

}  // namespace holostep::synth
