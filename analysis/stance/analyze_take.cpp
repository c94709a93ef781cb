#include "analysis/stance/analyze_take.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

#include "analysis/io/marker_set.h"
#include "analysis/stance/belt_compensation.h"
#include "analysis/stance/body_height.h"
#include "analysis/stance/body_markers.h"
#include "analysis/stance/butterworth.h"
#include "analysis/stance/calibration_pose.h"
#include "analysis/stance/contacts.h"
#include "analysis/stance/criterion.h"
#include "analysis/stance/filtfilt.h"
#include "analysis/stance/gap_fill.h"
#include "analysis/stance/micro_step_filter.h"
#include "analysis/stance/pinned_interval.h"
#include "analysis/stance/registration.h"
#include "analysis/stance/skeleton_body_height.h"
#include "analysis/stance/skeleton_registration.h"
#include "analysis/stance/stance_automaton.h"
#include "analysis/stance/strategy.h"
#include "analysis/stance/take_frame.h"
#include "analysis/stance/treadmill.h"

namespace holostep::stance {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Frames x foot markers from which a take's halves go to the helper thread.
constexpr std::size_t kHelperMinWork = 8000;

io::ReadError fail(const io::Capture& c, const std::string& reason) {
  return io::ReadError{c.source_path, "", reason};
}

// The nine pose signals of both feet and the pelvis, filtered together (interleaved).
bool filter_tracks(const TransferFunction& tf, RegisteredBody& reg, std::string& error) {
  const std::span<double> signals[] = {reg.left.a,   reg.left.b,   reg.left.heading,
                                       reg.right.a,  reg.right.b,  reg.right.heading,
                                       reg.pelvis.a, reg.pelvis.b, reg.pelvis.heading};
  error = filtfilt_in_place(tf, signals);
  return error.empty();
}

// The pinned part of each (merged) stance, in seconds of the analysed range.
void set_pinned(const PoseTrack& pose, double rate_hz, double body_height_m,
                const StanceSettings& settings, std::vector<Stance>& stances) {
  std::vector<StanceInterval> intervals;
  intervals.reserve(stances.size());
  for (const Stance& s : stances) intervals.push_back({s.start_frame, s.end_frame});
  const FootTrack track{pose.a, pose.b, pose.heading};
  const auto pinned = pinned_intervals(track, intervals, rate_hz, body_height_m, settings);
  for (std::size_t i = 0; i < stances.size(); ++i) {
    stances[i].pinned = pinned[i].found;
    stances[i].pinned_start_s = static_cast<double>(pinned[i].start_frame) / rate_hz;
    stances[i].pinned_end_s = static_cast<double>(pinned[i].end_frame) / rate_hz;
  }
}

// Mean lab pose of a foot over frames [s, e]: position mean, heading mean of the unwrapped track.
void mean_pose(const PoseTrack& t, std::size_t s, std::size_t e, double& a, double& b,
               double& yaw) {
  double sa = 0.0;
  double sb = 0.0;
  double sh = 0.0;
  for (std::size_t f = s; f <= e; ++f) {
    sa += t.a[f];
    sb += t.b[f];
    sh += t.heading[f];
  }
  const double n = static_cast<double>(e - s + 1);
  a = sa / n;
  b = sb / n;
  yaw = sh / n;
}

std::vector<Stance> foot_stances(Foot foot, const std::vector<StanceInterval>& intervals,
                                 const PoseTrack& track, const TakeFrame& frame, double rate_hz,
                                 double body_height_m, const StanceSettings& settings,
                                 std::vector<double>& yaw_unwrapped) {
  // Micro-step filter first (lab poses; distances and heading changes are frame-independent).
  std::vector<StancePose> poses;
  for (const StanceInterval& iv : intervals) {
    StancePose p;
    p.start_frame = iv.start_frame;
    p.end_frame = iv.end_frame;
    mean_pose(track, iv.start_frame, iv.end_frame, p.x_m, p.y_m, p.heading_rad);
    poses.push_back(p);
  }
  auto filtered = filter_micro_steps(poses, body_height_m, settings);
  std::vector<Stance> out;
  if (!filtered.ok()) return out;
  for (const MergedStance& m : filtered.value().stances) {
    Stance s;
    s.foot = foot;
    s.start_frame = m.start_frame;
    s.end_frame = m.end_frame;
    s.start_s = static_cast<double>(m.start_frame) / rate_hz;
    s.end_s = static_cast<double>(m.end_frame) / rate_hz;
    s.merged = m.merged_count;
    double a = 0.0;
    double b = 0.0;
    double yaw = 0.0;
    mean_pose(track, m.start_frame, m.end_frame, a, b, yaw);
    s.pose = frame.from_lab(a, b, yaw);
    yaw_unwrapped.push_back(yaw);
    out.push_back(s);
  }
  return out;
}

// The record may stop before a final stance is confirmed: a stance candidate that runs to the last
// frame was cut by the end of the recording, not refuted by a swing, so it is accepted once it
// has lasted the (shorter) swing confirmation.
void accept_trailing_stance(std::span<const double> c, double rate_hz,
                            const StanceSettings& settings, AutomatonResult& run) {
  const std::size_t n = c.size();
  if (n == 0 || run.states.back() == FootState::kStance) return;
  std::size_t k = 0;
  while (k < n && c[n - 1 - k] < settings.threshold_per480) ++k;
  if (k < duration_frames(settings.swing_confirm_s, rate_hz)) return;
  for (std::size_t f = n - k; f < n; ++f) run.states[f] = FootState::kStance;
  run.stances.push_back({n - k, n - 1});
}

}  // namespace

