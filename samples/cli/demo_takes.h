// The captures `holostep demo` analyses: a user's file (--take), or HoloStep's own synthetic
// captures of its built-in scenarios (holostep synth). Each is analysed as `holostep analyze
// --dump-criteria` does and written as <dir>/<stem>.take.json and <stem>.criteria.csv, which the
// figures and the preview read back.
#pragma once

#include <string>

#include "analysis/io/read_error.h"
#include "analysis/stance/take.h"

namespace holostep::cli {

struct AnalysedTake {
  std::string capture_path;   // the capture read
  std::string take_path;      // <dir>/<stem>.take.json
  std::string criteria_path;  // <dir>/<stem>.criteria.csv
  stance::Take take;
};

// Reads and analyses `capture`; the outputs are named by `stem`. Errors name the capture and
// the reason (unreadable, no usable marker set or skeleton, no stance found).
io::Result<AnalysedTake> analyse_capture(const std::string& capture, const std::string& dir,
                                         const std::string& stem);

// Writes the built-in scenario `scenario` (synth::scenario_list) as <dir>/<scenario>.c3d at the
// seed's 480 Hz with its ground truth beside it (<scenario>.truth.json); returns the C3D path.
io::Result<std::string> write_synthetic_capture(const std::string& scenario,
                                                const std::string& dir);

}  // namespace holostep::cli
