#include "analysis/stance/micro_step_filter.h"

#include <cmath>
#include <string>
#include <utility>

#include "analysis/stance/angles.h"

namespace holostep::stance {

namespace {

io::ReadError filter_error(std::string where, std::string reason) {
  return io::ReadError{"", std::move(where), std::move(reason)};
}

double frames_of(std::size_t start, std::size_t end) {
  return static_cast<double>(end - start + 1);
}

}  // namespace

io::Result<MicroStepResult> filter_micro_steps(std::span<const StancePose> stances,
                                               double body_height_m,
                                               const StanceSettings& settings) {
  if (!(body_height_m > 0.0) || !std::isfinite(body_height_m)) {
    return filter_error("micro-step filter",
                        "body height " + std::to_string(body_height_m) + " m must be positive");
  }
  for (std::size_t i = 0; i < stances.size(); ++i) {
    const StancePose& s = stances[i];
    const std::string where = "stance " + std::to_string(i);
    if (s.end_frame < s.start_frame) {
      return filter_error(where, "ends before it starts");
    }
    if (i > 0 && s.start_frame <= stances[i - 1].end_frame) {
      return filter_error(where, "starts at frame " + std::to_string(s.start_frame) +
                                     ", not after the previous stance's end frame " +
                                     std::to_string(stances[i - 1].end_frame));
    }
    if (!std::isfinite(s.x_m) || !std::isfinite(s.y_m) || !std::isfinite(s.heading_rad)) {
      return filter_error(where, "pose is not finite");
    }
  }
  const double max_distance = settings.micro_step_dist_bh * body_height_m;
  MicroStepResult out;
  double weight = 0.0;  // frames in the current merged stance
  for (std::size_t i = 0; i < stances.size(); ++i) {
    const StancePose& s = stances[i];
    const double w = frames_of(s.start_frame, s.end_frame);
    bool merge = false;
    double turn = 0.0;
    if (!out.stances.empty()) {
      const MergedStance& prev = out.stances.back();
      turn = to_radians(wrap_deg_180(to_degrees(s.heading_rad - prev.heading_rad)));
      const double distance = std::hypot(s.x_m - prev.x_m, s.y_m - prev.y_m);
      merge = distance < max_distance && std::abs(to_degrees(turn)) < settings.micro_step_angle_deg;
    }
    out.merged_into_previous.push_back(merge);
    if (!merge) {
      out.stances.push_back({s.start_frame, s.end_frame, s.x_m, s.y_m, s.heading_rad, i, 0});
      weight = w;
    } else {
      MergedStance& m = out.stances.back();
      const double f = w / (weight + w);
      m.x_m += f * (s.x_m - m.x_m);
      m.y_m += f * (s.y_m - m.y_m);
      m.heading_rad += f * turn;
      m.end_frame = s.end_frame;
      ++m.merged_count;
      weight += w;
    }
    out.output_index.push_back(out.stances.size() - 1);
  }
  return out;
}

}  // namespace holostep::stance
