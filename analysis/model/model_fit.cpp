#include "analysis/model/model_fit.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "analysis/model/head_fits.h"
#include "analysis/model/target_smoothers.h"

namespace holostep::model {
namespace {

auto key_of(const EpisodeSample& e) {
  return std::tie(e.take, e.subject, e.dx_bh, e.dy_bh, e.gamma_deg, e.step_count, e.starting_foot,
                  e.strategy);
}

bool same_moves(const EpisodeSample& a, const EpisodeSample& b) {
  if (a.moves.size() != b.moves.size()) return false;
  for (std::size_t i = 0; i < a.moves.size(); ++i) {
    const FootMove& x = a.moves[i];
    const FootMove& y = b.moves[i];
    if (x.foot != y.foot || x.lift_s != y.lift_s || x.land_s != y.land_s ||
        x.to.x_bh != y.to.x_bh || x.to.y_bh != y.to.y_bh || x.to.heading_rad != y.to.heading_rad) {
      return false;
    }
  }
  return true;
}

// Orders samples that share every key field by their moves, so that equal content sorts equal.
bool moves_less(const EpisodeSample& a, const EpisodeSample& b) {
  if (a.moves.size() != b.moves.size()) return a.moves.size() < b.moves.size();
  for (std::size_t i = 0; i < a.moves.size(); ++i) {
    const auto ka = std::make_tuple(a.moves[i].lift_s, a.moves[i].land_s, a.moves[i].to.x_bh,
                                    a.moves[i].to.y_bh, a.moves[i].to.heading_rad);
    const auto kb = std::make_tuple(b.moves[i].lift_s, b.moves[i].land_s, b.moves[i].to.x_bh,
                                    b.moves[i].to.y_bh, b.moves[i].to.heading_rad);
    if (ka != kb) return ka < kb;
  }
  return false;
}

}  // namespace

SubModelFit fit_sub_model(const std::vector<const EpisodeSample*>& samples,
                          const FitSettings& settings, bool aggregate_only) {
  SubModelFit m;
  m.episodes = static_cast<int>(samples.size());
  m.coverage = fit_coverage(samples, settings);
  m.statistics = fit_statistics(samples, settings, aggregate_only);
  m.limits = fit_limits(samples, settings, aggregate_only);
  m.placement = fit_placement(samples, settings, aggregate_only);
  m.timing = fit_timing(samples, settings, aggregate_only);
  if (samples.size() < 2) {
    // Nothing to cross-validate: every head stays the prior (the QDA bins unfitted).
    for (int b = 0; b < kBinCount; ++b) m.foot.qda_reason[b] = "fewer than 2 episodes";
    m.count.chosen = m.foot.chosen = m.strategy.chosen = "prior (fewer than 2 episodes)";
    m.strategy.predictor.turn_in_place_bh = settings.turn_in_place_bh;
    for (const EpisodeSample* e : samples)
      ++m.strategy.predictor.counts[gamma_bin_of(e->gamma_deg)][e->strategy];
    return m;
  }
  const Eigen::MatrixXd terms = term_matrix(samples);
  NeighbourCache near;  // the smoothers' kNN lists, shared by the heads
  m.foot = fit_foot_head(samples, terms, settings, aggregate_only, near);
  m.count = fit_count_head(samples, terms, settings, aggregate_only, near);
  m.strategy = fit_strategy_head(samples, terms, settings, aggregate_only, near);
  for (int f = 0; f < kFeatureCount; ++f) {
    m.features[f] = fit_feature_head(samples, terms, f, settings, aggregate_only);
  }
  return m;
}

ModelFit fit_model(std::vector<EpisodeSample> samples, const FitSettings& settings,
                   int& duplicates) {
  std::sort(samples.begin(), samples.end(), [](const EpisodeSample& a, const EpisodeSample& b) {
    if (key_of(a) != key_of(b)) return key_of(a) < key_of(b);
    return moves_less(a, b);
  });
  duplicates = 0;
  std::vector<EpisodeSample> unique;
  for (EpisodeSample& e : samples) {
    if (!unique.empty() && key_of(unique.back()) == key_of(e) && same_moves(unique.back(), e)) {
      ++duplicates;
      continue;
    }
    unique.push_back(std::move(e));
  }
  ModelFit fit;
  fit.settings = settings;
  fit.samples = std::move(unique);
  std::vector<const EpisodeSample*> all;
  std::map<std::string, std::vector<const EpisodeSample*>> by_subject;
  for (const EpisodeSample& e : fit.samples) {
    all.push_back(&e);
    if (!e.subject.empty()) by_subject[e.subject].push_back(&e);
    if (e.aggregate_only) {
      fit.aggregate_only_data = true;
    } else {
      fit.exemplars.push_back(&e);
    }
  }
  fit.population = fit_sub_model(all, settings, fit.aggregate_only_data);
  for (const auto& [id, list] : by_subject) {
    const bool agg = std::any_of(list.begin(), list.end(),
                                 [](const EpisodeSample* e) { return e->aggregate_only; });
    SubModelFit sub;
    // No heads of its own when every episode is this subject's (its answers are the
    // population's) or when it has too few episodes to fit them.
    if (list.size() == all.size() ||
        static_cast<int>(list.size()) < settings.min_subject_episodes) {
      sub.has_heads = false;
    } else {
      sub = fit_sub_model(list, settings, agg);
    }
    sub.id = id;
    sub.episodes = static_cast<int>(list.size());
    fit.subjects.push_back(std::move(sub));
  }
  return fit;
}

}  // namespace holostep::model
