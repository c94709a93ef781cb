#include "analysis/synth/synthetic_take.h"

#include <cmath>
#include <limits>
#include <utility>

#include "analysis/synth/gaussian_noise.h"

namespace holostep::synth {
namespace {

constexpr double kMinRateHz = 1.0;
constexpr double kMaxRateHz = 10000.0;
constexpr double kMaxNoiseMm = 100.0;
constexpr double kMaxFloorM = 10.0;

io::ReadError option_error(const StepMotion& motion, std::string where, std::string reason) {
  return io::ReadError{"scenario '" + motion.script().name + "'", std::move(where),
                       std::move(reason)};
}

void add_foot_events(const StepMotion& motion, io::Capture& capture) {
  for (const ResolvedStep& st : motion.steps()) {
    const std::string side = st.foot == Foot::kLeft ? "Left" : "Right";
    capture.events.push_back({"Foot Off", side, st.start_s});
    capture.events.push_back({"Foot Strike", side, st.end_s});
  }
}

}  // namespace

io::Result<SyntheticTake> generate_take(const StepScript& script, const TakeOptions& options) {
  io::Result<StepMotion> motion = StepMotion::resolve(script);
  if (!motion) return motion.error();
  return generate_take(*motion, options);
}

io::Result<SyntheticTake> generate_take(const StepMotion& motion, const TakeOptions& options) {
  if (!(options.rate_hz >= kMinRateHz && options.rate_hz <= kMaxRateHz)) {
    return option_error(
        motion, "option rate_hz",
        "rate must be within [1, 10000] Hz, got " + std::to_string(options.rate_hz));
  }
  if (!(options.noise_mm >= 0.0 && options.noise_mm <= kMaxNoiseMm)) {
    return option_error(
        motion, "option noise_mm",
        "noise must be within [0, 100] mm, got " + std::to_string(options.noise_mm));
  }
  if (!(std::fabs(options.floor_m) <= kMaxFloorM)) {
    return option_error(
        motion, "option floor_m",
        "the floor must lie within 10 m of the lab origin, got " + std::to_string(options.floor_m));
  }
  const std::vector<std::string> labels = marker_labels(options.layout);
  std::vector<std::size_t> gap_marker;
  for (std::size_t g = 0; g < options.gaps.size(); ++g) {
    const OcclusionGap& gap = options.gaps[g];
    const std::string where = "gap " + std::to_string(g + 1);
    std::size_t index = labels.size();
    for (std::size_t m = 0; m < labels.size(); ++m) {
      if (labels[m] == gap.marker) index = m;
    }
    if (index == labels.size()) {
      return option_error(motion, where,
                          "no marker '" + gap.marker + "' in layout " + to_string(options.layout));
    }
    if (!std::isfinite(gap.start_s) || !(gap.duration_s > 0.0) || !std::isfinite(gap.duration_s)) {
      return option_error(motion, where, "needs a finite start and a duration > 0 s");
    }
    gap_marker.push_back(index);
  }

  const double body_height = motion.script().body_height_m;
  SyntheticTake take;
  take.truth = make_truth(motion, options.rate_hz, head_top_m(options.layout, body_height));
  const std::size_t frames = take.truth.frames;

  io::Capture& c = take.capture;
  c.source_path = "synthetic:" + motion.script().name;
  c.format = "synthetic";
  c.rate_hz = options.rate_hz;
  c.frames = frames;
  c.first_frame = 1;
  c.up = options.up;
  c.source_units = "m";
  c.markers.resize(labels.size());
  for (std::size_t m = 0; m < labels.size(); ++m) {
    c.markers[m].label = labels[m];
    c.markers[m].xyz.resize(3 * frames);
  }

  // Noise is drawn for every sample in a fixed order (frame, marker, axis), gaps or not, so a gap
  // never shifts the noise of the samples after it.
  GaussianNoise noise(options.seed);
  const double sigma_m = options.noise_mm / 1000.0;
  std::vector<Vec3> pos;
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / options.rate_hz;
    place_markers(options.layout, motion.at(t), body_height, pos);
    for (std::size_t m = 0; m < labels.size(); ++m) {
      // Ground frame (x, y on the floor, z up) -> the lab's: the floor at floor_m; Y up is
      // (x, z, -y), right-handed.
      const double up = pos[m].z + options.floor_m;
      double v[3] = {pos[m].x, pos[m].y, up};
      if (options.up == io::UpAxis::kY) {
        v[1] = up;
        v[2] = -pos[m].y;
      } else if (options.up == io::UpAxis::kX) {
        v[0] = up;
        v[1] = pos[m].x;
        v[2] = pos[m].y;
      }
      if (sigma_m > 0.0) {
        for (double& k : v) k += sigma_m * noise.next();
      }
      float* out = &c.markers[m].xyz[3 * f];
      for (int k = 0; k < 3; ++k) out[k] = static_cast<float>(v[k]);
    }
  }

  constexpr float kMissing = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t g = 0; g < options.gaps.size(); ++g) {
    const OcclusionGap& gap = options.gaps[g];
    const double end = gap.start_s + gap.duration_s;
    std::vector<float>& xyz = c.markers[gap_marker[g]].xyz;
    for (std::size_t f = 0; f < frames; ++f) {
      const double t = static_cast<double>(f) / options.rate_hz;
      if (t >= gap.start_s && t < end) {
        xyz[3 * f] = xyz[3 * f + 1] = xyz[3 * f + 2] = kMissing;
      }
    }
  }
  if (options.foot_events) add_foot_events(motion, c);
  return take;
}

}  // namespace holostep::synth
