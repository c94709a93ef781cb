#include "analysis/io/c3d_events.h"

#include <algorithm>
#include <cmath>

namespace holostep::io::c3d {
namespace {

// Files list events grouped by context or in edit order; callers want them on the time line.
std::vector<Event> sorted_by_time(std::vector<Event> events) {
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.time_s < b.time_s; });
  return events;
}

}  // namespace

std::vector<Event> read_c3d_events(const Parameters& params, const Header& header,
                                   const DataLayout& L, std::vector<std::string>& warnings) {
  std::vector<Event> events;
  const double t0 = static_cast<double>(L.first_frame - 1) / L.rate;
  if (params.has_group("EVENT")) {
    const auto times = params.numbers("EVENT", "TIMES");
    const auto labels = params.string_series("EVENT", "LABELS");
    const auto contexts = params.string_series("EVENT", "CONTEXTS");
    const auto used_param = params.number("EVENT", "USED");
    std::size_t used = times.size() / 2;
    if (used_param) {
      used =
          *used_param > 0 && std::isfinite(*used_param) ? static_cast<std::size_t>(*used_param) : 0;
    }
    if (used > times.size() / 2) {
      warnings.push_back("EVENT:USED is " + std::to_string(used) + " but EVENT:TIMES holds " +
                         std::to_string(times.size() / 2) + " times; reading those");
      used = times.size() / 2;
    }
    for (std::size_t i = 0; i < used; ++i) {
      const double t = 60.0 * times[2 * i] + times[2 * i + 1];
      if (!std::isfinite(t)) {
        warnings.push_back("EVENT " + std::to_string(i + 1) + " has a non-finite time; skipped");
        continue;
      }
      Event e;
      e.label = i < labels.size() ? labels[i] : "";
      e.context = i < contexts.size() ? contexts[i] : "";
      e.time_s = t - t0;
      events.push_back(std::move(e));
    }
    // A group that claims events but holds no times (sample18: EVENT:USED 6, no TIMES) says
    // nothing; the header's table, when there is one, still does.
    const bool claims_without_times = used_param && *used_param > 0 && times.empty();
    if (!claims_without_times || header.events.empty()) {
      if (used > 0 || used_param) return sorted_by_time(std::move(events));
    } else {
      warnings.push_back("EVENT group holds no TIMES; read the " +
                         std::to_string(header.events.size()) + " events of the header");
    }
  }
  // The header table: times in seconds on the same clock as EVENT:TIMES.
  for (const auto& h : header.events) {
    if (!std::isfinite(h.time_s)) continue;
    Event e;
    e.label = h.label;
    e.time_s = static_cast<double>(h.time_s) - t0;
    events.push_back(std::move(e));
  }
  return sorted_by_time(std::move(events));
}

}  // namespace holostep::io::c3d
