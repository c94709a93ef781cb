// Generates a synthetic stepping take: a Capture sampled from a StepMotion at any rate, with
// optional seeded Gaussian noise and occlusion gaps, and its ground truth. Deterministic: the same
// script and options give a bit-identical capture.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/io/capture.h"
#include "analysis/io/read_error.h"
#include "analysis/synth/body_model.h"
#include "analysis/synth/step_motion.h"
#include "analysis/synth/step_script.h"
#include "analysis/synth/take_truth.h"

namespace holostep::synth {

// A marker missing (NaN) for every frame with start_s <= t < start_s + duration_s.
struct OcclusionGap {
  std::string marker;  // label, e.g. "M003"
  double start_s = 0.0;
  double duration_s = 0.0;
};

struct TakeOptions {
  double rate_hz = 480.0;
  double noise_mm = 0.0;   // standard deviation of each coordinate's Gaussian noise
  std::uint64_t seed = 1;  // seeds the noise
  std::vector<OcclusionGap> gaps;
  MarkerLayout layout = MarkerLayout::kPhasespace19;
  bool foot_events = true;  // "Foot Off" / "Foot Strike" events at every lift-off and landing
  // The lab frame the capture is written in: its vertical axis (Z, or Y as BTS and OpenSim write)
  // and the height of the floor in it (a lab origin below or above the floor).
  io::UpAxis up = io::UpAxis::kZ;
  double floor_m = 0.0;
};

struct SyntheticTake {
  io::Capture capture;  // format "synthetic", metres, in the lab frame of TakeOptions (up, floor)
  TakeTruth truth;
};

// Errors (bad script, rate, noise or gap) name the scenario, the option or step, and the reason.
io::Result<SyntheticTake> generate_take(const StepScript& script, const TakeOptions& options = {});
io::Result<SyntheticTake> generate_take(const StepMotion& motion, const TakeOptions& options = {});

}  // namespace holostep::synth
