#include "analysis/stance/gap_fill.h"

#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "analysis/stance/cubic_spline.h"

namespace holostep::stance {

namespace {

io::ReadError gap_error(std::string where, std::string reason) {
  return io::ReadError{"", std::move(where), std::move(reason)};
}

io::Result<GapFillResult> fill(std::span<const double> times, std::span<const double> values,
                               std::size_t max_gap) {
  const std::size_t n = values.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isinf(values[i])) {
      return gap_error("sample " + std::to_string(i), "value is infinite");
    }
  }
  GapFillResult out;
  out.values.assign(values.begin(), values.end());
  const std::vector<SampleRun> runs = missing_runs(values);
  if (n == 0) {
    return out;
  }
  if (runs.size() == 1 && runs[0].length == n) {
    return gap_error("", "all " + std::to_string(n) + " samples are missing");
  }
  auto is_leading = [](const SampleRun& r) { return r.start == 0; };
  auto is_trailing = [n](const SampleRun& r) { return r.start + r.length == n; };
  const std::size_t first_valid =
      runs.empty() || !is_leading(runs.front()) ? 0 : runs.front().length;
  const std::size_t last_valid =
      runs.empty() || !is_trailing(runs.back()) ? n - 1 : runs.back().start - 1;

  // The spline through all valid samples, built only if some interior gap needs it.
  std::optional<CubicSpline> spline;
  for (const SampleRun& r : runs) {
    if (is_leading(r) || is_trailing(r) || r.length > max_gap || spline) {
      continue;
    }
    std::vector<double> tv, yv;
    tv.reserve(n);
    yv.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isnan(values[i])) {
        continue;
      }
      tv.push_back(times.empty() ? static_cast<double>(i) : times[i]);
      yv.push_back(values[i]);
    }
    auto fitted = CubicSpline::fit(tv, yv);
    if (!fitted) {
      return fitted.error();
    }
    spline = std::move(*fitted);
  }

  for (const SampleRun& r : runs) {
    if (r.length > max_gap) {
      out.unfilled.push_back(r);
      continue;
    }
    const bool leading = is_leading(r);
    if (leading || is_trailing(r)) {
      const double held = values[leading ? first_valid : last_valid];
      for (std::size_t i = r.start; i < r.start + r.length; ++i) {
        out.values[i] = held;
      }
      out.filled.push_back({r, FillMethod::kHoldNearest});
      continue;
    }
    for (std::size_t i = r.start; i < r.start + r.length; ++i) {
      out.values[i] = (*spline)(times.empty() ? static_cast<double>(i) : times[i]);
    }
    out.filled.push_back({r, FillMethod::kSpline});
  }
  return out;
}

}  // namespace

std::vector<SampleRun> missing_runs(std::span<const double> values) {
  std::vector<SampleRun> runs;
  for (std::size_t i = 0; i < values.size();) {
    if (!std::isnan(values[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < values.size() && std::isnan(values[j])) {
      ++j;
    }
    runs.push_back({i, j - i});
    i = j;
  }
  return runs;
}

io::Result<GapFillResult> gap_fill(std::span<const double> values, std::size_t max_gap_samples) {
  return fill({}, values, max_gap_samples);
}

io::Result<GapFillResult> gap_fill(std::span<const double> times, std::span<const double> values,
                                   std::size_t max_gap_samples) {
  if (times.size() != values.size()) {
    return gap_error("", std::to_string(times.size()) + " time stamps for " +
                             std::to_string(values.size()) + " samples");
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i])) {
      return gap_error("sample " + std::to_string(i), "time stamp is not finite");
    }
    if (i > 0 && !(times[i] > times[i - 1])) {
      return gap_error("sample " + std::to_string(i), "time stamps must be strictly increasing");
    }
  }
  return fill(times, values, max_gap_samples);
}

std::size_t max_gap_samples(const StanceSettings& settings, double rate_hz) {
  const double samples = std::round(settings.max_gap_s * rate_hz);
  return samples > 0.0 ? static_cast<std::size_t>(samples) : 0;
}

}  // namespace holostep::stance