namespace {

// Speeds, heights and durations of the contact layer: positive and finite (a NaN or negative one
// would silently empty or fill every contact).
bool contact_settings_valid(const ContactSettings& c, std::string& why) {
  const std::pair<const char*, double> positive[] = {
      {"strike speed", c.strike_speed_mps},
      {"strike vertical speed", c.strike_vertical_mps},
      {"strike skim speed", c.strike_skim_speed_mps},
      {"off speed", c.off_speed_mps},
      {"contact height", c.low_height_m},
      {"off height", c.off_height_m},
      {"contact smoothing", c.smoothing_hz}};
  for (const auto& [name, v] : positive) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      why = std::string(name) + " must be positive (got " + std::to_string(v) + ")";
      return false;
    }
  }
  if (!(c.search_window_s >= 0.0) || !std::isfinite(c.search_window_s) ||
      !(c.virtual_heel_behind_m >= 0.0) || !std::isfinite(c.virtual_heel_behind_m)) {
    why = "contact search window and virtual heel offset must be >= 0";
    return false;
  }
  return true;
}

}  // namespace

bool AnalyzeTakeJob::Validate(std::string& why) const {
  const StanceSettings& s = settings.stance;
  if (capture == nullptr) {
    why = "no capture";
  } else if (!(capture->rate_hz > 0.0) || !std::isfinite(capture->rate_hz)) {
    why = "capture rate must be positive";
  } else if (capture->frames == 0) {
    why = "capture has no frames";
  } else if (!(s.cutoff_hz > 0.0) || s.cutoff_hz >= 0.5 * capture->rate_hz) {
    why = "cut-off " + std::to_string(s.cutoff_hz) + " Hz must lie in (0, " +
          std::to_string(0.5 * capture->rate_hz) + ") Hz for a " +
          std::to_string(capture->rate_hz) + " Hz capture";
  } else if (s.filter_order < 1 || s.filter_order > 8) {
    why = "filter order must be 1..8";
  } else if (!(s.threshold_per480 > 0.0) || !std::isfinite(s.threshold_per480)) {
    why = "threshold must be positive";
  } else if (!(s.stance_confirm_s > 0.0) || !(s.swing_confirm_s > 0.0)) {
    why = "confirmation durations must be positive";
  } else if (!(s.max_gap_s >= 0.0)) {
    why = "max gap must be >= 0";
  } else if (settings.body.body_height_m < 0.0 || settings.body.body_height_m > 3.0 ||
             std::isnan(settings.body.body_height_m)) {
    why = "body height must be in (0, 3] m";
  } else if (!contact_settings_valid(settings.contact, why)) {
    // why names the setting
  } else {
    return true;
  }
  return false;
}

