// What the fit keeps of one episode (a take of the seed's protocol, or one episode of a session
// split by `holostep analyze --episodes`): its target and choices, its foot moves with their kind
// and geometry, the strategy features, and its footprints in the exemplar's normalised form
// (docs/model-format.md). Made from the take file alone.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "analysis/model/take_reader.h"

namespace holostep::model {

enum class MoveKind { kForward = 0, kSide = 1, kBack = 2, kPivot = 3 };
inline constexpr int kMoveKindCount = 4;

// A pose in the episode's initial pelvis frame, body heights.
struct NormalisedPose {
  double x_bh = 0.0;
  double y_bh = 0.0;
  double heading_rad = 0.0;
};

struct FootMove {
  stance::Foot foot = stance::Foot::kLeft;
  double lift_s = 0.0;  // take time
  double land_s = 0.0;
  NormalisedPose to;  // where it lands
  MoveKind kind = MoveKind::kForward;
  double length_bh = 0.0;  // along the feet's mean heading before the lift (back steps < 0)
  double width_bh = 0.0;   // across it, positive away from the other foot
  double heading_change_deg = 0.0;
  double displacement_bh = 0.0;  // |move|
};

inline constexpr int kFeatureCount =
    5;  // extra rotation, extra distance, step rotation, length, share

struct EpisodeSample {
  std::string take;
  std::string subject;          // "" when the take has no subject
  bool aggregate_only = false;  // no per-episode value of it may enter the model
  double dx_bh = 0.0;
  double dy_bh = 0.0;
  double gamma_deg = 0.0;
  int starting_foot = 0;  // 0 left, 1 right
  int step_count = 0;
  int strategy = 0;  // 0 line of sight, 1 shortest path, 2 other
  std::array<double, kFeatureCount> features{};
  std::vector<FootMove> moves;
  NormalisedPose rest_left, rest_right;
  double rest_foot_gap_bh = 0.0;
  std::vector<double> double_support_s;
  std::optional<double> first_lift_s;  // motion start -> first lift (needs the episode block)
  std::optional<double> settle_s;      // last landing -> motion end (needs the episode block)
};

struct SampleSettings {
  double max_reach_bh = 0.0;   // > 0: farther targets are out of range; 0: no limit
  double pivot_max_bh = 0.07;  // a move shorter than this is a pivot
  int max_step_count = 16;     // the format's capacity (kMaxFootprints)
};

// The sample of a take, or why it cannot be fitted (out of range, not rest to rest, too few
// stances, inconsistent stances): `why` then names the reason.
std::optional<EpisodeSample> make_sample(const TakeRecord& record, const SampleSettings& settings,
                                         std::string& why);

const char* to_string(MoveKind k);

}  // namespace holostep::model
