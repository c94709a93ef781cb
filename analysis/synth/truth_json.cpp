#include "analysis/synth/truth_json.h"

#include "analysis/io/atomic_file.h"
#include "analysis/io/json_text.h"
#include "analysis/synth/body_model.h"

namespace holostep::synth {
namespace {

nlohmann::json pose_json(const PlanarPose& p) {
  return {{"x_m", p.x_m}, {"y_m", p.y_m}, {"heading_deg", rad_to_deg(p.heading_rad)}};
}

const char* kind_name(StepKind k) { return k == StepKind::kPivot ? "pivot" : "step"; }

}  // namespace

nlohmann::json truth_to_json(const TakeTruth& t, const TakeOptions& options) {
  nlohmann::json j;
  j["schema"] = kTruthSchema;
  j["about"] =
      "Ground truth of a HoloStep synthetic take. World frame: Z up, metres; headings in degrees "
      "counter-clockwise from +Y, unwrapped. A stance is the span during which the foot is "
      "exactly fixed; 'merged' stances follow a micro-adjustment (< 3 cm and < 5 deg) and "
      "belong to the previous stance of the same foot. step_count = stance_count - 2 after "
      "merging. Displacement is in the initial body frame (x right, y forward).";
  j["scenario"] = t.scenario;
  j["generator"] = {{"rate_hz", t.rate_hz},
                    {"frames", t.frames},
                    {"duration_s", t.duration_s},
                    {"noise_mm", options.noise_mm},
                    {"seed", options.seed},
                    {"layout", to_string(options.layout)},
                    {"marker_labels", marker_labels(options.layout)}};
  nlohmann::json gaps = nlohmann::json::array();
  for (const OcclusionGap& g : options.gaps) {
    gaps.push_back({{"marker", g.marker}, {"start_s", g.start_s}, {"duration_s", g.duration_s}});
  }
  j["generator"]["gaps"] = gaps;
  j["body_height_m"] = t.body_height_m;
  j["head_top_m"] = t.head_top_m;
  j["starting_foot"] =
      t.starting_foot ? nlohmann::json(to_string(*t.starting_foot)) : nlohmann::json();
  j["stance_count"] = t.stance_count;
  j["step_count"] = t.step_count;
  j["micro_adjustments"] = t.micro_adjustments;
  j["pelvis_initial"] = pose_json(t.pelvis_initial);
  j["pelvis_final"] = pose_json(t.pelvis_final);
  j["displacement"] = {{"x_m", t.displacement_m.x},
                       {"y_m", t.displacement_m.y},
                       {"x_bh", t.displacement_m.x / t.body_height_m},
                       {"y_bh", t.displacement_m.y / t.body_height_m}};
  j["gamma_deg"] = t.gamma_deg;
  j["turn_deg"] = t.turn_deg;
  j["final_rest"] = {{"start_s", t.final_rest_start_s},
                     {"pelvis_mean", pose_json(t.pelvis_final_rest_mean)},
                     {"gamma_deg", t.gamma_final_rest_mean_deg}};
  nlohmann::json stances = nlohmann::json::array();
  for (const TruthStance& s : t.stances) {
    stances.push_back({{"foot", to_string(s.foot)},
                       {"start_s", s.start_s},
                       {"end_s", s.end_s},
                       {"start_frame", s.start_frame},
                       {"end_frame", s.end_frame},
                       {"pose", pose_json(s.pose)},
                       {"merged", s.merged}});
  }
  j["stances"] = stances;
  nlohmann::json swings = nlohmann::json::array();
  for (const TruthSwing& w : t.swings) {
    swings.push_back({{"foot", to_string(w.foot)},
                      {"kind", kind_name(w.kind)},
                      {"start_s", w.start_s},
                      {"end_s", w.end_s},
                      {"distance_m", w.distance_m},
                      {"turn_deg", w.turn_deg},
                      {"micro", w.micro}});
  }
  j["swings"] = swings;
  return j;
}

io::Result<bool> write_truth_json(const TakeTruth& truth, const TakeOptions& options,
                                  const std::string& path) {
  return io::write_atomically(path, io::json_text(truth_to_json(truth, options), 2) + "\n");
}

}  // namespace holostep::synth
