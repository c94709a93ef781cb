// The step timing of a sub-model (runtime/model/timing_model.h): each swing (lift-off to
// touch-down) as a ridge regression over its move's terms (displacement, turn: move_terms) and
// whether it is the first or the last move, each double support (a landing to the other foot's
// lift-off, 0 when negative, as the step statistics count it) over the coming and the previous
// move's terms and whether they are the first and the last; the penalty by repeated
// K-fold cross-validation over episodes (an episode's moves stay in one fold). The residuals are
// split into each episode's mean (one person's tempo in one trial) and the rest, each summarised
// by quantiles.
#include <algorithm>
#include <cmath>

#include "analysis/model/cv_folds.h"
#include "analysis/model/head_fits.h"
#include "analysis/model/ridge_regression.h"
#include "analysis/model/section_fits.h"
#include "runtime/model/timing_model.h"

namespace holostep::model {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

struct Row {
  int episode = 0;
  std::vector<double> x;
  double y = 0.0;
  int place = 1;  // runtime::place_in_plan
};

std::array<double, runtime::kMoveTermCount> terms_of(const FootMove& m) {
  return runtime::move_terms(m.displacement_bh, m.heading_change_deg * kDegToRad);
}

DurationFit fit_rows(const std::vector<Row>& rows, int episodes, const FitSettings& settings,
                     bool aggregate_only) {
  DurationFit d;
  const int need = aggregate_only ? settings.min_aggregate_count : 2;
  if (rows.empty() || episodes < std::max(need, 2)) return d;
  const int cols = static_cast<int>(rows.front().x.size());
  const auto design = [&](const std::vector<int>& pick, Eigen::MatrixXd& x, Eigen::VectorXd& y) {
    x.resize(static_cast<Eigen::Index>(pick.size()), cols);
    y.resize(static_cast<Eigen::Index>(pick.size()));
    for (std::size_t r = 0; r < pick.size(); ++r) {
      for (int c = 0; c < cols; ++c) x(r, c) = rows[pick[r]].x[c];
      y(r) = rows[pick[r]].y;
    }
  };
  const int repeats = selection_repeats(episodes, settings);
  double best = 0.0;
  for (std::size_t li = 0; li < settings.timing_penalties.size(); ++li) {
    const double penalty = settings.timing_penalties[li];
    double se = 0.0;
    int count = 0;
    for (int rep = 0; rep < repeats; ++rep) {
      const std::vector<int> fold =
          assign_folds(episodes, settings.cv_folds, settings.cv_seed, rep);
      for (int f = 0; f < settings.cv_folds; ++f) {
        std::vector<int> train, test;
        for (std::size_t r = 0; r < rows.size(); ++r) {
          (fold[rows[r].episode] == f ? test : train).push_back(static_cast<int>(r));
        }
        if (test.empty() || train.size() < static_cast<std::size_t>(cols)) continue;
        Eigen::MatrixXd x;
        Eigen::VectorXd y;
        design(train, x, y);
        const Eigen::VectorXd w = ridge(x, y, penalty).col(0);
        design(test, x, y);
        se += (x * w - y).squaredNorm();
        count += static_cast<int>(test.size());
      }
    }
    const double mse = count > 0 ? se / count : 0.0;
    if (li == 0 || mse < best) {
      best = mse;
      d.penalty = penalty;
    }
  }
  std::vector<int> all(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) all[r] = static_cast<int>(r);
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  design(all, x, y);
  const Eigen::VectorXd w = ridge(x, y, d.penalty).col(0);
  d.coef.assign(w.data(), w.data() + w.size());
  d.cv_rmse_s = std::sqrt(best);
  d.sd_s = std::sqrt((y.array() - y.mean()).square().mean());
  const Eigen::VectorXd res = y - x * w;
  std::vector<double> sum(episodes, 0.0);
  std::vector<int> n(episodes, 0);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    sum[rows[r].episode] += res(r);
    ++n[rows[r].episode];
  }
  // The residual of a move = its episode's part (the tempo) + its own (one-way random effects,
  // method of moments: the within-episode variance pooled, the episodes' part what the spread of
  // their mean residuals leaves beyond it). Each episode's part is estimated by its mean residual
  // shrunk by lambda = s_b^2 / (s_b^2 + s_w^2 / n) (the best linear predictor) and the move's own
  // part is what remains, so a move of an episode with no tempo of its own keeps its whole
  // residual; the episodes' parts are rescaled to s_b^2 (shrunk estimates understate it). A plan
  // drawing one of each then has the spread of people's durations.
  double within_ss = 0.0;
  int within_df = 0;
  std::vector<double> episode_means;
  double inverse_n = 0.0;
  d.episode_mean.assign(episodes, std::nan(""));
  for (int e = 0; e < episodes; ++e) {
    if (n[e] == 0) continue;
    d.episode_mean[e] = sum[e] / n[e];
    episode_means.push_back(sum[e] / n[e]);
    inverse_n += 1.0 / n[e];
    within_df += n[e] - 1;
  }
  inverse_n /= std::max<std::size_t>(1, episode_means.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double dev = res(r) - sum[rows[r].episode] / n[rows[r].episode];
    within_ss += dev * dev;
  }
  const double var_within = within_df > 0 ? within_ss / within_df : 0.0;
  double var_means = 0.0;
  {
    double m = 0.0;
    for (const double x : episode_means) m += x;
    m /= std::max<std::size_t>(1, episode_means.size());
    for (const double x : episode_means) var_means += (x - m) * (x - m);
    var_means /= std::max<std::size_t>(1, episode_means.size() - 1);
  }
  const double var_between = std::max(0.0, var_means - var_within * inverse_n);
  const auto shrink = [&](int e) {
    const double denom = var_between + var_within / n[e];
    return denom > 0.0 ? var_between / denom : 0.0;
  };
  std::vector<double> parts;
  for (int e = 0; e < episodes; ++e) {
    if (n[e] > 0) parts.push_back(shrink(e) * sum[e] / n[e]);
  }
  std::vector<double> within;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int e = rows[r].episode;
    within.push_back(res(r) - shrink(e) * sum[e] / n[e]);
  }
  if (parts.size() >= 2) {
    double m = 0.0;
    for (const double x : parts) m += x;
    m /= static_cast<double>(parts.size());
    double v = 0.0;
    for (const double x : parts) v += (x - m) * (x - m);
    v /= static_cast<double>(parts.size() - 1);
    const double k = v > 0.0 ? std::sqrt(var_between / v) : 0.0;
    for (double& x : parts) x = m + k * (x - m);
  }
  std::vector<double>& episode_parts = parts;
  const int min_count = aggregate_only ? settings.min_aggregate_count : 1;
  const QuantileSummary qe = summarise(episode_parts, min_count);
  d.episode_residual_q = qe.q;
  d.episode_residual_count = qe.count;
  for (int k = 0; k < runtime::kPlacesInPlan; ++k) {
    std::vector<double> here;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (rows[r].place == k) here.push_back(within[r]);
    }
    const QuantileSummary qm = summarise(here, min_count);
    d.move_residual_q[k] = qm.q;
    d.move_residual_count[k] = qm.count;
  }
  d.episodes = episodes;
  d.samples = static_cast<int>(rows.size());
  d.fitted = true;
  return d;
}

}  // namespace

