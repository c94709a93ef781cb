// The support limits of a sub-model: over every fitted episode, the rest stance and the stance
// after each foot move (both feet on the ground), and each move in the frame of both feet before
// its lift, measured as the planner measures them (runtime/core/support_pose.h), their extremes
// widened by the settings' margins. With aggregate-only data an extreme is the 0 or 1 quantile
// of at least min_aggregate_count values, as the step statistics'.
#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/model/section_fits.h"
#include "runtime/core/support_pose.h"

namespace holostep::model {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

runtime::GroundPose pose_of(const NormalisedPose& p) {
  return {{static_cast<float>(p.x_bh), static_cast<float>(p.y_bh)},
          static_cast<float>(p.heading_rad)};
}

// Rounds away from the data, to the digits the file keeps (6 significant), so that writing does
// not move a limit inside a captured pose.
double outward(double v, bool up) {
  if (v == 0.0) return v;
  const double scale = std::pow(10.0, std::floor(std::log10(std::fabs(v))) - 5.0);
  return (up ? std::ceil(v / scale) : std::floor(v / scale)) * scale;
}

}  // namespace

LimitsFit fit_limits(const SamplePointers& s, const FitSettings& settings, bool aggregate_only) {
  LimitsFit l;
  const float length = static_cast<float>(settings.foot_length_bh);
  const float width = static_cast<float>(settings.foot_width_bh);
  constexpr double kLow = std::numeric_limits<double>::lowest();
  constexpr double kHigh = std::numeric_limits<double>::max();
  double step = kLow, forward = kLow, back = kLow, across = kLow, turn = kLow;
  double gap = kHigh, distance = kLow, yaw = kLow, toe_in = kLow, crossing = kLow;
  double swing = kHigh, pause = kHigh;
  for (const EpisodeSample* e : s) {
    std::array<runtime::GroundPose, 2> feet = {pose_of(e->rest_left), pose_of(e->rest_right)};
    const auto stance = [&] {
      gap = std::min(gap, static_cast<double>(runtime::feet_gap(feet[0], feet[1], length, width)));
      distance = std::max(distance,
                          static_cast<double>(std::hypot(feet[1].position.x - feet[0].position.x,
                                                         feet[1].position.y - feet[0].position.y)));
      const double y = runtime::feet_yaw_rad(feet[0], feet[1]) * kRadToDeg;
      yaw = std::max(yaw, y);
      toe_in = std::max(toe_in, -y);
      crossing = std::max(crossing, -static_cast<double>(runtime::feet_lateral(feet[0], feet[1])));
      ++l.support_poses;
    };
    stance();
    for (const FootMove& m : e->moves) {
      const int i = m.foot == stance::Foot::kLeft ? 0 : 1;
      const runtime::GroundPose to = pose_of(m.to);
      const runtime::MoveMeasures d = runtime::measure_move(feet[i], to, feet[1 - i]);
      step = std::max(step, static_cast<double>(d.displacement));
      forward = std::max(forward, static_cast<double>(d.along));
      back = std::max(back, -static_cast<double>(d.along));
      across = std::max(across, std::fabs(static_cast<double>(d.across)));
      turn = std::max(turn, std::fabs(d.turn_rad * kRadToDeg));
      ++l.moves;
      swing = std::min(swing, m.land_s - m.lift_s);
      feet[i] = to;
      stance();
    }
    for (const double d : e->double_support_s) pause = std::min(pause, d);
  }
  const int need = aggregate_only ? std::max(1, settings.min_aggregate_count) : 1;
  if (l.support_poses < need || l.moves < need) return LimitsFit{};
  const double mb = settings.limit_margin_bh;
  const double md = settings.limit_margin_deg;
  l.fitted = true;
  l.margin_bh = mb;
  l.margin_deg = md;
  l.foot_length_bh = settings.foot_length_bh;
  l.foot_width_bh = settings.foot_width_bh;
  l.max_step_bh = outward(step + mb, true);
  l.max_step_length_bh = outward(forward + mb, true);
  l.max_back_step_length_bh = outward(back + mb, true);
  l.max_step_width_bh = outward(across + mb, true);
  l.max_step_turn_deg = std::min(180.0, outward(turn + md, true));
  l.min_feet_gap_bh = outward(gap - mb, false);
  l.max_feet_distance_bh = outward(distance + mb, true);
  // Never below 0: a limit "toes at least this far apart" is not one the planner has.
  l.max_feet_yaw_deg = std::clamp(outward(yaw + md, true), 0.0, 180.0);
  l.max_feet_toe_in_deg = std::clamp(outward(toe_in + md, true), 0.0, 180.0);
  l.max_feet_crossing_bh = outward(crossing + mb, true);
  l.margin_s = settings.limit_margin_s;
  l.min_swing_s = std::max(0.01, outward(swing - settings.limit_margin_s, false));
  l.min_double_support_s =
      pause < kHigh ? std::max(0.0, outward(pause - settings.limit_margin_s, false)) : 0.0;
  return l;
}

}  // namespace holostep::model