io::Result<Take> AnalyzeTakeJob::Run() const {
  std::string why;
  if (!Validate(why)) {
    return io::ReadError{capture != nullptr ? capture->source_path : "", "", why};
  }
  const io::Capture& c = *capture;
  const double rate = c.rate_hz;
  Take take;
  take.source_path = c.source_path;
  take.name = std::filesystem::path(c.source_path).stem().string();
  take.rate_hz = rate;
  take.frames = c.frames;
  take.warnings = c.warnings;

  auto match = io::match_marker_set(c, markers);
  if (!match.ok()) return fail(c, match.error().message());
  take.preset = match->preset;
  take.warnings.insert(take.warnings.end(), match->warnings.begin(), match->warnings.end());

  BodyMarkers body;
  std::string error;
  if (!build_body_markers(c, *match, max_gap_samples(settings.stance, rate), body, take.warnings,
                          error)) {
    return fail(c, error);
  }
  // Work on the longest range where both feet are tracked; frames outside it are reported.
  std::size_t range_first = 0;
  std::size_t range_last = c.frames - 1;
  if (!longest_tracked_range(body, range_first, range_last) ||
      static_cast<double>(range_last - range_first + 1) / rate < settings.min_tracked_s) {
    std::size_t lost_first = 0;
    std::size_t lost_last = 0;
    if (!longest_tracked_range(body, lost_first, lost_last)) {
      return fail(c, "no frame has both feet tracked (each needs 2 usable markers)");
    }
    return fail(c, "both feet are tracked together for at most " +
                       std::to_string(static_cast<double>(lost_last - lost_first + 1) / rate) +
                       " s (frames " + std::to_string(lost_first) + "-" +
                       std::to_string(lost_last) + "); at least " +
                       std::to_string(settings.min_tracked_s) + " s are needed");
  }
  if (range_first > 0 || range_last + 1 < c.frames) {
    take.warnings.push_back("a foot is untracked outside frames " + std::to_string(range_first) +
                            "-" + std::to_string(range_last) +
                            ": the analysis covers only that range");
    crop(body, range_first, range_last);
  }
  take.analysed_first_frame = range_first;
  take.analysed_last_frame = range_last;
  // A treadmill trial is analysed in the belt's frame (belt_compensation.h).
  const LowFeet low = low_feet(body);
  compensate_treadmill(static_cast<double>(range_first) / rate, body, low, take.warnings);
  // `body` is final from here: the helper (if any) may read it. A short take stays on one thread:
  // handing work over costs 10-50 us, more than the helper saves below kHelperMinWork (measured
  // with analyze_bench: FunctionalWalk, PiG and walking2 ran slower with it, 171.c3d faster).
  const std::size_t work = body.frames * (body.left.markers.size() + body.right.markers.size());
  HelperThread* const worker = work >= kHelperMinWork ? helper : nullptr;

  CalibrationWindow cal;
  if (!find_calibration_window(body, settings.calibration, cal, take.warnings, error)) {
    return fail(c, error);
  }
  take.calibration_first = cal.first;
  take.calibration_last = cal.last;
  take.calibration_still = cal.still;

  // Skeletons (BVH): leg bones and joint vectors, not marker-cloud fits (skeleton_*.h say why).
  const BodyHeight height = c.skeleton
                                ? skeleton_body_height(body, *c.skeleton, settings.body)
                                : estimate_body_height(body, cal, take.preset, settings.body);
  if (height.metres <= 0.0) return fail(c, height.source);
  take.body_height_m = height.metres;
  take.body_height_source = height.source;

  // With a helper: the right foot's registration, then the contact smoothing, run there while
  // this thread registers the left foot and detects the stances. Declared before the tasks that
  // write them, so they outlive the tasks (each Deferred waits for its task when it goes).
  RegisteredBody reg;
  FootRegistration right_fit;
  PreparedContacts contact_points;
  if (c.skeleton) {
    if (!register_skeleton(body, *c.skeleton, cal, reg, error, &take.warnings)) {
      return fail(c, error);
    }
  }
  Deferred right_task(c.skeleton ? nullptr : worker, [&] {
    if (!c.skeleton) right_fit = register_foot_track(body, Foot::kRight, cal, reg.right);
  });
  Deferred contact_task(worker, [&] { contact_points = prepare_contacts(body, settings.contact); });
  if (!c.skeleton) {
    const FootRegistration left_fit = register_foot_track(body, Foot::kLeft, cal, reg.left);
    right_task.wait();
    if (first_foot_error(left_fit, right_fit, error)) return fail(c, error);
    register_pelvis(body, cal, reg, take.warnings);
  }

  const auto tf = butterworth(settings.stance.filter_order, settings.stance.cutoff_hz, rate);
  if (!tf.ok()) return fail(c, tf.error().reason);
  // Pinned parts are measured on the raw pose of noise-free skeleton joints. Marker noise
  // differentiated at 480 Hz would swamp the threshold, and the stance's 5 Hz low-pass spreads a
  // landing over ~30 ms, so marker takes use the contact layer's lighter smoothing (12 Hz).
  PoseTrack pin_left = reg.left;
  PoseTrack pin_right = reg.right;
  if (!c.skeleton) {
    const auto light =
        butterworth(settings.stance.filter_order, settings.contact.smoothing_hz, rate);
    if (light.ok() && settings.contact.smoothing_hz < 0.5 * rate) {
      const std::span<double> signals[] = {pin_left.a,  pin_left.b,  pin_left.heading,
                                           pin_right.a, pin_right.b, pin_right.heading};
      error = filtfilt_in_place(light.value(), signals);
      if (!error.empty()) return fail(c, error);
    }
  }
  if (!filter_tracks(tf.value(), reg, error)) return fail(c, error);
  // The feet's tracks are final: the treadmill check (it reads only them and `body`) runs on the
  // helper, after the contact smoothing, while this thread detects stances and contacts.
  TreadmillCheck belt;
  Deferred belt_task(worker, [&] { belt = check_treadmill(body, reg, rate, low); });

  const FootTrack left_track{reg.left.a, reg.left.b, reg.left.heading};
  const FootTrack right_track{reg.right.a, reg.right.b, reg.right.heading};
  auto criteria_result =
      compute_criteria(left_track, right_track, rate, take.body_height_m, settings.stance);
  if (!criteria_result.ok()) return fail(c, criteria_result.error().reason);
  const FootCriteria& crit = criteria_result.value();
  auto left_run = run_automaton(crit.c_left, rate, settings.stance);
  auto right_run = run_automaton(crit.c_right, rate, settings.stance);
  if (!left_run.ok()) return fail(c, left_run.error().reason);
  if (!right_run.ok()) return fail(c, right_run.error().reason);
  accept_trailing_stance(crit.c_left, rate, settings.stance, left_run.value());
  accept_trailing_stance(crit.c_right, rate, settings.stance, right_run.value());
  const AutomatonResult& left_states = left_run.value();
  const AutomatonResult& right_states = right_run.value();
  if (criteria != nullptr) {
    criteria->v_left = crit.v_left;
    criteria->v_right = crit.v_right;
    criteria->c_left = crit.c_left;
    criteria->c_right = crit.c_right;
    criteria->state_left = left_states.states;
    criteria->state_right = right_states.states;
  }

  const TakeFrame frame(reg);
  std::vector<double> yaw_l;
  std::vector<double> yaw_r;
  std::vector<Stance> left = foot_stances(Foot::kLeft, left_states.stances, reg.left, frame, rate,
                                          take.body_height_m, settings.stance, yaw_l);
  std::vector<Stance> right = foot_stances(Foot::kRight, right_states.stances, reg.right, frame,
                                           rate, take.body_height_m, settings.stance, yaw_r);
  if (left.empty() || right.empty()) {
    take.warnings.push_back(std::string("no stance detected for the ") +
                            (left.empty() ? "left" : "right") + " foot");
  }
  set_pinned(pin_left, rate, take.body_height_m, settings.stance, left);
  set_pinned(pin_right, rate, take.body_height_m, settings.stance, right);
  take.stances = left;
  take.stances.insert(take.stances.end(), right.begin(), right.end());
  std::sort(take.stances.begin(), take.stances.end(),
            [](const Stance& a, const Stance& b) { return a.start_frame < b.start_frame; });
  contact_task.wait();
  detect_contacts(body, settings.contact, std::move(contact_points), take.stances, take.events);

  const std::size_t last_frame = body.frames - 1;
  take.starts_at_rest = !left.empty() && !right.empty() && left.front().start_frame == 0 &&
                        right.front().start_frame == 0;
  take.ends_at_rest = !left.empty() && !right.empty() && left.back().end_frame == last_frame &&
                      right.back().end_frame == last_frame;
  take.step_count = static_cast<int>(take.stances.size()) - 2;
  if (take.starts_at_rest) {
    take.starting_foot =
        left.front().end_frame <= right.front().end_frame ? Foot::kLeft : Foot::kRight;
  } else {
    take.warnings.push_back(
        "take does not start at rest with both feet in stance: no starting foot");
  }
  if (!take.ends_at_rest) take.warnings.push_back("take does not end at rest with both feet down");

  // Initial and final pelvis poses: means over the initial rest (calibration) and over the final
  // common stance of both feet (or the last frame when the take does not end at rest).
  PoseTrack pelvis = reg.pelvis;
  double a = 0.0;
  double b = 0.0;
  double yaw0 = 0.0;
  double yaw1 = 0.0;
  mean_pose(pelvis, cal.first, cal.last, a, b, yaw0);
  take.initial_pelvis = frame.from_lab(a, b, yaw0);
  std::size_t final_first = last_frame;
  if (take.ends_at_rest) final_first = std::max(left.back().start_frame, right.back().start_frame);
  mean_pose(pelvis, final_first, last_frame, a, b, yaw1);
  take.final_pelvis = frame.from_lab(a, b, yaw1);
  {
    const double dx = take.final_pelvis.x_m - take.initial_pelvis.x_m;
    const double dy = take.final_pelvis.y_m - take.initial_pelvis.y_m;
    const double h0 = take.initial_pelvis.heading_rad;
    // Into the initial body frame (x right, y forward): rotate by -h0 (h0 counter-clockwise).
    take.dx_m = std::cos(h0) * dx + std::sin(h0) * dy;
    take.dy_m = -std::sin(h0) * dx + std::cos(h0) * dy;
    take.dx_bh = take.dx_m / take.body_height_m;
    take.dy_bh = take.dy_m / take.body_height_m;
    take.gamma_deg = wrap_deg_open_180((yaw1 - yaw0) * 180.0 / kPi);
  }

  PelvisPath path;
  path.x.resize(body.frames);
  path.y.resize(body.frames);
  path.heading.resize(body.frames);
  for (std::size_t f = 0; f < body.frames; ++f) {
    const GroundPose p = frame.from_lab(pelvis.a[f], pelvis.b[f], 0.0);
    path.x[f] = p.x_m;
    path.y[f] = p.y_m;
    path.heading[f] = pelvis.heading[f] - reg.front_yaw;
  }
  const std::size_t move_first = take.starts_at_rest ? cal.last : 0;
  take.strategy = classify_strategy(path, std::min(move_first, final_first), final_first,
                                    take.body_height_m, settings.strategy, take.strategy_reason);
  if (pelvis_path != nullptr) *pelvis_path = path;
  if (motion != nullptr) {
    *motion = sample_take_motion(body, reg, frame, static_cast<double>(range_first) / rate);
  }

  belt_task.wait();
  if (belt.suspected) take.warnings.push_back(belt.message);

  // Back from the analysed range to the file's frame numbering.
  const double offset_s = static_cast<double>(range_first) / rate;
  for (Stance& s : take.stances) {
    s.start_frame += range_first;
    s.end_frame += range_first;
    s.start_s += offset_s;
    s.end_s += offset_s;
    s.contact_start_s += offset_s;
    s.contact_end_s += offset_s;
    s.pinned_start_s += offset_s;
    s.pinned_end_s += offset_s;
  }
  for (TakeEvent& e : take.events) e.time_s += offset_s;
  take.calibration_first += range_first;
  take.calibration_last += range_first;
  return take;
}

}  // namespace holostep::stance