TimingFit fit_timing(const SamplePointers& s, const FitSettings& settings, bool aggregate_only) {
  std::vector<Row> swing, pause;
  const int episodes = static_cast<int>(s.size());
  for (int e = 0; e < episodes; ++e) {
    const std::vector<FootMove>& moves = s[e]->moves;
    const std::size_t last = moves.size() - 1;
    for (std::size_t j = 0; j < moves.size(); ++j) {
      const auto t = terms_of(moves[j]);
      Row w{e, std::vector<double>(t.begin(), t.end()), moves[j].land_s - moves[j].lift_s,
            runtime::place_in_plan(j == 0, j == last)};
      const double f = j == 0 ? 1.0 : 0.0;
      const double l = j == last ? 1.0 : 0.0;
      w.x.insert(w.x.end(), {f, l, f * t[1], f * t[2], l * t[1], l * t[2]});
      swing.push_back(std::move(w));
      if (j == 0 || moves[j].foot == moves[j - 1].foot) continue;
      const auto p = terms_of(moves[j - 1]);
      Row r{e, std::vector<double>(t.begin(), t.end()),
            std::max(0.0, moves[j].lift_s - moves[j - 1].land_s),
            runtime::place_in_plan(j == 1, j == last)};
      r.x.insert(r.x.end(), p.begin() + 1, p.end());
      r.x.push_back(j == 1 ? 1.0 : 0.0);
      r.x.push_back(j == last ? 1.0 : 0.0);
      pause.push_back(std::move(r));
    }
  }
  TimingFit t;
  t.swing_s = fit_rows(swing, episodes, settings, aggregate_only);
  t.double_support_s = fit_rows(pause, episodes, settings, aggregate_only);
  // The two tempos' correlation over the episodes that have both.
  if (t.swing_s.fitted && t.double_support_s.fitted) {
    std::vector<std::array<double, 2>> pairs;
    for (int e = 0; e < episodes; ++e) {
      const double a = t.swing_s.episode_mean[e];
      const double b = t.double_support_s.episode_mean[e];
      if (std::isfinite(a) && std::isfinite(b)) pairs.push_back({a, b});
    }
    const int need = aggregate_only ? settings.min_aggregate_count : 3;
    if (static_cast<int>(pairs.size()) >= std::max(3, need)) {
      double ma = 0.0, mb = 0.0;
      for (const auto& p : pairs) ma += p[0], mb += p[1];
      ma /= static_cast<double>(pairs.size());
      mb /= static_cast<double>(pairs.size());
      double sab = 0.0, saa = 0.0, sbb = 0.0;
      for (const auto& p : pairs) {
        sab += (p[0] - ma) * (p[1] - mb);
        saa += (p[0] - ma) * (p[0] - ma);
        sbb += (p[1] - mb) * (p[1] - mb);
      }
      if (saa > 0.0 && sbb > 0.0) t.double_support_s.tempo_correlation = sab / std::sqrt(saa * sbb);
    }
  }
  return t;
}

}  // namespace holostep::model
