// The in-memory form every reader produces: one take of motion capture, in metres.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace holostep::io {

enum class UpAxis { kX, kY, kZ };

inline const char* to_string(UpAxis a) {
  return a == UpAxis::kX ? "x" : a == UpAxis::kY ? "y" : "z";
}

// One named 3D trajectory. Samples are frame-major: xyz[3*f + k]. A missing sample is NaN in all
// three coordinates. float keeps a 1 GB capture under ~1.5 GB in memory; metres at float precision
// are still sub-micrometre over a lab volume.
struct Trajectory {
  std::string label;
  std::vector<float> xyz;       // frames * 3, metres for markers; raw values for computed points
  std::vector<float> residual;  // frames (optional, empty when the format has none); <0 = invalid
  std::string kind = "marker";  // "marker", or for computed points: angle, force, moment, power,...

  std::size_t frames() const { return xyz.size() / 3; }
  bool valid(std::size_t f) const { return !std::isnan(xyz[3 * f]); }
  float x(std::size_t f) const { return xyz[3 * f]; }
  float y(std::size_t f) const { return xyz[3 * f + 1]; }
  float z(std::size_t f) const { return xyz[3 * f + 2]; }
};

struct Event {
  std::string label;    // e.g. "Foot Strike"
  std::string context;  // e.g. "Left", "Right", "General"
  double time_s = 0.0;  // seconds from the file's first frame (frame index 0 = 0 s)
};

// One analog channel, scaled: value = (raw - offset) * scale * gen_scale.
struct AnalogChannel {
  std::string label;
  std::string unit;
  std::vector<float> values;  // analog_frames samples at Capture::analog_rate_hz
};

// A force platform as described by FORCE_PLATFORM; channels index Capture::analogs (0-based).
struct ForcePlate {
  int type = 0;
  std::vector<int> channels;  // 0-based indices into Capture::analogs, in the plate type's order
  int vertical_channel = -1;  // 0-based index of Fz (types 1, 2, 4: third channel), -1 if unknown
  // Type 3 (Kistler, four vertical sensors: fx12 fx34 fy14 fy23 fz1 fz2 fz3 fz4) has no single Fz
  // channel: the vertical force is the sum of these four. Empty for the other types.
  std::vector<int> vertical_sum_channels;
  std::vector<float> corners;  // 4 corners * 3, metres, lab frame (empty when absent)
  std::vector<float> origin;   // 3 values as stored (plate frame), empty when absent
};

// Skeleton captures (BVH): world transforms per frame after forward kinematics.
struct Skeleton {
  std::vector<std::string> joint_names;
  std::vector<int> parents;            // -1 for the root
  std::vector<float> world_position;   // frames * joints * 3, metres
  std::vector<float> world_rotation;   // frames * joints * 4, quaternion x, y, z, w
  std::vector<float> offsets;          // joints * 3, rest offsets from parent, metres
  std::vector<std::string> end_sites;  // names of end-site pseudo joints (also in joint_names)
  std::size_t joints() const { return joint_names.size(); }
};

struct Capture {
  std::string source_path;
  std::string format;         // "c3d", "trc", "mot", "sto", "bvh", "synthetic"
  std::string processor;      // C3D: "intel", "dec", "mips"; empty otherwise
  std::string point_storage;  // C3D: "float" or "integer"
  double rate_hz = 0.0;
  std::size_t frames = 0;
  long first_frame = 1;      // frame number of sample 0 as stored in the file
  UpAxis up = UpAxis::kZ;    // declared (C3D: POINT:Y_SCREEN/ Z guess; TRC/BVH: Y)
  std::string source_units;  // units as found in the file ("mm", "cm", "m", ...)

  std::vector<Trajectory> markers;   // metres, right-handed lab frame
  std::vector<Trajectory> computed;  // non-marker points (angles, forces...), not unit-scaled
  std::vector<Event> events;

  double analog_rate_hz = 0.0;
  std::vector<AnalogChannel> analogs;
  std::vector<ForcePlate> force_plates;

  std::optional<Skeleton> skeleton;
  std::vector<std::string> warnings;  // non-fatal oddities the reader noticed

  double duration_s() const { return frames > 0 && rate_hz > 0 ? (frames - 1) / rate_hz : 0.0; }
  const Trajectory* find_marker(const std::string& label) const {
    for (const auto& m : markers) {
      if (m.label == label) return &m;
    }
    return nullptr;
  }
};

}  // namespace holostep::io
