#include "analysis/model/episodes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace holostep::model {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap_deg(double d) {
  d = std::fmod(d + 180.0, 360.0);
  if (d <= 0.0) d += 360.0;
  return d - 180.0;
}

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

stance::GroundPose mean_pose(const stance::PelvisPath& p, const RestInterval& r) {
  stance::GroundPose g;
  const double n = static_cast<double>(r.last - r.first + 1);
  for (std::size_t f = r.first; f <= r.last; ++f) {
    g.x_m += p.x[f] / n;
    g.y_m += p.y[f] / n;
    g.heading_rad += p.heading[f] / n;
  }
  return g;
}

}  // namespace

SessionSplit split_session(const stance::Take& take, const stance::PelvisPath& path,
                           const EpisodeSettings& settings) {
  SessionSplit out;
  const std::size_t n = path.x.size();
  if (n == 0 || take.rate_hz <= 0.0) {
    out.not_rest_to_rest.push_back("not rest to rest: no analysed frames");
    return out;
  }
  const double rate = take.rate_hz;
  const double bh = take.body_height_m;
  const std::size_t offset = take.analysed_first_frame;
  // Which foot is in stance at each analysed frame.
  std::vector<unsigned char> stance_mask(n, 0);
  for (const stance::Stance& s : take.stances) {
    if (s.end_frame < offset) continue;
    const std::size_t a = s.start_frame < offset ? 0 : s.start_frame - offset;
    const std::size_t b = std::min(n - 1, s.end_frame - offset);
    const unsigned char bit = s.foot == stance::Foot::kLeft ? 1 : 2;
    for (std::size_t f = a; f <= b; ++f) stance_mask[f] |= bit;
  }
  // Pelvis speed and turn rate over a centred window.
  const std::size_t w = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(0.5 * settings.speed_window_s * rate)));
  std::vector<unsigned char> still(n, 0);
  for (std::size_t f = 0; f < n; ++f) {
    const std::size_t a = f >= w ? f - w : 0;
    const std::size_t b = std::min(n - 1, f + w);
    if (b == a) continue;
    const double dt = static_cast<double>(b - a) / rate;
    const double v = std::hypot(path.x[b] - path.x[a], path.y[b] - path.y[a]) / dt / bh;
    const double turn = std::fabs(path.heading[b] - path.heading[a]) / dt * 180.0 / kPi;
    still[f] = stance_mask[f] != 3                                                       ? 0
               : v < settings.rest_speed_bh_per_s && turn < settings.rest_turn_deg_per_s ? 2
               : v < settings.edge_factor * settings.rest_speed_bh_per_s &&
                       turn < settings.edge_factor * settings.rest_turn_deg_per_s
                   ? 1
                   : 0;
  }
  // Runs of stillness long enough to be rests: inside the take, still (2) for rest_min_s; at
  // its start or end, nearly still (1 or 2) for rest_edge_min_s (the body may still be settling
  // when a recording stops, or already be shifting its weight when it starts).
  std::vector<RestInterval> runs;
  for (std::size_t f = 0; f < n;) {
    if (still[f] != 2) {
      ++f;
      continue;
    }
    std::size_t e = f;
    while (e + 1 < n && still[e + 1] == 2) ++e;
    runs.push_back({f, e});
    f = e + 1;
  }
  std::size_t lead = 0;
  while (lead < n && still[lead] != 0) ++lead;
  std::size_t trail = n;
  while (trail > 0 && still[trail - 1] != 0) --trail;
  std::vector<RestInterval> kept;
  const double edge_min = settings.rest_edge_min_s * rate;
  if (lead > 0 && static_cast<double>(lead) >= edge_min) kept.push_back({0, lead - 1});
  for (const RestInterval& r : runs) {
    if (r.last < lead || (trail < n && r.first >= trail)) continue;  // inside an edge rest
    if (static_cast<double>(r.last - r.first + 1) >= settings.rest_min_s * rate) kept.push_back(r);
  }
  if (trail < n && static_cast<double>(n - trail) >= edge_min &&
      (kept.empty() || kept.back().last < trail)) {
    kept.push_back({trail, n - 1});
  }
  runs = kept;
  // Rests with no foot lifted between them are one rest.
  for (const RestInterval& r : runs) {
    if (!out.rests.empty()) {
      RestInterval& prev = out.rests.back();
      bool lifted = false;
      for (std::size_t f = prev.last + 1; f < r.first && !lifted; ++f) lifted = stance_mask[f] != 3;
      if (!lifted) {
        prev.last = r.last;
        continue;
      }
    }
    out.rests.push_back(r);
  }
  if (out.rests.empty()) {
    out.not_rest_to_rest.push_back(
        "not rest to rest: no rest (both feet in stance and the pelvis still for " +
        fmt("%.2f s) in the take", settings.rest_min_s));
    return out;
  }
  auto lifted_in = [&](std::size_t a, std::size_t b) {
    for (std::size_t f = a; f <= b && f < n; ++f) {
      if (stance_mask[f] != 3) return true;
    }
    return false;
  };
  if (out.rests.front().first > 0 && lifted_in(0, out.rests.front().first - 1)) {
    out.not_rest_to_rest.push_back(
        fmt("not rest to rest: the take starts in motion (%.2f s before its first rest)",
            static_cast<double>(out.rests.front().first) / rate));
  }
  if (out.rests.back().last + 1 < n && lifted_in(out.rests.back().last + 1, n - 1)) {
    out.not_rest_to_rest.push_back(
        fmt("not rest to rest: the take ends in motion (%.2f s after its last rest)",
            static_cast<double>(n - 1 - out.rests.back().last) / rate));
  }
  const int count = static_cast<int>(out.rests.size()) - 1;
  for (int i = 0; i < count; ++i) {
    const RestInterval& ra = out.rests[i];
    const RestInterval& rb = out.rests[i + 1];
    const std::size_t first = ra.first + offset;
    const std::size_t last = rb.last + offset;
    TakeRecord rec;
    stance::Take& t = rec.take;
    t.source_path = take.source_path;
    t.name = take.name + ".ep" + std::to_string(i + 1);
    t.rate_hz = rate;
    t.frames = take.frames;
    t.preset = take.preset;
    t.body_height_m = bh;
    t.body_height_source = take.body_height_source;
    t.analysed_first_frame = first;
    t.analysed_last_frame = last;
    t.calibration_first = first;
    t.calibration_last = ra.last + offset;
    t.calibration_still = true;
    t.starts_at_rest = true;
    t.ends_at_rest = true;
    const double t0 = static_cast<double>(first) / rate;
    const double t1 = static_cast<double>(last) / rate;
    for (const stance::Stance& s : take.stances) {
      if (s.end_frame < first || s.start_frame > last) continue;
      stance::Stance c = s;
      if (c.start_frame < first) {
        c.start_frame = first;
        c.start_s = t0;
      }
      if (c.end_frame > last) {
        c.end_frame = last;
        c.end_s = t1;
      }
      c.contact_start_s = std::clamp(c.contact_start_s, t0, t1);
      c.contact_end_s = std::clamp(c.contact_end_s, t0, t1);
      c.pinned_start_s = std::clamp(c.pinned_start_s, t0, t1);
      c.pinned_end_s = std::clamp(c.pinned_end_s, t0, t1);
      t.stances.push_back(c);
    }
    for (const stance::TakeEvent& e : take.events) {
      if (e.time_s >= t0 && e.time_s <= t1) t.events.push_back(e);
    }
    const stance::Stance* first_left = nullptr;
    const stance::Stance* first_right = nullptr;
    for (const stance::Stance& s : t.stances) {
      const stance::Stance*& slot = s.foot == stance::Foot::kLeft ? first_left : first_right;
      if (slot == nullptr) slot = &s;
    }
    t.step_count = static_cast<int>(t.stances.size()) - 2;
    if (first_left != nullptr && first_right != nullptr) {
      t.starting_foot = first_left->end_frame <= first_right->end_frame ? stance::Foot::kLeft
                                                                        : stance::Foot::kRight;
    }
    t.initial_pelvis = mean_pose(path, ra);
    t.final_pelvis = mean_pose(path, rb);
    const double dx = t.final_pelvis.x_m - t.initial_pelvis.x_m;
    const double dy = t.final_pelvis.y_m - t.initial_pelvis.y_m;
    const double h0 = t.initial_pelvis.heading_rad;
    t.dx_m = std::cos(h0) * dx + std::sin(h0) * dy;
    t.dy_m = -std::sin(h0) * dx + std::cos(h0) * dy;
    t.dx_bh = t.dx_m / bh;
    t.dy_bh = t.dy_m / bh;
    t.gamma_deg = wrap_deg((t.final_pelvis.heading_rad - h0) * 180.0 / kPi);
    t.strategy = stance::classify_strategy(path, ra.last, rb.first, bh, settings.strategy,
                                           t.strategy_reason);
    t.warnings.push_back("episode " + std::to_string(i + 1) + " of " + std::to_string(count) +
                         " of " + take.name);
    EpisodeInfo& info = rec.episode;
    info.present = true;
    info.index = i + 1;
    info.count = count;
    info.session = take.name;
    // The movement starts where the pelvis leaves strict stillness (an edge rest may hold the
    // weight shift) and ends where it reaches it again (or where the recording stops).
    std::size_t start = ra.first;
    for (std::size_t f = ra.first; f <= ra.last; ++f) {
      if (still[f] == 2) start = f;
    }
    std::size_t end = rb.last;
    for (std::size_t f = rb.last + 1; f-- > rb.first;) {
      if (still[f] == 2) end = f;
    }
    info.motion_start_s = static_cast<double>(start + offset) / rate;
    info.motion_end_s = static_cast<double>(end + offset) / rate;
    const double dist = std::hypot(t.dx_bh, t.dy_bh);
    if (first_left == nullptr || first_right == nullptr || t.stances.size() < 3) {
      info.in_range = false;
      info.out_of_range_reason = "too few stances: " + std::to_string(t.stances.size());
    } else if (dist > settings.max_reach_bh) {
      info.in_range = false;
      info.out_of_range_reason =
          "out of range: target " +
          fmt("%.3f bh is beyond --max-reach %.2f bh", dist, settings.max_reach_bh);
    }
    out.episodes.push_back(std::move(rec));
  }
  if (out.episodes.size() == 1 && out.not_rest_to_rest.empty()) {
    // One episode: the take keeps its own analysis, with the split's motion times.
    out.single = true;
    TakeRecord rec;
    rec.take = take;
    rec.episode = out.episodes.front().episode;
    rec.episode.session = take.name;
    rec.episode.in_range = true;
    rec.episode.out_of_range_reason.clear();
    const double dist = std::hypot(take.dx_bh, take.dy_bh);
    if (!take.starts_at_rest || !take.ends_at_rest) {
      rec.episode.in_range = false;
      rec.episode.out_of_range_reason = std::string("not rest to rest: the take does not ") +
                                        (take.starts_at_rest ? "end" : "start") +
                                        " with both feet in stance";
    } else if (dist > settings.max_reach_bh) {
      rec.episode.in_range = false;
      rec.episode.out_of_range_reason =
          "out of range: target " +
          fmt("%.3f bh is beyond --max-reach %.2f bh", dist, settings.max_reach_bh);
    }
    out.episodes.front() = std::move(rec);
  }
  return out;
}

void add_episode_block(nlohmann::json& j, const EpisodeInfo& info) {
  j["episode"] = {{"index", info.index},
                  {"count", info.count},
                  {"session", info.session},
                  {"motion_start_s", info.motion_start_s},
                  {"motion_end_s", info.motion_end_s},
                  {"in_range", info.in_range},
                  {"out_of_range", info.in_range ? nlohmann::json(nullptr)
                                                 : nlohmann::json(info.out_of_range_reason)}};
}

}  // namespace holostep::model
