#include "analysis/stance/take_json.h"

#include <cmath>

#include "analysis/io/atomic_file.h"
#include "analysis/io/json_text.h"

namespace holostep::stance {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

json pose_json(const GroundPose& p) {
  return {{"x_m", p.x_m},
          {"y_m", p.y_m},
          {"heading_rad", p.heading_rad},
          {"heading_deg", p.heading_rad * 180.0 / kPi}};
}

}  // namespace

json take_to_json(const Take& t) {
  json stances = json::array();
  for (const Stance& s : t.stances) {
    json j = {{"foot", to_string(s.foot)},
              {"start_frame", s.start_frame},
              {"end_frame", s.end_frame},
              {"start_s", s.start_s},
              {"end_s", s.end_s},
              {"contact_start_s", s.contact_start_s},
              {"contact_end_s", s.contact_end_s},
              {"merged_micro_steps", s.merged}};
    j["pinned_start_s"] = s.pinned ? json(s.pinned_start_s) : json(nullptr);
    j["pinned_end_s"] = s.pinned ? json(s.pinned_end_s) : json(nullptr);
    j.update(pose_json(s.pose));
    stances.push_back(std::move(j));
  }
  json events = json::array();
  for (const TakeEvent& e : t.events) {
    events.push_back({{"kind", e.kind}, {"foot", to_string(e.foot)}, {"time_s", e.time_s}});
  }
  return {{"schema", kTakeSchema},
          {"source", t.source_path},
          {"take", t.name},
          {"rate_hz", t.rate_hz},
          {"frames", t.frames},
          {"duration_s", t.frames > 0 ? static_cast<double>(t.frames - 1) / t.rate_hz : 0.0},
          {"preset", t.preset},
          {"body_height_m", t.body_height_m},
          {"body_height_source", t.body_height_source},
          {"analysed_frames", {{"first", t.analysed_first_frame}, {"last", t.analysed_last_frame}}},
          {"calibration",
           {{"first_frame", t.calibration_first},
            {"last_frame", t.calibration_last},
            {"still", t.calibration_still}}},
          {"starts_at_rest", t.starts_at_rest},
          {"ends_at_rest", t.ends_at_rest},
          {"stances", stances},
          {"events", events},
          {"starting_foot", t.starting_foot ? json(to_string(*t.starting_foot)) : json(nullptr)},
          {"step_count", t.step_count},
          {"initial_pelvis", pose_json(t.initial_pelvis)},
          {"final_pelvis", pose_json(t.final_pelvis)},
          {"target", {{"dx_m", t.dx_m}, {"dy_m", t.dy_m}, {"dx_bh", t.dx_bh}, {"dy_bh", t.dy_bh}}},
          {"gamma_deg", t.gamma_deg},
          {"strategy", to_string(t.strategy)},
          {"strategy_reason", t.strategy_reason},
          {"warnings", t.warnings}};
}

io::Result<bool> write_take_json(const Take& take, const std::string& path) {
  return io::write_atomically(path, io::json_text(take_to_json(take), 1) + "\n");
}

}  // namespace holostep::stance
