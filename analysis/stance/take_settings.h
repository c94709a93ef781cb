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
  double body_height_m = 0.0;  // > 0: given by the user (or the preset); skips estimation
  // Pelvis marker height over the floor / body height: the hip height of Winter's table (0.530;
  // ASIS and sacrum markers sit a few cm above the hip joint, body_height.h).
  double pelvis_height_ratio = 0.53;
  double seed_normalisation_m = 1.86;  // the seed's height for every subject (phasespace-epfl)
  // The floor (body_height.h): the lab's 0 while the lowest foot marker comes within this of it;
  // otherwise that marker's low level (this quantile of its heights) less the clearance of a foot
  // marker standing on the floor (the lowest foot marker's 2nd-percentile height over the lab
  // floor in 15 gait files of ../shared/data: -24 to 80 mm, median 26 mm).
  double floor_tolerance_m = 0.10;
  // Over a floor found from the feet, the hip joint lies this share of the inter-ASIS distance
  // below the ASIS markers (Bell, Pedersen and Brand 1990).
  double hip_below_asis_per_width = 0.30;
  double foot_low_quantile = 0.02;
  double foot_marker_clearance_m = 0.025;
};

struct ContactSettings {
  // Foot strike: a foot point within low_height_m of its lowest height in the take that has landed
  // there: it has stopped descending (|vertical speed| below strike_vertical_mps) or is at rest
  // (3-D speed below strike_speed_mps). The vertical rule sees the heel land while the foot still
  // rolls forward over it; the rest rule keeps the contact going once the heel marker rises as the
  // foot flattens (a marker behind and above the contact point rotates up with it). On the dev
  // gait files the strike counts stay the same for strike_vertical_mps 0.075..0.125,
  // strike_speed_mps 0.15..0.25 and low_height_m 0.02..0.04 (docs/validation.md).
  double low_height_m = 0.03;
  double strike_vertical_mps = 0.10;
  double strike_speed_mps = 0.25;
  // ... but a point that stopped descending while still moving faster than this skims the floor
  // in late swing (on a treadmill, seen in the belt's frame, the heel glides 2-11 mm above the
  // belt at ~2 m/s for 50-65 ms before it loads: subject01_walk1).
  double strike_skim_speed_mps = 1.5;
  // Foot off: the foot is still on the floor while some point is within off_height_m of its lowest
  // height and slower than off_speed_mps. At toe off the toe marker on the shoe is already 1-2 cm
  // up and rolling forward at about 1 m/s while the toe tip still touches (plate ends of the dev
  // files: toe 8.5-19 mm up, 1.1-1.6 m/s). Same counts for off_height_m 0.0175..0.02 and
  // off_speed_mps 1.1..1.5.
  double off_height_m = 0.02;
  double off_speed_mps = 1.2;
  // Feet without a heel marker get a virtual heel this far behind the back (ankle) marker: the
  // Plug-in Gait heel markers of the dev files sit 46-59 mm behind their ankle markers.
  double virtual_heel_behind_m = 0.05;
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
