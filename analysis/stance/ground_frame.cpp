#include "analysis/stance/ground_frame.h"

namespace holostep::stance {

GroundAxes ground_axes(io::UpAxis up) {
  switch (up) {
    case io::UpAxis::kX:
      return {1, 2, 0};
    case io::UpAxis::kY:
      return {2, 0, 1};
    case io::UpAxis::kZ:
      break;
  }
  return {0, 1, 2};
}

}  // namespace holostep::stance
