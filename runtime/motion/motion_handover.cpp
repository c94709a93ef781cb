#include "runtime/motion/motion_handover.h"

namespace holostep::runtime {

LayerValues handover_offset(const MotionHandover& h, float t_s) {
  if (!(h.blend_s > 0.0f) || t_s >= h.start_s + h.blend_s) return {};
  if (t_s <= h.start_s) return h.offset;
  // Cubic Hermite from (offset, rate) at u = 0 to (0, 0) at u = 1.
  const float u = (t_s - h.start_s) / h.blend_s;
  const float u2 = u * u;
  const float h00 = 2.0f * u2 * u - 3.0f * u2 + 1.0f;
  const float h10 = h.blend_s * (u2 * u - 2.0f * u2 + u);
  return {h00 * h.offset.sway_m + h10 * h.rate.sway_m,
          h00 * h.offset.height_m + h10 * h.rate.height_m,
          h00 * h.offset.trunk_rad + h10 * h.rate.trunk_rad,
          h00 * h.offset.head_rad + h10 * h.rate.head_rad};
}

}  // namespace holostep::runtime
