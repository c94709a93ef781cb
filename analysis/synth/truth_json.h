// Ground truth of a synthetic take as JSON, schema "holostep.synth-truth/1": what the analysis of
// the generated capture must find (stances, starting foot, step count, displacement, gamma) and
// how the capture was generated (rate, noise, seed, gaps, layout).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "analysis/io/read_error.h"
#include "analysis/synth/synthetic_take.h"
#include "analysis/synth/take_truth.h"

namespace holostep::synth {

inline constexpr const char* kTruthSchema = "holostep.synth-truth/1";

// Angles in degrees, lengths in metres, times in seconds from frame index 0.
nlohmann::json truth_to_json(const TakeTruth& truth, const TakeOptions& options);
// Writes the JSON (2-space indent, trailing newline) atomically.
io::Result<bool> write_truth_json(const TakeTruth& truth, const TakeOptions& options,
                                  const std::string& path);

}  // namespace holostep::synth
