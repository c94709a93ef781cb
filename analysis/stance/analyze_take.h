// The stance-analysis job: one capture in, one Take out. Inputs are explicit (the capture, the
// marker set, the settings); outputs are the take and, on request, the per-frame criteria.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/io/capture.h"
#include "analysis/io/read_error.h"
#include "analysis/stance/helper_thread.h"
#include "analysis/stance/stance_automaton.h"
#include "analysis/stance/strategy.h"
#include "analysis/stance/take.h"
#include "analysis/stance/take_motion.h"
#include "analysis/stance/take_settings.h"

namespace holostep::stance {

// Per-frame values behind the stances (--dump-criteria).
struct FrameCriteria {
  std::vector<double> v_left, v_right;  // V per 480 Hz frame, smoothed
  std::vector<double> c_left, c_right;  // C = V - V_other / 2
  std::vector<FootState> state_left, state_right;
};

struct AnalyzeTakeJob {
  const io::Capture* capture = nullptr;
  std::string markers = "auto";  // preset name or marker-set JSON path
  AnalysisSettings settings;
  FrameCriteria* criteria = nullptr;  // optional output
  // Optional output: the filtered pelvis path in the take frame, one entry per analysed frame
  // (index 0 = Take::analysed_first_frame); what `analyze --episodes` splits sessions with.
  PelvisPath* pelvis_path = nullptr;
  // Optional output: the feet, pelvis and head at 60 Hz in the take frame (take_motion.h), what
  // the web preview replays beside the generated motion (`analyze --motion`).
  TakeMotion* motion = nullptr;
  // Optional: a second thread for the right foot's registration and the contact smoothing (a
  // lone long take on a machine with a spare core). Same results with or without.
  HelperThread* helper = nullptr;

  // Checks the inputs (absurd settings, empty capture) before Run; the message says what is wrong.
  bool Validate(std::string& why) const;
  io::Result<Take> Run() const;
};

}  // namespace holostep::stance
