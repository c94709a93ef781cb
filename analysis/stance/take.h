// What the analysis derives from one capture (schema holostep.take/1, docs/formats.md): the
// stances of each foot, their contacts, and the take-level facts the stepping model is fitted on.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace holostep::stance {

enum class Foot { kLeft, kRight };
inline const char* to_string(Foot f) { return f == Foot::kLeft ? "left" : "right"; }

// A pose on the ground in the take frame: origin = pelvis at calibration, +y = the body's front
// at calibration, +x = its right; heading counter-clockwise from +y (left turn positive).
struct GroundPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

struct Stance {
  Foot foot = Foot::kLeft;
  std::size_t start_frame = 0;  // inclusive, frame index from the file's first frame
  std::size_t end_frame = 0;    // inclusive
  double start_s = 0.0;
  double end_s = 0.0;
  GroundPose pose;         // mean over the stance
  std::size_t merged = 0;  // micro-adjustment stances merged into this one
  // Contact interval around the stance (foot strike .. foot off), see contacts.h.
  double contact_start_s = 0.0;
  double contact_end_s = 0.0;
  // Pinned part (pinned_interval.h): the longest run inside the stance where the foot itself is
  // below the stance threshold; what a runtime pins to the ground. Absent when `pinned` is false.
  bool pinned = false;
  double pinned_start_s = 0.0;
  double pinned_end_s = 0.0;
};

enum class Strategy { kLineOfSight, kShortestPath, kOther };
inline const char* to_string(Strategy s) {
  return s == Strategy::kLineOfSight    ? "line_of_sight"
         : s == Strategy::kShortestPath ? "shortest_path"
                                        : "other";
}

struct TakeEvent {
  std::string kind;  // "foot_strike", "foot_off"
  Foot foot = Foot::kLeft;
  double time_s = 0.0;
};

struct Take {
  std::string source_path;
  std::string name;  // file name without extension
  double rate_hz = 0.0;
  std::size_t frames = 0;
  std::string preset;
  double body_height_m = 0.0;
  std::string body_height_source;        // "user", "preset", "head marker", "leg length"
  std::size_t analysed_first_frame = 0;  // the range with both feet tracked (inclusive)
  std::size_t analysed_last_frame = 0;
  std::size_t calibration_first = 0;
  std::size_t calibration_last = 0;
  bool calibration_still = false;
  bool starts_at_rest = false;
  bool ends_at_rest = false;

  std::vector<Stance> stances;  // both feet, ordered by start time
  std::vector<TakeEvent> events;
  std::optional<Foot> starting_foot;  // null when the take starts in motion
  int step_count = 0;

  GroundPose initial_pelvis;  // take frame (so initial is ~ (0, 0, 0))
  GroundPose final_pelvis;
  double dx_m = 0.0;  // target displacement in the initial body frame: x right, y forward
  double dy_m = 0.0;
  double dx_bh = 0.0;
  double dy_bh = 0.0;
  double gamma_deg = 0.0;  // re-orientation in (-180, 180]
  Strategy strategy = Strategy::kOther;
  std::string strategy_reason;

  std::vector<std::string> warnings;
};

}  // namespace holostep::stance
