// The person's motion beside the take (holostep.take-motion/1, docs/formats.md): the feet, the
// pelvis and the head as points in the take frame, resampled to 60 Hz, so the web preview can
// replay the capture as a stick figure next to the generated character. An optional output of
// the analysis (AnalyzeTakeJob::motion, `holostep analyze --motion`).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/stance/body_markers.h"
#include "analysis/stance/registration.h"
#include "analysis/stance/take_frame.h"

namespace holostep::stance {

inline constexpr const char* kTakeMotionSchema = "holostep.take-motion/1";
inline constexpr double kTakeMotionRateHz = 60.0;  // the page's frame rate; a person moves slower

// Points per sample: x right, y forward (take frame, metres), z up from the lab floor; NaN where
// the capture did not see the segment.
struct TakeMotion {
  double rate_hz = kTakeMotionRateHz;
  double start_s = 0.0;  // file time of sample 0 (the take's times are file times too)
  std::size_t samples = 0;
  // 3 * samples each. The feet are the registered reference points (what the stance poses
  // average) at the height of the foot markers; the pelvis the registered pelvis at the height
  // of its markers; the head the centroid of the head markers (empty when there are none).
  std::vector<double> left_foot, right_foot, pelvis, head;
};

// Samples the analysed frames of `body` (already cropped to the analysed range, which starts at
// file time `offset_s`) every 1/rate_hz s, linearly between frames. `reg` holds the filtered
// tracks of the same frames.
TakeMotion sample_take_motion(const BodyMarkers& body, const RegisteredBody& reg,
                              const TakeFrame& frame, double offset_s,
                              double rate_hz = kTakeMotionRateHz);

// Atomic write of the JSON: coordinates rounded to 0.1 mm, an unseen point as null.
io::Result<bool> write_take_motion_json(const TakeMotion& motion, const std::string& take_name,
                                        const std::string& path);

}  // namespace holostep::stance
