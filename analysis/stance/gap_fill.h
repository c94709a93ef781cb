// Repair of short marker occlusions before filtering (a single NaN would turn every filtfilt
// output into NaN). The policy, stated once here and tested in gap_fill_test.cpp:
//  - an interior gap of at most max_gap samples takes the values of the not-a-knot cubic spline
//    through every valid sample of the channel (scipy CubicSpline(t_valid, x_valid), which also
//    gives a line for 2 valid samples and a parabola for 3);
//  - a leading or trailing gap of at most max_gap samples holds the nearest valid value
//    (extrapolating a cubic runs away within a few frames);
//  - a longer gap stays NaN and is reported, so the caller can mark the marker unusable there;
//  - a channel with no valid sample is an error; one valid sample can only fill edge gaps.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/stance/stance_settings.h"

namespace holostep::stance {

// A run of consecutive missing samples [start, start + length).
struct SampleRun {
  std::size_t start = 0;
  std::size_t length = 0;
  bool operator==(const SampleRun&) const = default;
};

enum class FillMethod { kSpline, kHoldNearest };

struct FilledGap {
  SampleRun run;
  FillMethod method = FillMethod::kSpline;
};

struct GapFillResult {
  std::vector<double> values;       // input with the fillable gaps repaired
  std::vector<FilledGap> filled;    // in time order
  std::vector<SampleRun> unfilled;  // longer than max_gap: still NaN in `values`
};

// Runs of NaN samples, in order.
std::vector<SampleRun> missing_runs(std::span<const double> values);

// Samples at uniform spacing (the spline's abscissa is the sample index).
io::Result<GapFillResult> gap_fill(std::span<const double> values, std::size_t max_gap_samples);

// Samples at the given strictly increasing, finite times (any unit).
io::Result<GapFillResult> gap_fill(std::span<const double> times, std::span<const double> values,
                                   std::size_t max_gap_samples);

// settings.max_gap_s at rate_hz, rounded to whole samples (120 at 480 Hz).
std::size_t max_gap_samples(const StanceSettings& settings, double rate_hz);

}  // namespace holostep::stance
