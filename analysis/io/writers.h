// Writers: every one writes atomically (temp file in the target folder, then rename), so a
// failure leaves either the old file or nothing, never half a file.
#pragma once

#include <string>

#include "analysis/io/capture.h"
#include "analysis/io/read_error.h"

namespace holostep::io {

enum class C3dProcessor { kIntel, kDec, kMips };
enum class C3dStorage { kFloat, kInteger };

struct C3dWriteOptions {
  C3dProcessor processor = C3dProcessor::kIntel;
  C3dStorage storage = C3dStorage::kFloat;
  double point_scale = 0.0;  // mm per integer count; 0 = choose from the data (max |coord|/32000)
  // Some writers leave these out (BTS: POINT holds only USED, LABELS and FRAMES); a reader then
  // assumes mm and infers the vertical axis. false writes such a file.
  bool point_units = true;  // POINT:UNITS "mm"
  bool screen_axes = true;  // POINT:X_SCREEN / Y_SCREEN from the capture's up axis
};

// Writes markers (in mm, POINT:UNITS "mm" unless the options leave it out), events and analog
// channels. Returns an error (file, reason) instead of throwing. The result reads back with
// read_c3d to within one scale step.
Result<bool> write_c3d(const Capture& capture, const std::string& path,
                       const C3dWriteOptions& options = {});
// OpenSim TRC v4 (mm), tab separated.
Result<bool> write_trc(const Capture& capture, const std::string& path);
// CSV: frame,time_s, then LABEL_x,LABEL_y,LABEL_z per marker in file order, metres, empty =
// missing.
Result<bool> write_csv(const Capture& capture, const std::string& path);

}  // namespace holostep::io
