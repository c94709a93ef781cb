// The ground plane of a capture: which two lab axes span it, so that headings keep one sign
// convention (counter-clockwise seen from above = left turn = positive) whatever the up axis.
#pragma once

#include <array>

#include "analysis/io/capture.h"

namespace holostep::stance {

struct GroundAxes {
  int a = 0;   // lab axis of the first ground coordinate
  int b = 1;   // lab axis of the second: (a, b, up) is right-handed
  int up = 2;  // lab axis pointing up
};

// Z up: (x, y); Y up: (z, x); X up: (y, z).
GroundAxes ground_axes(io::UpAxis up);

}  // namespace holostep::stance
