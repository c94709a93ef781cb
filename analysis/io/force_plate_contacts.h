// Foot contacts on force plates, from each plate's vertical-force analog channel: the reference
// that marker-based stance detection is validated against.
#pragma once

#include <string>
#include <vector>

#include "analysis/io/capture.h"

namespace holostep::io {

struct PlateContactSettings {
  double threshold_n = 20.0;     // load = |Fz - baseline| above this
  double min_duration_s = 0.05;  // shorter loaded runs are knocks and spikes, not steps
  // A Foot Strike this close to a contact's start (else a Foot Off this close to its end) names
  // the contact's foot.
  double event_window_s = 0.06;
  // false: feet from the markers only, so the two rules can be checked against each other.
  bool use_events = true;
};

struct PlateContact {
  int plate = -1;           // index into Capture::force_plates
  double start_s = 0.0;     // first loaded sample, seconds from the file's first frame
  double end_s = 0.0;       // last loaded sample
  bool complete = true;     // false when the record's start or end cuts the contact
  double baseline_n = 0.0;  // the plate's unloaded level, subtracted before thresholding
  double peak_n = 0.0;      // largest |Fz - baseline| during the contact
  std::string foot;         // "left", "right", or "" when no rule decides
  std::string foot_rule;    // "events", "markers over plate", "lowest heel", or ""
};

// Contacts of every plate, ordered by start time, from its vertical force (the vertical channel,
// or for type 3 the sum of its four vertical sensors). Plates without one are skipped. Time base:
// analog sample k is at k / analog_rate_hz, except for OpenSim tables (format "mot"/"sto") with a
// "time" channel, whose own (rounded) time column is used.
std::vector<PlateContact> plate_contacts(const Capture& capture,
                                         const PlateContactSettings& settings = {});

// The unloaded level of one vertical-force record: its median (NaN ignored), unless fewer than
// half the samples lie within threshold_n of it. That happens when the plate is loaded most of the
// time (treadmill GRF tables); then the median of the densest threshold_n-wide band of values,
// which is the flat unloaded stretch, is used instead.
double plate_baseline(const std::vector<float>& vertical_force, double threshold_n);

}  // namespace holostep::io
