// Entry points of the capture readers. Each returns a Capture or a ReadError naming file, place
// and reason; none throws and none returns a partial result.
#pragma once

#include <functional>
#include <string>

#include "analysis/io/capture.h"
#include "analysis/io/label_filter.h"
#include "analysis/io/read_error.h"

namespace holostep::io {

struct C3dReadOptions {
  bool read_analog = true;  // analog channels and force plates
  // Points this filter leaves out are neither decoded nor put in the Capture (nor checked for
  // corrupt samples): a gait-lab file holds 100+ points of which an analysis uses a dozen. It
  // sees every label of the file at once (LabelFilter::select). Empty: every point.
  LabelFilter keep_point;
};

struct BvhReadOptions {
  // Metres per BVH unit; 0 = guess from the skeleton's leg length (cm vs m vs CMU units) and warn.
  double metres_per_unit = 0.0;
  // Joints whose label this returns false for get no marker trajectory, and no world pose unless
  // a kept joint hangs below them (Skeleton::world_position/world_rotation stay zero for them); an
  // end site goes with its parent. The Skeleton still lists every joint (names, parents, offsets).
  // The motion channels of joints that need no world pose are not parsed (so not checked for bad
  // numbers either; each row's token count still is). An analysis needs the legs and the hips of
  // a 30-60 joint rig. Empty: every joint.
  LabelFilter keep_joint;
};

struct TrcReadOptions {
  // Markers whose label this returns false for are not put in the Capture and their columns are
  // not parsed (so not checked for bad numbers either; the row's field count still is). Empty:
  // every marker.
  LabelFilter keep_marker;
};

Result<Capture> read_c3d(const std::string& path, const C3dReadOptions& options = {});
Result<Capture> read_trc(const std::string& path, const TrcReadOptions& options = {});
Result<Capture> read_mot(const std::string& path);  // OpenSim .mot / .sto tables
Result<Capture> read_bvh(const std::string& path, const BvhReadOptions& options = {});

struct ReadOptions {
  C3dReadOptions c3d;
  TrcReadOptions trc;
  BvhReadOptions bvh;
};

// Dispatches on the file's extension (case-insensitive): .c3d .trc .mot .sto .bvh.
Result<Capture> read_capture(const std::string& path, const ReadOptions& options = {});

}  // namespace holostep::io
