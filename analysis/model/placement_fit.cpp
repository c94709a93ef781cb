// The aggregate placement of a sub-model (runtime/model/placement_model.h): per step count and
// intermediate move, the captured footprint in the nominal frame at progress w (the start
// stance's centre moving to its place at the goal while turning), as a ridge regression over the
// target's terms, w and the penalty chosen by repeated K-fold cross-validation; and the spread of
// the footprints about it. Episodes are mirrored to a left-footed start (x -> -x, heading ->
// -heading, left <-> right), so that every episode serves both feet; the runtime evaluates the
// same frame (nominal_footprint) and terms (compute_terms).
#include <algorithm>
#include <cmath>

#include "analysis/model/cv_folds.h"
#include "analysis/model/ridge_regression.h"
#include "analysis/model/section_fits.h"
#include "runtime/model/model_terms.h"
#include "runtime/model/placement_model.h"

namespace holostep::model {
namespace {

using runtime::GroundPose;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;

GroundPose pose_of(const NormalisedPose& p, bool mirrored) {
  const float s = mirrored ? -1.0f : 1.0f;
  return {{s * static_cast<float>(p.x_bh), static_cast<float>(p.y_bh)},
          s * static_cast<float>(p.heading_rad)};
}

// An episode in the canonical (left-footed) frame.
struct Canonical {
  GroundPose start_left, start_right, goal;
  float turn_rad = 0.0f;
  std::vector<GroundPose> moves;
  runtime::TermValues terms{};
};

// Why an episode cannot serve: 0 it can, 1 a foot moves twice in a row, 2 it turned the other
// way round than the canonical frame does.
int canonical(const EpisodeSample& e, const runtime::PlacementModel& frame, Canonical& c) {
  const bool mirrored = e.starting_foot == 1;
  c.start_left = pose_of(mirrored ? e.rest_right : e.rest_left, mirrored);
  c.start_right = pose_of(mirrored ? e.rest_left : e.rest_right, mirrored);
  const float s = mirrored ? -1.0f : 1.0f;
  c.goal = {{s * static_cast<float>(e.dx_bh), static_cast<float>(e.dy_bh)},
            s * static_cast<float>(e.gamma_deg / kRadToDeg)};
  c.turn_rad = runtime::canonical_turn_rad(frame, c.goal.heading_rad);
  c.terms = runtime::compute_terms(c.goal.position.x, c.goal.position.y, c.goal.heading_rad);
  std::array<GroundPose, 2> feet = {c.start_left, c.start_right};
  std::array<double, 2> turned = {0.0, 0.0};
  c.moves.clear();
  for (std::size_t j = 0; j < e.moves.size(); ++j) {
    const bool left = (e.moves[j].foot == stance::Foot::kLeft) != mirrored;
    if (left != (j % 2 == 0)) return 1;
    const int i = left ? 0 : 1;
    const GroundPose p = pose_of(e.moves[j].to, mirrored);
    turned[i] += runtime::wrap_angle(p.heading_rad - feet[i].heading_rad);
    feet[i] = p;
    c.moves.push_back(p);
  }
  const double actual = 0.5 * (turned[0] + turned[1]);
  return std::fabs(actual - c.turn_rad) > kPi ? 2 : 0;
}

GroundPose nominal(const Canonical& c, int move, double w) {
  return runtime::nominal_footprint(c.start_left, c.start_right, c.goal, c.turn_rad,
                                    move % 2 == 0 ? runtime::Foot::kLeft : runtime::Foot::kRight,
                                    static_cast<float>(w));
}

// The footprint in the nominal frame: x_bh, y_bh, heading_deg.
std::array<double, 3> residual(const Canonical& c, int move, double w) {
  const GroundPose r = runtime::relative(nominal(c, move, w), c.moves[move]);
  return {r.position.x, r.position.y, r.heading_rad * kRadToDeg};
}

double loss(const Canonical& c, int move, double w, const double* r, double turn_bh_per_rad) {
  const GroundPose p = runtime::compose(
      nominal(c, move, w),
      {{static_cast<float>(r[0]), static_cast<float>(r[1])}, static_cast<float>(r[2] / kRadToDeg)});
  const GroundPose& q = c.moves[move];
  return std::hypot(p.position.x - q.position.x, p.position.y - q.position.y) +
         turn_bh_per_rad * std::fabs(runtime::wrap_angle(p.heading_rad - q.heading_rad));
}

// Coefficients (terms x 3) of the residuals of `rows` at progress w; penalty 0: their mean.
Eigen::MatrixXd fit_rows(const std::vector<const Canonical*>& eps, const std::vector<int>& rows,
                         int move, double w, double penalty) {
  Eigen::MatrixXd x(rows.size(), runtime::kTermCount);
  Eigen::MatrixXd y(rows.size(), 3);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Canonical& c = *eps[rows[r]];
    for (int t = 0; t < runtime::kTermCount; ++t) x(r, t) = c.terms[t];
    const std::array<double, 3> v = residual(c, move, w);
    for (int k = 0; k < 3; ++k) y(r, k) = v[k];
  }
  if (penalty > 0.0) return ridge(x, y, penalty);
  Eigen::MatrixXd w0 = Eigen::MatrixXd::Zero(runtime::kTermCount, 3);
  w0.row(0) = y.colwise().mean();  // term 0 is "1"
  return w0;
}

std::array<double, 3> predict(const Eigen::MatrixXd& coef, const runtime::TermValues& terms) {
  std::array<double, 3> r{};
  for (int k = 0; k < 3; ++k) {
    for (int t = 0; t < runtime::kTermCount; ++t) r[k] += coef(t, k) * terms[t];
  }
  return r;
}

// Repeated K-fold cross-validation of one candidate: the mean loss per footprint, the nominal
// frame's own, and (when `residuals` is given) every held-out footprint's residual about the
// prediction (x_bh, y_bh, heading_deg), the spread a plan should draw from.
struct CvScore {
  double loss = 0.0;
  double nominal = 0.0;
};
CvScore cross_validate(const std::vector<const Canonical*>& eps, int move, double w, double penalty,
                       const FitSettings& settings, std::vector<std::array<double, 3>>* residuals) {
  const int n = static_cast<int>(eps.size());
  double total = 0.0;
  double nominal_total = 0.0;
  int scored = 0;
  for (int rep = 0; rep < selection_repeats(n, settings); ++rep) {
    const std::vector<int> fold = assign_folds(n, settings.cv_folds, settings.cv_seed, rep);
    for (int f = 0; f < settings.cv_folds; ++f) {
      std::vector<int> train, test;
      for (int i = 0; i < n; ++i) (fold[i] == f ? test : train).push_back(i);
      if (test.empty() || train.size() < 2) continue;
      const Eigen::MatrixXd coef = fit_rows(eps, train, move, w, penalty);
      for (const int i : test) {
        const std::array<double, 3> r = predict(coef, eps[i]->terms);
        const double zero[3] = {0.0, 0.0, 0.0};
        total += loss(*eps[i], move, w, r.data(), settings.placement_turn_bh_per_rad);
        nominal_total += loss(*eps[i], move, w, zero, settings.placement_turn_bh_per_rad);
        ++scored;
        if (residuals != nullptr) {
          const std::array<double, 3> v = residual(*eps[i], move, w);
          residuals->push_back({v[0] - r[0], v[1] - r[1], v[2] - r[2]});
        }
      }
    }
  }
  return {scored > 0 ? total / scored : 0.0, scored > 0 ? nominal_total / scored : 0.0};
}

MovePlacementFit fit_move(const std::vector<const Canonical*>& eps, int count, int move,
                          const FitSettings& settings) {
  const int n = static_cast<int>(eps.size());
  MovePlacementFit best;
  best.count = count;
  best.move = move;
  best.episodes = n;
  // Candidates: each progress with the mean residual alone (penalty 0) or a ridge penalty.
  std::vector<double> penalties = {0.0};
  penalties.insert(penalties.end(), settings.placement_penalties.begin(),
                   settings.placement_penalties.end());
  bool first = true;
  for (const double w : settings.placement_progress) {
    for (const double penalty : penalties) {
      const CvScore score = cross_validate(eps, move, w, penalty, settings, nullptr);
      if (first || score.loss < best.cv_loss_bh) {
        first = false;
        best.cv_loss_bh = score.loss;
        best.cv_nominal_loss_bh = score.nominal;
        best.progress = w;
        best.penalty = penalty;
      }
    }
  }
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  const Eigen::MatrixXd coef = fit_rows(eps, all, move, best.progress, best.penalty);
  for (int k = 0; k < 3; ++k) {
    best.coef[k].assign(coef.col(k).data(), coef.col(k).data() + coef.rows());
  }
  // The spread a plan draws from: the covariance of the held-out footprints about their
  // predictions (in-sample residuals would understate it), as its Cholesky factor.
  std::vector<std::array<double, 3>> res;
  cross_validate(eps, move, best.progress, best.penalty, settings, &res);
  Eigen::MatrixXd r(static_cast<Eigen::Index>(res.size()), 3);
  for (std::size_t i = 0; i < res.size(); ++i) {
    for (int k = 0; k < 3; ++k) r(static_cast<Eigen::Index>(i), k) = res[i][k];
  }
  const Eigen::MatrixXd centred = r.rowwise() - r.colwise().mean();
  Eigen::Matrix3d cov = (centred.transpose() * centred) / std::max<Eigen::Index>(1, r.rows() - 1);
  cov += 1e-12 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d l = cov.llt().matrixL();
  best.spread = {l(0, 0), l(1, 0), l(1, 1), l(2, 0), l(2, 1), l(2, 2)};
  return best;
}

// Each episode's final footprints against its start relation carried to the goal, with the
// mirrored episode beside it (the spread serves either starting foot alike).
void fit_final(const SamplePointers& s, const FitSettings& settings, bool aggregate_only,
               PlacementFit& p) {
  std::vector<std::array<double, 6>> rows;
  for (const EpisodeSample* e : s) {
    const GroundPose goal{{static_cast<float>(e->dx_bh), static_cast<float>(e->dy_bh)},
                          static_cast<float>(e->gamma_deg / kRadToDeg)};
    std::array<GroundPose, 2> last = {pose_of(e->rest_left, false), pose_of(e->rest_right, false)};
    const std::array<GroundPose, 2> start = last;
    for (const FootMove& m : e->moves) {
      last[m.foot == stance::Foot::kLeft ? 0 : 1] = pose_of(m.to, false);
    }
    std::array<double, 6> r{};
    for (int f = 0; f < 2; ++f) {
      const GroundPose d = runtime::relative(runtime::compose(goal, start[f]), last[f]);
      r[3 * f] = d.position.x;
      r[3 * f + 1] = d.position.y;
      r[3 * f + 2] = d.heading_rad * kRadToDeg;
    }
    rows.push_back(r);
    rows.push_back({-r[3], r[4], -r[5], -r[0], r[1], -r[2]});  // mirrored: feet swapped
  }
  const int episodes = static_cast<int>(rows.size() / 2);
  if (episodes < std::max(2, aggregate_only ? settings.min_aggregate_count : 2)) return;
  Eigen::MatrixXd x(static_cast<Eigen::Index>(rows.size()), 6);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (int k = 0; k < 6; ++k) x(static_cast<Eigen::Index>(i), k) = rows[i][k];
  }
  const Eigen::RowVectorXd mean = x.colwise().mean();
  const Eigen::MatrixXd centred = x.rowwise() - mean;
  Eigen::MatrixXd cov = (centred.transpose() * centred) / static_cast<double>(x.rows() - 1);
  cov += 1e-12 * Eigen::MatrixXd::Identity(6, 6);
  const Eigen::MatrixXd l = cov.llt().matrixL();
  p.final_episodes = episodes;
  for (int k = 0; k < 6; ++k) p.final_mean[k] = mean(k);
  int at = 0;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c <= r; ++c) p.final_spread[at++] = l(r, c);
  }
}

}  // namespace

