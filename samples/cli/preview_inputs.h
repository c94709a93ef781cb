// The files a preview shows, read and checked before anything is written: a holostep.plan/1, an
// optional holostep.take/1 and an animated, skinned glTF binary. Each check names the file and
// the reason, so a wrong or swapped file never becomes a page that draws nothing. The page makes
// the same checks (samples/viewer/page/js/inputs.js) for a folder assembled by hand.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/io/read_error.h"

namespace holostep::cli {

// Left and right foot joint names to try, in order (foot_joint_names.json of the viewer).
using FootJointPairs = std::vector<std::pair<std::string, std::string>>;

struct PlanSummary {
  std::string starting_foot;
  int step_count = 0;
  std::string strategy;
  double duration_s = 0.0;
  std::optional<std::pair<std::string, std::string>> foot_joints;  // the plan's "foot_joints"
};

struct TakeSummary {
  std::optional<std::string> starting_foot;  // null for a take that does not start at rest
  int step_count = 0;
  std::string strategy;
  int stance_count = 0;
};

struct TakeMotionSummary {
  int samples = 0;
  double rate_hz = 0.0;
  bool has_head = false;
};

struct GlbSummary {
  std::string clip;         // the animation the page plays ("holostep", else the first)
  bool clip_named = false;  // it is the one named "holostep"
  double clip_duration_s = 0.0;
  std::string left_foot, right_foot;
};

// Joint names compare as three.js binds them: white space to '_', "[].:/" removed, lower case.
std::string normalise_joint_name(const std::string& name);

io::Result<FootJointPairs> read_foot_joint_names(const std::string& path);
io::Result<PlanSummary> read_plan_summary(const std::string& path);
io::Result<TakeSummary> read_take_summary(const std::string& path);
// holostep.take-motion/1 (`holostep analyze --motion`): each point list has `samples` entries,
// each [x, y, z] of finite numbers or null.
io::Result<TakeMotionSummary> read_take_motion_summary(const std::string& path);
// `candidates` are tried in order; the first pair of joints of a skin used by a mesh wins.
io::Result<GlbSummary> read_glb_summary(const std::string& path, const FootJointPairs& candidates);

}  // namespace holostep::cli
