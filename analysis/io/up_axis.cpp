#include "analysis/io/up_axis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace holostep::io {
namespace {

const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

int index_of(UpAxis up) { return up == UpAxis::kX ? 0 : up == UpAxis::kY ? 1 : 2; }

UpAxis axis_of(int a) { return a == 0 ? UpAxis::kX : a == 1 ? UpAxis::kY : UpAxis::kZ; }

}  // namespace

void add_frame_extents(const std::vector<std::array<float, 3>>& points, AxisExtents& extents) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  int n = 0;
  for (const auto& p : points) {
    if (std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2])) continue;
    for (std::size_t a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], static_cast<double>(p[a]));
      hi[a] = std::max(hi[a], static_cast<double>(p[a]));
    }
    ++n;
  }
  if (n < kUpMinMarkers) return;
  for (std::size_t a = 0; a < 3; ++a) extents[a].push_back(hi[a] - lo[a]);
}

UpAxis choose_up_axis(AxisExtents extents, UpAxis conventional, const std::string& missing_what,
                      std::vector<std::string>& warnings) {
  if (extents[0].empty()) return conventional;
  double med[3];
  for (std::size_t a = 0; a < 3; ++a) {
    auto mid = extents[a].begin() + static_cast<long>(extents[a].size() / 2);
    std::nth_element(extents[a].begin(), mid, extents[a].end());
    med[a] = *mid;
  }
  const int c = index_of(conventional);
  int widest = c;
  for (int a = 0; a < 3; ++a) {
    if (med[a] > med[widest]) widest = a;
  }
  if (widest == c || !(med[widest] > kUpExtentRatio * med[c])) return conventional;
  if (!(med[widest] >= kBodyExtentMinM && med[widest] <= kBodyExtentMaxM)) return conventional;
  char text[240];
  std::snprintf(text, sizeof text,
                "%s; the markers spread furthest along %s (median %.2f m per frame, %.2f m along "
                "%s): %s taken as up",
                missing_what.c_str(), axis_name(widest), med[widest], med[c], axis_name(c),
                axis_name(widest));
  warnings.emplace_back(text);
  return axis_of(widest);
}

}  // namespace holostep::io
