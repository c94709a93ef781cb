// A-posteriori stance filter (Boulic et al., CASA 2016): after the automaton, a stance whose
// foot barely moved since the previous stance of the same foot is a shuffle or weight shift,
// not a step. It is merged into that previous stance when both the ground distance is below
// micro_step_dist_bh·body height and the heading change is below micro_step_angle_deg; the
// merged stance spans previous.start .. this.end. The comparison is always against the previous
// stance as merged so far (pose = duration-weighted mean of its members), so a chain of
// shuffles collapses into one stance. Callers that prefer the pose recomputed from the frames
// have the spans and the per-input decisions to do so.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/stance/stance_settings.h"

namespace holostep::stance {

// One stance of one foot: frames (inclusive) and mean ground pose (metres, radians).
struct StancePose {
  std::size_t start_frame = 0;
  std::size_t end_frame = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

struct MergedStance {
  std::size_t start_frame = 0;
  std::size_t end_frame = 0;
  double x_m = 0.0;  // duration-weighted mean of the members
  double y_m = 0.0;
  double heading_rad = 0.0;      // weighted mean along the short way round, near the first member
  std::size_t first_input = 0;   // index of the first member in the input
  std::size_t merged_count = 0;  // members merged into the first (0: a plain stance)
};

struct MicroStepResult {
  std::vector<bool> merged_into_previous;  // per input stance
  std::vector<std::size_t> output_index;   // per input stance: its entry in `stances`
  std::vector<MergedStance> stances;
};

// Stances must be in time order without overlap; body height must be positive.
io::Result<MicroStepResult> filter_micro_steps(std::span<const StancePose> stances,
                                               double body_height_m,
                                               const StanceSettings& settings);

}  // namespace holostep::stance
