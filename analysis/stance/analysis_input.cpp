#include "analysis/stance/analysis_input.h"

#include "analysis/io/marker_set.h"

namespace holostep::stance {

io::ReadOptions analysis_read_options(const std::string& markers) {
  io::ReadOptions options;
  options.c3d.read_analog = false;
  options.c3d.keep_point = io::marker_set_label_filter(markers);
  options.trc.keep_marker = options.c3d.keep_point;
  options.bvh.keep_joint = options.c3d.keep_point;
  return options;
}

}  // namespace holostep::stance
