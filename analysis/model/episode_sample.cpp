#include "analysis/model/episode_sample.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace holostep::model {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;

double wrap_pi(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

// Mean direction of two headings (the feet can disagree by tens of degrees; never by 180).
double mean_heading(double a, double b) {
  return std::atan2(std::sin(a) + std::sin(b), std::cos(a) + std::cos(b));
}

// `p` (take frame, metres) in the frame whose origin is `o` and heading `h` (x right, y
// forward), divided by `scale`.
NormalisedPose in_frame(const stance::GroundPose& p, const stance::GroundPose& o, double h,
                        double scale) {
  const double dx = p.x_m - o.x_m;
  const double dy = p.y_m - o.y_m;
  return {(std::cos(h) * dx + std::sin(h) * dy) / scale,
          (-std::sin(h) * dx + std::cos(h) * dy) / scale, wrap_pi(p.heading_rad - h)};
}

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

const char* to_string(MoveKind k) {
  switch (k) {
    case MoveKind::kForward:
      return "forward";
    case MoveKind::kSide:
      return "side";
    case MoveKind::kBack:
      return "back";
    case MoveKind::kPivot:
      return "pivot";
  }
  return "?";
}

std::optional<EpisodeSample> make_sample(const TakeRecord& record, const SampleSettings& settings,
                                         std::string& why) {
  const stance::Take& t = record.take;
  // The episode block's own verdict, except its reach: the fit applies its own --max-reach.
  if (record.episode.present && !record.episode.in_range &&
      record.episode.out_of_range_reason.rfind("out of range:", 0) != 0) {
    why = record.episode.out_of_range_reason;
    return std::nullopt;
  }
  if (!t.starts_at_rest || !t.ends_at_rest || !t.starting_foot) {
    why = std::string("not rest to rest: ") + (!t.starts_at_rest
                                                   ? "does not start with both feet in stance"
                                                   : "does not end with both feet in stance");
    return std::nullopt;
  }
  std::vector<const stance::Stance*> left;
  std::vector<const stance::Stance*> right;
  for (const stance::Stance& s : t.stances) {
    (s.foot == stance::Foot::kLeft ? left : right).push_back(&s);
  }
  auto by_start = [](const stance::Stance* a, const stance::Stance* b) {
    return a->start_s < b->start_s;
  };
  std::sort(left.begin(), left.end(), by_start);
  std::sort(right.begin(), right.end(), by_start);
  if (left.empty() || right.empty() || left.size() + right.size() < 3) {
    why = "too few stances: " + std::to_string(left.size()) + " left, " +
          std::to_string(right.size()) + " right (no foot moved)";
    return std::nullopt;
  }
  const double dist = std::hypot(t.dx_bh, t.dy_bh);
  if (settings.max_reach_bh > 0.0 && dist > settings.max_reach_bh) {
    why = "out of range: target " +
          fmt("%.3f bh is beyond --max-reach %.2f bh", dist, settings.max_reach_bh);
    return std::nullopt;
  }
  const double bh = t.body_height_m;
  EpisodeSample e;
  e.take = t.name;
  e.dx_bh = t.dx_bh;
  e.dy_bh = t.dy_bh;
  e.gamma_deg = t.gamma_deg;
  e.starting_foot = *t.starting_foot == stance::Foot::kLeft ? 0 : 1;
  e.strategy = static_cast<int>(t.strategy);

  // The moves: per foot, consecutive stances.
  struct Raw {
    const stance::Stance* from;
    const stance::Stance* to;
  };
  std::vector<Raw> raw;
  for (const auto* foot : {&left, &right}) {
    for (std::size_t i = 0; i + 1 < foot->size(); ++i) raw.push_back({(*foot)[i], (*foot)[i + 1]});
  }
  std::sort(raw.begin(), raw.end(), [](const Raw& a, const Raw& b) {
    return a.from->end_s != b.from->end_s ? a.from->end_s < b.from->end_s
                                          : a.from->foot < b.from->foot;
  });
  if (static_cast<int>(raw.size()) != t.step_count) {
    why = "inconsistent stances: " + std::to_string(raw.size()) + " foot moves but step_count " +
          std::to_string(t.step_count);
    return std::nullopt;
  }
  if (static_cast<int>(raw.size()) > settings.max_step_count) {
    why = "too many moves: " + std::to_string(raw.size()) + " (the model holds at most " +
          std::to_string(settings.max_step_count) + ")";
    return std::nullopt;
  }
  e.step_count = static_cast<int>(raw.size());

  const stance::GroundPose origin = t.initial_pelvis;
  const double h0 = origin.heading_rad;
  e.rest_left = in_frame(left.front()->pose, origin, h0, bh);
  e.rest_right = in_frame(right.front()->pose, origin, h0, bh);
  e.rest_foot_gap_bh = std::hypot(left.front()->pose.x_m - right.front()->pose.x_m,
                                  left.front()->pose.y_m - right.front()->pose.y_m) /
                       bh;

  // Each foot's current stance, for the frame before each lift and the midpoint path.
  std::array<stance::GroundPose, 2> current = {left.front()->pose, right.front()->pose};
  auto midpoint = [&] {
    return std::array<double, 2>{0.5 * (current[0].x_m + current[1].x_m),
                                 0.5 * (current[0].y_m + current[1].y_m)};
  };
  std::array<double, 2> mid = midpoint();
  const std::array<double, 2> mid0 = mid;
  double heading = mean_heading(current[0].heading_rad, current[1].heading_rad);
  double rotation_abs = 0.0;
  double rotation_net = 0.0;
  double path = 0.0;
  double displacement_sum = 0.0;
  double turn_sum = 0.0;
  for (const Raw& r : raw) {
    FootMove m;
    m.foot = r.from->foot;
    m.lift_s = r.from->end_s;
    m.land_s = r.to->start_s;
    m.to = in_frame(r.to->pose, origin, h0, bh);
    const int self = m.foot == stance::Foot::kLeft ? 0 : 1;
    // The frame of the feet before the lift.
    const stance::GroundPose& a = current[self];
    const stance::GroundPose& o = current[1 - self];
    const double hm = mean_heading(a.heading_rad, o.heading_rad);
    const double ddx = r.to->pose.x_m - r.from->pose.x_m;
    const double ddy = r.to->pose.y_m - r.from->pose.y_m;
    const double across = (std::cos(hm) * ddx + std::sin(hm) * ddy) / bh;
    const double along = (-std::sin(hm) * ddx + std::cos(hm) * ddy) / bh;
    m.length_bh = along;
    m.width_bh = self == 0 ? -across : across;
    m.heading_change_deg = wrap_pi(r.to->pose.heading_rad - r.from->pose.heading_rad) * kRadToDeg;
    m.displacement_bh = std::hypot(along, across);
    if (m.displacement_bh < settings.pivot_max_bh) {
      m.kind = MoveKind::kPivot;
    } else if (along >= std::fabs(across)) {
      m.kind = MoveKind::kForward;
    } else if (-along >= std::fabs(across)) {
      m.kind = MoveKind::kBack;
    } else {
      m.kind = MoveKind::kSide;
    }
    e.moves.push_back(m);
    current[self] = r.to->pose;
    const std::array<double, 2> next = midpoint();
    path += std::hypot(next[0] - mid[0], next[1] - mid[1]) / bh;
    mid = next;
    const double h = mean_heading(current[0].heading_rad, current[1].heading_rad);
    const double dh = wrap_pi(h - heading);
    rotation_abs += std::fabs(dh);
    rotation_net += dh;
    heading = h;
    displacement_sum += m.displacement_bh;
    turn_sum += std::fabs(m.heading_change_deg);
  }
  const double n = static_cast<double>(e.moves.size());
  e.features[0] = (rotation_abs - std::fabs(rotation_net)) * kRadToDeg;
  e.features[1] = std::max(0.0, path - std::hypot(mid[0] - mid0[0], mid[1] - mid0[1]) / bh);
  e.features[2] = turn_sum / n;
  e.features[3] = displacement_sum / n;
  e.features[4] = displacement_sum > 0.0 ? e.moves.front().displacement_bh / displacement_sum : 0.0;

  for (std::size_t i = 0; i + 1 < e.moves.size(); ++i) {
    if (e.moves[i].foot != e.moves[i + 1].foot) {
      e.double_support_s.push_back(std::max(0.0, e.moves[i + 1].lift_s - e.moves[i].land_s));
    }
  }
  if (record.episode.present) {
    e.first_lift_s = std::max(0.0, e.moves.front().lift_s - record.episode.motion_start_s);
    double last_land = e.moves.front().land_s;
    for (const FootMove& m : e.moves) last_land = std::max(last_land, m.land_s);
    e.settle_s = std::max(0.0, record.episode.motion_end_s - last_land);
  }
  return e;
}

}  // namespace holostep::model
