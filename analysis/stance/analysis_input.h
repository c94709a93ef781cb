// What a stance analysis reads of a file: the points (C3D) or joints (BVH) its marker set can use,
// no analog data. The analysis is kinematic (force plates serve only its validation), a gait-lab
// C3D holds 100+ points and dozens of analog channels of which it uses a dozen markers, and a
// BVH rig's arms and fingers need no forward kinematics for the feet.
#pragma once

#include <string>

#include "analysis/io/readers.h"

namespace holostep::stance {

// `markers` as AnalyzeTakeJob::markers ("auto", a preset name or a marker-set JSON path).
io::ReadOptions analysis_read_options(const std::string& markers = "auto");

}  // namespace holostep::stance
