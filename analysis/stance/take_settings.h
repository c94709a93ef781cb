// Tunables of the take-level stages (calibration, registration, contacts, strategy), each named
// once with its unit. The per-foot stance stages have theirs in stance_settings.h.
#pragma once

#include <string>

#include "analysis/stance/stance_settings.h"

namespace holostep::stance {

struct CalibrationSettings {
  double still_window_s = 0.25;  // length of the still window that defines the calibration pose
  double still_range_m = 0.01;   // max extent of each foot marker coordinate inside that window
  // The pelvis starts shifting weight before a foot lifts (1.5 cm in the first 0.25 s of some seed
  // trials), so "nearly motionless" is looser for it.
  double pelvis_still_range_m = 0.03;
  double search_s = 0.5;       // the still window must start within this much of the take's start
  long user_first_frame = -1;  // >= 0: use frames [user_first_frame, user_last_frame] instead
  long user_last_frame = -1;
};

struct BodyHeightSettings {
  double body_height_m = 0.0;          // > 0: given by the user (or the preset); skips estimation
  double pelvis_height_ratio = 0.53;   // pelvis marker height / body height (anthropometry)
  double seed_normalisation_m = 1.86;  // the seed's height for every subject (phasespace-epfl)
};

struct ContactSettings {
  // A foot point slower than this and low is in contact. The heel comes to rest abruptly at foot
  // strike, while at push-off the toe marker on the shoe already rolls forward under load, so the
  // off threshold is higher. Tuned on the dev gait files against their force plates
  // (docs/validation.md): strike 0.25 m/s, off 0.8 m/s.
  double strike_speed_mps = 0.25;
  double off_speed_mps = 0.8;
  double low_height_m = 0.03;    // ... and this close to its lowest height in the take
  double search_window_s = 0.4;  // how far before/after a stance a contact may extend
  double smoothing_hz = 12.0;    // zero-phase low-pass of foot points before their speed
};

struct StrategySettings {
  double min_translation_bh = 0.1;  // below this the take is a turn in place ("other")
  double align_tolerance_deg = 25;  // heading "faces" a direction within this
};

struct AnalysisSettings {
  StanceSettings stance;
  CalibrationSettings calibration;
  BodyHeightSettings body;
  ContactSettings contact;
  StrategySettings strategy;
  double min_tracked_s = 1.0;  // shortest range with both feet tracked that is worth analysing
};

}  // namespace holostep::stance
