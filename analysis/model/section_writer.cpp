#include "analysis/model/section_writer.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "runtime/model/model_terms.h"

namespace holostep::model {
namespace {

using json = nlohmann::ordered_json;

// Six significant digits: the limits are rounded outward to them by the fit; the placement and
// timing coefficients do not need more (1e-6 bh is a micrometre).
double six(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return std::strtod(buf, nullptr);
}

json six_all(const std::vector<double>& v) {
  json a = json::array();
  for (const double x : v) a.push_back(six(x));
  return a;
}

json quantiles(const std::array<double, 9>& q, int count) {
  if (count == 0) return {{"count", 0}};
  json a = json::array();
  for (const double x : q) a.push_back(six(x));
  return {{"count", count}, {"q", a}};
}

json duration_json(const DurationFit& d) {
  return {{"episodes", d.episodes},
          {"samples", d.samples},
          {"coef", six_all(d.coef)},
          {"episode_residual", quantiles(d.episode_residual_q, d.episode_residual_count)},
          {"move_residual",
           {{"first", quantiles(d.move_residual_q[0], d.move_residual_count[0])},
            {"between", quantiles(d.move_residual_q[1], d.move_residual_count[1])},
            {"last", quantiles(d.move_residual_q[2], d.move_residual_count[2])}}},
          {"tempo_correlation", six(d.tempo_correlation)},
          {"penalty", d.penalty},
          {"cv_rmse_s", six(d.cv_rmse_s)},
          {"sd_s", six(d.sd_s)}};
}

}  // namespace

json limits_json(const LimitsFit& l) {
  return {{"support_poses", l.support_poses},
          {"moves", l.moves},
          {"margin_bh", l.margin_bh},
          {"margin_deg", l.margin_deg},
          {"foot_length_bh", l.foot_length_bh},
          {"foot_width_bh", l.foot_width_bh},
          {"max_step_bh", six(l.max_step_bh)},
          {"max_step_length_bh", six(l.max_step_length_bh)},
          {"max_back_step_length_bh", six(l.max_back_step_length_bh)},
          {"max_step_width_bh", six(l.max_step_width_bh)},
          {"max_step_turn_deg", six(l.max_step_turn_deg)},
          {"min_feet_gap_bh", six(l.min_feet_gap_bh)},
          {"max_feet_distance_bh", six(l.max_feet_distance_bh)},
          {"max_feet_yaw_deg", six(l.max_feet_yaw_deg)},
          {"max_feet_toe_in_deg", six(l.max_feet_toe_in_deg)},
          {"max_feet_crossing_bh", six(l.max_feet_crossing_bh)},
          {"margin_s", l.margin_s},
          {"min_swing_s", six(l.min_swing_s)},
          {"min_double_support_s", six(l.min_double_support_s)}};
}

json placement_json(const PlacementFit& p) {
  json terms = json::array();
  for (int t = 0; t < runtime::kTermCount; ++t) {
    terms.push_back(std::string(runtime::term_name(static_cast<runtime::Term>(t))));
  }
  json moves = json::array();
  for (const MovePlacementFit& m : p.moves) {
    json coef = json::array();
    for (const auto& c : m.coef) coef.push_back(six_all(c));
    json spread = json::array();
    for (const double x : m.spread) spread.push_back(six(x));
    moves.push_back({{"count", m.count},
                     {"move", m.move},
                     {"episodes", m.episodes},
                     {"progress", m.progress},
                     {"coef", coef},
                     {"spread", spread},
                     {"penalty", m.penalty},
                     {"cv_loss_bh", six(m.cv_loss_bh)},
                     {"cv_nominal_loss_bh", six(m.cv_nominal_loss_bh)}});
  }
  json out = {
      {"frame",
       "left-footed (a right-footed plan is the mirror image); footprint = nominal frame at "
       "progress w composed with (x_bh, y_bh, heading_deg)"},
      {"wide_turn_deg", p.wide_turn_deg},
      {"episodes", p.episodes},
      {"turned_other_way", p.turned_other_way},
      {"not_alternating", p.not_alternating},
      {"terms", terms},
      {"moves", moves}};
  if (p.final_episodes > 0) {
    json mean = json::array();
    for (const double x : p.final_mean) mean.push_back(six(x));
    json spread = json::array();
    for (const double x : p.final_spread) spread.push_back(six(x));
    out["final"] = {{"episodes", p.final_episodes}, {"mean", mean}, {"spread", spread}};
  }
  return out;
}

json timing_json(const TimingFit& t) {
  return {{"move_terms", {"1", "step_bh", "turn_rad", "step_bh_turn_rad", "step_bh2", "turn_rad2"}},
          {"swing_terms",
           "move terms, first move, last move, first move's step_bh and turn_rad, last move's"},
          {"double_support_terms",
           "coming move's terms, previous move's terms but 1, previous is the first, coming is the "
           "last"},
          {"swing_s", duration_json(t.swing_s)},
          {"double_support_s", duration_json(t.double_support_s)}};
}

}  // namespace holostep::model
