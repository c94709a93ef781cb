#include "analysis/model/model_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "analysis/io/atomic_file.h"
#include "analysis/model/section_writer.h"

namespace holostep::model {
namespace {

using json = nlohmann::ordered_json;

constexpr double kPi = 3.14159265358979323846;
// Exemplar units (docs/model-format.md §Exemplars).
constexpr double kPositionUnit_bh = 0.001;
constexpr double kHeadingUnit_deg = 0.1;
constexpr double kTimeUnit_s = 0.01;

const char* kFeatureNames[kFeatureCount] = {"extra_rotation_deg", "extra_distance_bh",
                                            "mean_step_rotation_deg", "step_length_bh",
                                            "first_step_share"};
const char* kKindNames[kMoveKindCount] = {"forward", "side", "back", "pivot"};

long units(double v, double unit) { return std::lround(v / unit); }

json term_names(const TermSet& t) {
  json a = json::array();
  for (int i : t) a.push_back(std::string(runtime::term_name(static_cast<runtime::Term>(i))));
  return a;
}

json coefficients(const TermSet& t, const runtime::LinearForm& f) {
  json a = json::array();
  for (int i : t) a.push_back(f.coef[i]);
  return a;
}

// Six significant digits: the cross-validation scores are a record, not parameters.
double six_digits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return std::strtod(buf, nullptr);
}

json interval_json(const Interval& i) {
  return {six_digits(i.mean), six_digits(i.low), six_digits(i.high)};
}

json cv_json(const std::vector<CandidateScore>& cv, const std::string& chosen, bool counts) {
  json c = json::array();
  for (const CandidateScore& s : cv) {
    json e = {{"candidate", s.name},
              {"family", s.family},
              {"loss", six_digits(s.loss)},
              {"accuracy", six_digits(s.accuracy)}};
    if (counts) e["mae"] = six_digits(s.mae);
    if (!s.storable) e["storable"] = false;
    if (s.family != "baseline") {
      e["admissible"] = s.admissible;
      json vs = {{"loss", interval_json(s.loss_vs_baseline)},
                 {"accuracy", interval_json(s.accuracy_vs_baseline)}};
      if (counts) vs["mae"] = interval_json(s.mae_vs_baseline);
      e["vs_baseline"] = vs;
    }
    c.push_back(e);
  }
  return {{"chosen", chosen}, {"candidates", c}};
}

// A grid's node values as integers of kGridUnit (the fit quantised them so).
json grid_json(const runtime::TargetGrid& g, double unit) {
  json values = json::array();
  for (double v : g.values) values.push_back(std::lround(v / unit));
  return {{"dx0_bh", g.dx0_bh}, {"dy0_bh", g.dy0_bh}, {"step_bh", g.step_bh},
          {"nx", g.nx},         {"ny", g.ny},         {"gamma_nodes", g.gamma_nodes},
          {"unit", unit},       {"values", values}};
}

json qda_bin(const runtime::QdaBin& q, const std::string& reason) {
  if (!q.fitted) return {{"count", q.count}, {"fitted", false}, {"reason", reason}};
  json classes = json::array();
  const char* labels[2] = {"left", "right"};
  for (int k = 0; k < 2; ++k) {
    const runtime::QdaClass& c = q.classes[k];
    classes.push_back(
        {{"label", labels[k]},
         {"count", c.count},
         {"prior", c.prior},
         {"mean", {c.mean[0], c.mean[1]}},
         {"rotation", {{c.rotation[0][0], c.rotation[0][1]}, {c.rotation[1][0], c.rotation[1][1]}}},
         {"scalings", {c.scalings[0], c.scalings[1]}}});
  }
  return {{"count", q.count}, {"fitted", true}, {"classes", classes}};
}

json foot_json(const FootHead& h, double unit) {
  using runtime::FootPredictor;
  const runtime::StartingFootModel& m = h.predictor;
  json p;
  switch (m.predictor) {
    case FootPredictor::kPrior:
      p = {{"kind", "prior"}};
      break;
    case FootPredictor::kLogistic:
      p = {{"kind", "logistic"},
           {"terms", term_names(h.terms)},
           {"coef", coefficients(h.terms, m.logit)}};
      break;
    case FootPredictor::kQda:
      p = {{"kind", "qda"}};
      break;
    case FootPredictor::kQdaShrunk:
      p = {{"kind", "qda_shrunk"}, {"prior_episodes", m.prior_episodes}};
      break;
    case FootPredictor::kSameSide:
      p = {{"kind", "same_side"}, {"p_same", m.p_same}};
      break;
    case FootPredictor::kGrid:
      p = {{"kind", "grid"}, {"smoother", h.smoother}, {"grid", grid_json(m.grid, unit)}};
      break;
  }
  json bins = json::array();
  for (int b = 0; b < kBinCount; ++b) bins.push_back(qda_bin(m.qda[b], h.qda_reason[b]));
  return {{"predictor", p},
          {"qda", {{"reg_param", m.reg_param}, {"bins", bins}}},
          {"cv", cv_json(h.cv, h.chosen, false)}};
}

json class_counts(const runtime::StepCountModel& m) {
  json a = json::array();
  for (int i = 0; i < m.class_count; ++i) a.push_back(m.classes[i]);
  return a;
}

json count_json(const CountHead& h, double unit) {
  using runtime::CountPredictor;
  const runtime::StepCountModel& m = h.predictor;
  json p;
  switch (m.predictor) {
    case CountPredictor::kPrior:
      p = {{"kind", "prior"}};
      break;
    case CountPredictor::kPerBin: {
      json bins = json::array();
      for (const runtime::CountDistribution& d : m.per_bin) {
        json o = json::object();
        for (int c = 0; c <= kMaxCount; ++c) {
          if (d[c] > 0.0) o[std::to_string(c)] = d[c];
        }
        bins.push_back({{"p", o}});
      }
      p = {{"kind", "per_bin"}, {"bins", bins}};
      break;
    }
    case CountPredictor::kKnn: {
      // Not made by the fit any more (its smoothers are grids); written for a model that has one.
      json pts = json::array();
      for (const runtime::KnnPoint& q : m.knn_points) {
        pts.push_back({std::lround(q.dx_bh / kPositionUnit_bh),
                       std::lround(q.dy_bh / kPositionUnit_bh),
                       std::lround(q.gamma_rad * 180.0 / kPi / kHeadingUnit_deg), q.count});
      }
      p = {{"kind", "knn"},
           {"k", m.knn_k},
           {"gamma_scale_bh", m.knn_gamma_scale_bh},
           {"position_unit_bh", kPositionUnit_bh},
           {"heading_unit_deg", kHeadingUnit_deg},
           {"points", pts}};
      break;
    }
    case CountPredictor::kMultinomial: {
      json coef = json::array();
      for (int i = 0; i < m.class_count; ++i)
        coef.push_back(coefficients(h.terms, m.class_score[i]));
      p = {{"kind", "multinomial"},
           {"counts", class_counts(m)},
           {"terms", term_names(h.terms)},
           {"coef", coef}};
      break;
    }
    case CountPredictor::kGrid:
      p = {{"kind", "grid"},
           {"smoother", h.smoother},
           {"counts", class_counts(m)},
           {"grid", grid_json(m.grid, unit)}};
      break;
  }
  return {{"predictor", p}, {"cv", cv_json(h.cv, h.chosen, true)}};
}

json strategy_json(const StrategyHead& h, double unit) {
  using runtime::StrategyPredictor;
  const runtime::StrategyModel& m = h.predictor;
  json p;
  switch (m.predictor) {
    case StrategyPredictor::kPrior:
      p = {{"kind", "prior"}};
      break;
    case StrategyPredictor::kPerBin: {
      json bins = json::array();
      for (const auto& d : m.per_bin) bins.push_back({d[0], d[1], d[2]});
      p = {{"kind", "per_bin"}, {"bins", bins}};
      break;
    }
    case StrategyPredictor::kSoftmax:
      p = {{"kind", "softmax"},
           {"terms", term_names(h.terms)},
           {"coef",
            {coefficients(h.terms, m.score[0]), coefficients(h.terms, m.score[1]),
             coefficients(h.terms, m.score[2])}}};
      break;
    case StrategyPredictor::kGrid:
      p = {{"kind", "grid"}, {"smoother", h.smoother}, {"grid", grid_json(m.grid, unit)}};
      break;
  }
  json counts = json::array();
  for (const auto& c : m.counts) counts.push_back({c[0], c[1], c[2]});
  return {{"predictor", p},
          {"turn_in_place_bh", m.turn_in_place_bh},
          {"counts", counts},
          {"cv", cv_json(h.cv, h.chosen, false)}};
}

json features_json(const std::array<FeatureHead, kFeatureCount>& f) {
  json o;
  for (int i = 0; i < kFeatureCount; ++i) {
    if (!f[i].fitted) {
      o[kFeatureNames[i]] = {{"kind", "prior"}};
      continue;
    }
    o[kFeatureNames[i]] = {{"kind", "linear"},        {"terms", term_names(f[i].terms)},
                           {"coef", f[i].coef},       {"sd_by_bin", f[i].sd_by_bin},
                           {"penalty", f[i].penalty}, {"cv_rmse", f[i].cv_rmse}};
  }
  return o;
}

json quantiles_json(const QuantileSummary& q) {
  if (q.count == 0) return {{"count", 0}};
  return {{"count", q.count}, {"q", q.q}};
}

json statistics_json(const StatisticsFit& s) {
  json kinds;
  for (int k = 0; k < kMoveKindCount; ++k) {
    kinds[kKindNames[k]] = {{"count", s.kind_count[k]},
                            {"length_bh", quantiles_json(s.length_bh[k])},
                            {"width_bh", quantiles_json(s.width_bh[k])},
                            {"heading_change_deg", quantiles_json(s.heading_change_deg[k])}};
  }
  return {{"swing_s", quantiles_json(s.swing_s)},
          {"double_support_s", quantiles_json(s.double_support_s)},
          {"first_lift_s", quantiles_json(s.first_lift_s)},
          {"settle_s", quantiles_json(s.settle_s)},
          {"rest_foot_gap_bh", quantiles_json(s.rest_foot_gap_bh)},
          {"by_kind", kinds}};
}

json coverage_json(const CoverageFit& c) {
  json bins = json::array();
  for (int b = 0; b < kBinCount; ++b) {
    json rings = json::array();
    for (std::size_t r = 0; r < c.ring_outer_bh.size(); ++r) {
      json sec = json::array();
      for (int s = 0; s < c.sectors; ++s) sec.push_back(c.at(b, static_cast<int>(r), s));
      rings.push_back(sec);
    }
    bins.push_back(rings);
  }
  // What the file says about the space it does not cover (the loader reads only the grid).
  int cells = 0;
  int filled = 0;
  for (int b = 0; b < kBinCount; ++b) {
    for (std::size_t r = 0; r < c.ring_outer_bh.size(); ++r) {
      for (int s = 0; s < c.sectors; ++s) {
        ++cells;
        filled += c.at(b, static_cast<int>(r), s) > 0 ? 1 : 0;
      }
    }
  }
  return {{"outside", "every answer is the documented prior (docs/model-format.md, Priors)"},
          {"cells_with_data", filled},
          {"cells", cells},
          {"ring_outer_bh", c.ring_outer_bh},
          {"sectors", c.sectors},
          {"neighbourhood", c.neighbourhood},
          {"min_count", c.min_count},
          {"counts", bins}};
}

json sub_model_json(const SubModelFit& m, bool subject, double unit) {
  json o;
  if (subject) o["id"] = m.id;
  o["episodes"] = m.episodes;
  if (subject && !m.has_heads) return o;
  o["coverage"] = coverage_json(m.coverage);
  o["starting_foot"] = foot_json(m.foot, unit);
  o["step_count"] = count_json(m.count, unit);
  o["strategy"] = strategy_json(m.strategy, unit);
  o["strategy_features"] = features_json(m.features);
  o["step_statistics"] = statistics_json(m.statistics);
  if (m.limits.fitted) o["limits"] = limits_json(m.limits);
  if (m.placement.fitted) o["placement"] = placement_json(m.placement);
  if (m.timing.swing_s.fitted && m.timing.double_support_s.fitted)
    o["timing"] = timing_json(m.timing);
  return o;
}

// The exemplar layout string of holostep.model/1 (the runtime checks it).
constexpr const char* kExemplarLayout =
    "take, subject, dx, dy, gamma, foot, strategy, [rest left x, y, heading, rest right x, y, "
    "heading], [[foot, x, y, heading, lift, land], ...], first_lift, settle";

json exemplar_json(const EpisodeSample& e, int subject) {
  json moves = json::array();
  const double t0 = e.moves.front().lift_s;
  for (const FootMove& m : e.moves) {
    moves.push_back({m.foot == stance::Foot::kLeft ? 0 : 1, units(m.to.x_bh, kPositionUnit_bh),
                     units(m.to.y_bh, kPositionUnit_bh),
                     units(m.to.heading_rad * 180.0 / kPi, kHeadingUnit_deg),
                     units(m.lift_s - t0, kTimeUnit_s), units(m.land_s - t0, kTimeUnit_s)});
  }
  auto pose = [](const NormalisedPose& p, json& a) {
    a.push_back(units(p.x_bh, kPositionUnit_bh));
    a.push_back(units(p.y_bh, kPositionUnit_bh));
    a.push_back(units(p.heading_rad * 180.0 / kPi, kHeadingUnit_deg));
  };
  json rest = json::array();
  pose(e.rest_left, rest);
  pose(e.rest_right, rest);
  return {e.take,
          subject,
          units(e.dx_bh, kPositionUnit_bh),
          units(e.dy_bh, kPositionUnit_bh),
          units(e.gamma_deg, kHeadingUnit_deg),
          e.starting_foot,
          e.strategy,
          rest,
          moves,
          units(e.first_lift_s.value_or(0.0), kTimeUnit_s),
          units(e.settle_s.value_or(0.0), kTimeUnit_s)};
}

json settings_json(const FitSettings& s) {
  return {{"max_reach_bh", s.max_reach_bh},
          {"pivot_max_bh", s.pivot_max_bh},
          {"turn_in_place_bh", s.turn_in_place_bh},
          {"cv_folds", s.cv_folds},
          {"cv_repeats", s.cv_repeats},
          {"cv_seed", s.cv_seed},
          {"selection_max_episodes", s.selection_max_episodes},
          {"qda_reg_params", s.qda_reg_params},
          {"qda_prior_episodes", s.qda_prior_episodes},
          {"logistic_penalties", s.logistic_penalties},
          {"smoother_ks", s.smoother_ks},
          {"smoother_bandwidths_bh", s.smoother_bandwidths_bh},
          {"smoother_gamma_scales_bh", s.smoother_gamma_scales_bh},
          {"smoother_pseudo_count", s.smoother_pseudo_count},
          {"grid_step_bh", s.grid_step_bh},
          {"grid_unit", s.grid_unit},
          {"admission_noise_z", s.admission_noise_z},
          {"selection_noise_z", s.selection_noise_z},
          {"feature_penalties", s.feature_penalties},
          {"strategy_pseudo_count", s.strategy_pseudo_count},
          {"min_subject_episodes", s.min_subject_episodes},
          {"min_aggregate_count", s.min_aggregate_count},
          {"limit_margin_bh", s.limit_margin_bh},
          {"limit_margin_deg", s.limit_margin_deg},
          {"limit_margin_s", s.limit_margin_s},
          {"min_placement_episodes", s.min_placement_episodes},
          {"placement_progress", s.placement_progress},
          {"placement_penalties", s.placement_penalties},
          {"timing_penalties", s.timing_penalties}};
}

}  // namespace

