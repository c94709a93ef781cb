#include "analysis/stance/body_markers.h"

#include <cmath>
#include <cstdio>

#include "analysis/stance/gap_fill.h"

namespace holostep::stance {
namespace {

std::string describe(const std::string& label, const FilledGap& g, double rate_hz) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: filled frames %zu-%zu (%.3f s) with %s", label.c_str(),
                g.run.start, g.run.start + g.run.length - 1,
                static_cast<double>(g.run.length) / rate_hz,
                g.method == FillMethod::kSpline ? "a cubic spline" : "the nearest valid value");
  return buf;
}

bool fill_track(const io::Capture& capture, int index, std::size_t max_gap, MarkerTrack& out,
                std::vector<std::string>& warnings, std::string& error) {
  const io::Trajectory& t = capture.markers[static_cast<std::size_t>(index)];
  const std::size_t n = capture.frames;
  out.label = t.label;
  // The float -> double copy, then one pass for the origin test and a missing sample; only a
  // track with missing samples goes through the fill.
  // Some systems (the seed's Phasespace captures) write an occluded marker as exactly (0, 0, 0)
  // with a valid residual; a real marker never sits exactly on the lab origin, so it is missing.
  out.xyz.assign(t.xyz.begin(), t.xyz.begin() + static_cast<std::ptrdiff_t>(3 * n));
  double* p = out.xyz.data();
  const double nan = std::nan("");
  std::size_t origin_frames = 0;
  bool any_missing = false;
  for (std::size_t f = 0; f < 3 * n; f += 3) {
    const bool origin = p[f] == 0.0 && p[f + 1] == 0.0 && p[f + 2] == 0.0;
    any_missing |= std::isnan(p[f]);
    if (origin) {
      p[f] = p[f + 1] = p[f + 2] = nan;
      ++origin_frames;
    }
  }
  if (origin_frames > 0) {
    warnings.push_back(t.label + ": " + std::to_string(origin_frames) +
                       " frames at exactly (0, 0, 0) taken as missing");
  }
  any_missing = any_missing || origin_frames > 0;
  if (!any_missing) return true;
  std::vector<double> coord(n);
  for (int k = 0; k < 3; ++k) {
    // Missing and origin samples are NaN in out.xyz already.
    for (std::size_t f = 0; f < n; ++f) coord[f] = out.xyz[3 * f + static_cast<std::size_t>(k)];
    auto filled = gap_fill(coord, max_gap);
    if (!filled.ok()) {
      error = "marker " + t.label + ": " + filled.error().reason;
      return false;
    }
    const std::vector<double>& values = filled.value().values;
    if (k == 0) {
      for (const FilledGap& g : filled.value().filled) {
        warnings.push_back(describe(t.label, g, capture.rate_hz));
      }
      for (const SampleRun& r : filled.value().unfilled) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "%s: gap of frames %zu-%zu is longer than the fill limit; "
                      "marker unusable there",
                      t.label.c_str(), r.start, r.start + r.length - 1);
        warnings.push_back(buf);
      }
    }
    for (std::size_t f = 0; f < n; ++f) out.xyz[3 * f + static_cast<std::size_t>(k)] = values[f];
  }
  return true;
}

bool fill_segment(const io::Capture& capture, const std::vector<int>& indices, int back,
                  std::size_t max_gap, Segment& out, std::vector<std::string>& warnings,
                  std::string& error) {
  out.markers.clear();
  out.back = -1;
  for (int index : indices) {
    if (index == back) out.back = static_cast<int>(out.markers.size());
    MarkerTrack track;
    if (!fill_track(capture, index, max_gap, track, warnings, error)) return false;
    out.markers.push_back(std::move(track));
  }
  return true;
}

std::size_t usable_count(const Segment& seg, std::size_t f) {
  std::size_t n = 0;
  for (const MarkerTrack& m : seg.markers) n += m.usable(f) ? 1 : 0;
  return n;
}

void crop(Segment& seg, std::size_t first, std::size_t last) {
  for (MarkerTrack& m : seg.markers) {
    m.xyz = std::vector<double>(m.xyz.begin() + static_cast<std::ptrdiff_t>(3 * first),
                                m.xyz.begin() + static_cast<std::ptrdiff_t>(3 * (last + 1)));
  }
}

}  // namespace

bool longest_tracked_range(const BodyMarkers& body, std::size_t& first, std::size_t& last) {
  std::size_t best_len = 0;
  std::size_t run_start = 0;
  for (std::size_t f = 0; f <= body.frames; ++f) {
    const bool ok =
        f < body.frames && usable_count(body.left, f) >= 2 && usable_count(body.right, f) >= 2;
    if (ok) continue;
    if (f - run_start > best_len) {
      best_len = f - run_start;
      first = run_start;
      last = f - 1;
    }
    run_start = f + 1;
  }
  return best_len > 0;
}

void crop(BodyMarkers& body, std::size_t first, std::size_t last) {
  for (Segment* s : {&body.left, &body.right, &body.pelvis, &body.head}) crop(*s, first, last);
  body.frames = last - first + 1;
}

bool build_body_markers(const io::Capture& capture, const io::MarkerMatch& match,
                        std::size_t max_gap_samples, BodyMarkers& out,
                        std::vector<std::string>& warnings, std::string& error) {
  out.frames = capture.frames;
  out.rate_hz = capture.rate_hz;
  out.axes = ground_axes(capture.up);
  out.from_skeleton = capture.skeleton.has_value();
  return fill_segment(capture, match.left_foot, match.left_back, max_gap_samples, out.left,
                      warnings, error) &&
         fill_segment(capture, match.right_foot, match.right_back, max_gap_samples, out.right,
                      warnings, error) &&
         fill_segment(capture, match.pelvis, -1, max_gap_samples, out.pelvis, warnings, error) &&
         fill_segment(capture, match.head, -1, max_gap_samples, out.head, warnings, error);
}

}  // namespace holostep::stance
