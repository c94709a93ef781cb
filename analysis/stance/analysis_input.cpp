#include "analysis/stance/analysis_input.h"

#include "analysis/io/marker_set.h"

namespace holostep::stance {

io::ReadOptions analysis_read_options(const std::string& markers) {
  io::ReadOptions options;
  options.c3d.read_analog = false;
  options.c3d.keep_point = io::marker_set_label_filter(markers);
  options.trc.keep_marker = options.c3d.keep_point;
  // A skeleton's body height comes from its leg bones (skeleton_body_height.h), so its head
  // chain, a third of a rig's channels, needs neither parsing nor forward kinematics.
  options.bvh.keep_joint = io::marker_set_label_filter(markers, /*with_head=*/false);
  return options;
}

}  // namespace holostep::stance