std::string model_to_json(const ModelFit& fit, const FitProvenance& prov) {
  json takes;
  for (const EpisodeSample& e : fit.samples) {
    const std::string key = e.subject.empty() ? "(no subject)" : e.subject;
    if (!takes.contains(key)) takes[key] = json::array();
    takes[key].push_back(e.take);
  }
  json skipped = json::object();
  for (const auto& [why, n] : prov.skipped) skipped[why] = n;
  json attribution = json::object();
  for (const auto& [who, line] : prov.attribution) attribution[who] = line;
  json doc;
  doc["schema"] = "holostep.model/1";
  doc["provenance"] = {{"holostep_version", prov.holostep_version},
                       {"created_by", "holostep fit"},
                       {"note", prov.note},
                       {"episodes", static_cast<int>(fit.samples.size())},
                       {"aggregate_only_data", fit.aggregate_only_data},
                       {"duplicates_dropped", prov.duplicates},
                       {"skipped", skipped},
                       {"attribution", attribution},
                       {"settings", settings_json(fit.settings)},
                       {"takes", takes.is_null() ? json::object() : takes}};
  doc["gamma_bin_centres_deg"] = {0, 45, 90, 135, 180, -135, -90, -45};
  doc["population"] = sub_model_json(fit.population, false, fit.settings.grid_unit);
  json subjects = json::array();
  for (const SubModelFit& s : fit.subjects)
    subjects.push_back(sub_model_json(s, true, fit.settings.grid_unit));
  doc["subjects"] = subjects;
  std::vector<std::string> exemplar_subjects;
  for (const EpisodeSample* e : fit.exemplars) {
    if (std::find(exemplar_subjects.begin(), exemplar_subjects.end(), e->subject) ==
        exemplar_subjects.end()) {
      exemplar_subjects.push_back(e->subject);
    }
  }
  std::sort(exemplar_subjects.begin(), exemplar_subjects.end());
  json items = json::array();
  for (const EpisodeSample* e : fit.exemplars) {
    const auto it = std::find(exemplar_subjects.begin(), exemplar_subjects.end(), e->subject);
    items.push_back(exemplar_json(*e, static_cast<int>(it - exemplar_subjects.begin())));
  }
  doc["exemplars"] = {{"layout", kExemplarLayout},
                      {"position_unit_bh", kPositionUnit_bh},
                      {"heading_unit_deg", kHeadingUnit_deg},
                      {"time_unit_s", kTimeUnit_s},
                      {"gamma_scale_bh", fit.settings.exemplar_gamma_scale_bh},
                      {"subjects", exemplar_subjects},
                      {"items", items}};
  return doc.dump() + "\n";
}

io::Result<bool> write_model(const std::string& path, const ModelFit& fit,
                             const FitProvenance& provenance) {
  return io::write_atomically(path, model_to_json(fit, provenance));
}

}  // namespace holostep::model
