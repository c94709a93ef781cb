#include "analysis/model/synthetic_episodes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace holostep::model {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

double synthetic_p_left(double dx_bh, double gamma_deg, double left_bias) {
  return 1.0 /
         (1.0 + std::exp(-(left_bias - 15.0 * dx_bh + 1.2 * std::sin(gamma_deg * kPi / 180.0))));
}

std::vector<stance::Take> synthetic_episodes(const SyntheticEpisodeSettings& s) {
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<stance::Take> out;
  out.reserve(s.count);
  const double bh = s.body_height_m;
  for (int i = 0; i < s.count; ++i) {
    stance::Take t;
    char name[64];
    std::snprintf(name, sizeof name, "%s%05d", s.name_prefix.c_str(), i);
    t.name = name;
    t.source_path = std::string("synthetic:") + name;
    t.rate_hz = 120.0;
    t.body_height_m = bh;
    t.body_height_source = "synthetic";
    t.preset = "synthetic";
    t.starts_at_rest = true;
    t.ends_at_rest = true;
    // Target: uniform in the disk of reach, gamma around one of the eight bins.
    const double r = s.max_reach_bh * std::sqrt(unit(rng)) * 0.98;
    const double a = 2.0 * kPi * unit(rng);
    const double dx = r * std::cos(a);
    const double dy = r * std::sin(a);
    double g = 45.0 * std::floor(unit(rng) * 8.0) - 180.0 + 45.0 + 8.0 * noise(rng);
    g = std::fmod(g + 540.0, 360.0) - 180.0;
    if (g <= -180.0) g += 360.0;
    const bool left_first = unit(rng) < synthetic_p_left(dx, g, s.left_bias);
    const double gr = g * kPi / 180.0;
    const int moves = std::clamp(
        static_cast<int>(
            std::lround(2.0 + 4.0 * r + 1.5 * std::fabs(std::sin(0.5 * gr)) + 0.35 * noise(rng))) +
            s.extra_moves,
        2, 12);
    // Feet at rest 0.08 bh either side of the pelvis; goal feet around the target's pose.
    const double half = 0.08 * bh;
    stance::GroundPose l0{-half, 0.0, 0.0};
    stance::GroundPose r0{half, 0.0, 0.0};
    const double gx = dx * bh;
    const double gy = dy * bh;
    const stance::GroundPose l1{gx - half * std::cos(gr), gy - half * std::sin(gr), gr};
    const stance::GroundPose r1{gx + half * std::cos(gr), gy + half * std::sin(gr), gr};
    std::array<std::vector<stance::Stance>, 2> feet;
    auto open = [&](int foot, double start, const stance::GroundPose& p) {
      stance::Stance st;
      st.foot = foot == 0 ? stance::Foot::kLeft : stance::Foot::kRight;
      st.start_s = start;
      st.pose = p;
      feet[foot].push_back(st);
    };
    open(0, 0.0, l0);
    open(1, 0.0, r0);
    int foot = left_first ? 0 : 1;
    double tlift = 0.8 + 0.1 * unit(rng);
    for (int m = 0; m < moves; ++m) {
      // Moves per foot: the foot walks a share of the way to its goal each time it moves.
      int done = 0;
      for (int k = 0; k <= m; ++k) done += ((left_first ? 0 : 1) + k) % 2 == foot ? 1 : 0;
      int total = 0;
      for (int k = 0; k < moves; ++k) total += ((left_first ? 0 : 1) + k) % 2 == foot ? 1 : 0;
      const double w = static_cast<double>(done) / std::max(1, total);
      const stance::GroundPose& from = foot == 0 ? l0 : r0;
      const stance::GroundPose& to = foot == 0 ? l1 : r1;
      const stance::GroundPose p{from.x_m + w * (to.x_m - from.x_m) + 0.01 * noise(rng),
                                 from.y_m + w * (to.y_m - from.y_m) + 0.01 * noise(rng),
                                 from.heading_rad + w * (to.heading_rad - from.heading_rad)};
      feet[foot].back().end_s = tlift;
      const double swing = 0.40 + 0.05 * noise(rng);
      open(foot, tlift + std::max(0.2, swing), p);
      tlift += 0.55 + 0.05 * unit(rng);
      foot = 1 - foot;
    }
    const double end = tlift + 0.6;
    feet[0].back().end_s = end;
    feet[1].back().end_s = end;
    for (auto& f : feet) {
      for (stance::Stance& st : f) {
        st.start_frame = static_cast<std::size_t>(std::lround(st.start_s * t.rate_hz));
        st.end_frame = static_cast<std::size_t>(std::lround(st.end_s * t.rate_hz));
        st.contact_start_s = st.start_s;
        st.contact_end_s = st.end_s;
        t.stances.push_back(st);
      }
    }
    std::sort(t.stances.begin(), t.stances.end(),
              [](const stance::Stance& x, const stance::Stance& y) {
                return x.start_s != y.start_s ? x.start_s < y.start_s : x.foot < y.foot;
              });
    t.frames = static_cast<std::size_t>(std::lround(end * t.rate_hz)) + 1;
    t.analysed_last_frame = t.frames - 1;
    t.starting_foot = left_first ? stance::Foot::kLeft : stance::Foot::kRight;
    t.step_count = moves;
    t.final_pelvis = {gx, gy, gr};
    t.dx_m = gx;
    t.dy_m = gy;
    t.dx_bh = dx;
    t.dy_bh = dy;
    t.gamma_deg = g;
    t.strategy = r < 0.1                             ? stance::Strategy::kOther
                 : unit(rng) < s.line_of_sight_share ? stance::Strategy::kLineOfSight
                                                     : stance::Strategy::kShortestPath;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace holostep::model
