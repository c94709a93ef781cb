// A holostep.model/1 document that holds no data (every head the documented prior, nothing
// covered): the base the loader and query tests mutate, independent of the default model.
#pragma once

#include <nlohmann/json.hpp>

namespace holostep::test {

inline nlohmann::json prior_model_doc() {
  using nlohmann::json;
  const json unfit = {{"count", 0}, {"fitted", false}, {"reason", "no data"}};
  const json q0 = {{"count", 0}};
  json kinds;
  for (const char* k : {"forward", "side", "back", "pivot"}) {
    kinds[k] = {{"count", 0}, {"length_bh", q0}, {"width_bh", q0}, {"heading_change_deg", q0}};
  }
  json counts = json::array();
  for (int b = 0; b < 8; ++b) {
    json rings = json::array();
    for (int r = 0; r < 6; ++r) rings.push_back(json::array({0, 0, 0, 0, 0, 0, 0, 0}));
    counts.push_back(rings);
  }
  json features;
  for (const char* f : {"extra_rotation_deg", "extra_distance_bh", "mean_step_rotation_deg",
                        "step_length_bh", "first_step_share"}) {
    features[f] = {{"kind", "prior"}};
  }
  json strategy_counts = json::array();
  for (int b = 0; b < 8; ++b) strategy_counts.push_back(json::array({0, 0, 0}));
  const json sub = {
      {"episodes", 0},
      {"coverage",
       {{"ring_outer_bh", {0.05, 0.15, 0.25, 0.35, 0.45, 0.6}},
        {"sectors", 8},
        {"neighbourhood", 1},
        {"min_count", 1},
        {"counts", counts}}},
      {"starting_foot",
       {{"predictor", {{"kind", "prior"}}},
        {"qda",
         {{"reg_param", 0.0},
          {"bins", json::array({unfit, unfit, unfit, unfit, unfit, unfit, unfit, unfit})}}}}},
      {"step_count", {{"predictor", {{"kind", "prior"}}}}},
      {"strategy",
       {{"predictor", {{"kind", "prior"}}},
        {"turn_in_place_bh", 0.1},
        {"counts", strategy_counts}}},
      {"strategy_features", features},
      {"step_statistics",
       {{"swing_s", q0},
        {"double_support_s", q0},
        {"first_lift_s", q0},
        {"settle_s", q0},
        {"rest_foot_gap_bh", q0},
        {"by_kind", kinds}}}};
  return {
      {"schema", "holostep.model/1"},
      {"provenance",
       {{"holostep_version", "test"},
        {"created_by", "tests/model/prior_model_doc.h"},
        {"note", "no data"},
        {"episodes", 0}}},
      {"gamma_bin_centres_deg", {0, 45, 90, 135, 180, -135, -90, -45}},
      {"population", sub},
      {"subjects", json::array()},
      {"exemplars",
       {{"layout",
         "take, subject, dx, dy, gamma, foot, strategy, [rest left x, y, heading, rest right x, "
         "y, heading], [[foot, x, y, heading, lift, land], ...], first_lift, settle"},
        {"position_unit_bh", 0.001},
        {"heading_unit_deg", 0.1},
        {"time_unit_s", 0.01},
        {"gamma_scale_bh", 0.2},
        {"subjects", json::array()},
        {"items", json::array()}}}};
}

}  // namespace holostep::test
