// The up axis of a capture whose file does not declare it (C3D without POINT:Y_SCREEN, any TRC):
// a body's markers spread furthest along its long axis. Readers measure, over frames spread through
// the take, each frame's extent of the markers along x, y and z; the median extent along an axis
// other than the format's convention must exceed the conventional one's by kUpExtentRatio, and
// be a body's height (kBodyExtentMinM..kBodyExtentMaxM, lower-body sets and children included),
// to override it: a file the convention fits keeps it, and so does one that holds no body.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "analysis/io/capture.h"

namespace holostep::io {

inline constexpr double kUpExtentRatio = 1.25;
inline constexpr std::size_t kUpSampleFrames = 100;
inline constexpr int kUpMinMarkers = 4;  // valid in a frame: fewer make no body (BKIN's two hands)
inline constexpr double kBodyExtentMinM = 0.4;
inline constexpr double kBodyExtentMaxM = 2.5;

// Per-frame extents along x, y, z, one entry per frame measured.
using AxisExtents = std::array<std::vector<double>, 3>;

// Adds one frame's extents from its valid points (xyz triples in metres, NaN = missing); frames
// with fewer than kUpMinMarkers valid points add nothing.
void add_frame_extents(const std::vector<std::array<float, 3>>& points, AxisExtents& extents);

// The up axis: `conventional`, or the axis whose median extent exceeds the conventional one's
// by kUpExtentRatio (then `note` says so, naming `what_declares`, e.g. "POINT:Y_SCREEN").
UpAxis choose_up_axis(AxisExtents extents, UpAxis conventional, const std::string& missing_what,
                      std::vector<std::string>& warnings);

}  // namespace holostep::io