PlacementFit fit_placement(const SamplePointers& s, const FitSettings& settings,
                           bool aggregate_only) {
  PlacementFit p;
  p.wide_turn_deg = settings.placement_wide_turn_deg;
  runtime::PlacementModel frame;
  frame.wide_turn_deg = static_cast<float>(settings.placement_wide_turn_deg);
  std::vector<Canonical> all;
  all.reserve(s.size());
  for (const EpisodeSample* e : s) {
    if (e->moves.size() < 3) continue;
    Canonical c;
    const int why = canonical(*e, frame, c);
    if (why == 1) {
      ++p.not_alternating;
    } else if (why == 2) {
      ++p.turned_other_way;
    } else {
      all.push_back(std::move(c));
    }
  }
  const int need =
      std::max(settings.min_placement_episodes, aggregate_only ? settings.min_aggregate_count : 1);
  for (int count = 3; count <= 16; ++count) {
    std::vector<const Canonical*> eps;
    for (const Canonical& c : all) {
      if (static_cast<int>(c.moves.size()) == count) eps.push_back(&c);
    }
    if (static_cast<int>(eps.size()) < need) continue;
    p.episodes += static_cast<int>(eps.size());
    for (int move = 0; move + 2 < count; ++move)
      p.moves.push_back(fit_move(eps, count, move, settings));
  }
  fit_final(s, settings, aggregate_only, p);
  p.fitted = !p.moves.empty() || p.final_episodes > 0;
  return p;
}

}  // namespace holostep::model
