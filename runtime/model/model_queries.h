// What the planner asks of a stepping model (holostep.model/1, docs/model-format.md): the
// probabilities of the starting foot, the step count and the strategy for a target, the
// distributions of step timing and geometry, and the captured exemplars nearest a target.
//
// The model itself (runtime/model/stepping_model.h) is an immutable object made by the loader
// (model_loader.h); every query here is a pure function of it: no allocation, no I/O, safe from
// any number of threads at once.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "runtime/core/stepping_types.h"

namespace holostep::runtime {

class SteppingModel;

// A repositioning target as the analysis measures it (holostep.take/1 `target.dx_bh`,
// `target.dy_bh`, `gamma_deg`): the goal pelvis in the initial body frame (x right, y forward) in
// body heights, and the re-orientation in degrees, counter-clockwise, in (-180, 180].
struct ModelTarget {
  double dx_bh = 0.0;
  double dy_bh = 0.0;
  double gamma_deg = 0.0;
};

// Which of the model's sub-models answers: the population, or one subject.
inline constexpr int kPopulation = -1;
// Index of subject `id` in the model, or kPopulation when the model has no such subject.
int find_subject(const SteppingModel& model, std::string_view id);

// A distribution by its quantiles at kQuantileLevels (linear between them): what the runtime
// samples step statistics from (inverse CDF of a uniform draw) and reads medians of.
inline constexpr std::array<float, 9> kQuantileLevels = {0.0f,  0.05f, 0.1f,  0.25f, 0.5f,
                                                         0.75f, 0.9f,  0.95f, 1.0f};
struct Quantiles {
  std::array<float, 9> values{};
  int count = 0;  // samples behind it (0: a documented prior, no data)
};
// The value at cumulative probability u in [0, 1] (u is clamped; NaN gives the median).
float quantile_at(const Quantiles& q, float u);

// Step timing and geometry, per step kind (runtime/core/stepping_types.h) and over all steps.
// Lengths and widths are the move of the foot in the frame of the pelvis at its lift-off: length
// along the pelvis front, width across it, in body heights; heading change in degrees (signed,
// counter-clockwise). Durations in seconds.
struct StepStatistics {
  Quantiles swing_s;           // lift-off to touch-down of a foot
  Quantiles double_support_s;  // touch-down of one foot to lift-off of the other
  Quantiles first_lift_s;      // request start (rest) to the first lift-off: the weight shift
  Quantiles settle_s;          // last touch-down to rest
  std::array<Quantiles, kStepKindCount> length_bh;
  std::array<Quantiles, kStepKindCount> width_bh;
  std::array<Quantiles, kStepKindCount> heading_change_deg;
  std::array<int, kStepKindCount> kind_count{};
  Quantiles rest_foot_gap_bh;  // distance between the feet's reference points at rest
};

// The continuous features behind the strategy labels at a target, as mean and standard deviation
// (docs/model-format.md defines each as the analysis measures it).
struct Moments {
  float mean = 0.0f;
  float sd = 0.0f;
};
struct StrategyFeatures {
  Moments extra_rotation_deg;      // rotation beyond |gamma| over the episode
  Moments extra_distance_bh;       // pelvis path length beyond the straight line
  Moments mean_step_rotation_deg;  // mean |heading change| per foot move
  Moments step_length_bh;          // mean foot move length
  Moments first_step_share;        // share of the distance covered by the first move
};

// One captured episode's footprints in normalised form: poses in the episode's initial pelvis
// frame in body heights, times in seconds from the episode's first lift-off.
struct ExemplarFootprint {
  Foot foot = Foot::kLeft;
  float x_bh = 0.0f;
  float y_bh = 0.0f;
  float heading_rad = 0.0f;
  float lift_s = 0.0f;
  float land_s = 0.0f;
};
inline constexpr int kMaxExemplarFootprints = kMaxFootprints;
struct Exemplar {
  ModelTarget target;
  Foot starting_foot = Foot::kLeft;
  Strategy strategy = Strategy::kOther;
  int step_count = 0;  // == footprint_count
  // The feet at rest before the first move, in the initial pelvis frame (body heights).
  ExemplarFootprint start_left;
  ExemplarFootprint start_right;
  int footprint_count = 0;
  std::array<ExemplarFootprint, kMaxExemplarFootprints> footprints{};
  float first_lift_s = 0.0f;  // episode start (rest) to the first lift-off
  float settle_s = 0.0f;      // last touch-down to the end of the episode
};

// P(starting foot = left) by the model's runtime predictor (chosen by cross-validation; the
// plain per-bin QDA of the seed is kept in the model for the figures).
double predict_p_left(const SteppingModel& model, int subject, const ModelTarget& target);
// P(step count = c) for c = 0 .. kMaxStepCount into `p` (size kMaxStepCount + 1; sums to 1).
void predict_step_count(const SteppingModel& model, int subject, const ModelTarget& target,
                        std::span<double, kMaxStepCount + 1> p);
// The step count a prediction stands for: the most probable (the smaller of equals), which
// makes the exact rate highest; the planner may sample p instead.
int most_likely_step_count(std::span<const double, kMaxStepCount + 1> p);
// P(strategy) indexed by Strategy value (sums to 1).
std::array<double, kStrategyCount> predict_strategy(const SteppingModel& model, int subject,
                                                    const ModelTarget& target);
StrategyFeatures predict_strategy_features(const SteppingModel& model, int subject,
                                           const ModelTarget& target);
const StepStatistics& step_statistics(const SteppingModel& model, int subject);
// False when the target lies outside the data the sub-model was fitted on (the plan then says
// `extrapolated`); docs/model-format.md defines the coverage test.
bool covers(const SteppingModel& model, int subject, const ModelTarget& target);

// The exemplars (empty for a model fitted with --aggregate-only).
std::span<const Exemplar> exemplars(const SteppingModel& model);
// Indices of up to out.size() exemplars nearest `target` (distance documented in
// docs/model-format.md), nearest first, restricted to a starting foot and a step count when they
// are given (step_count 0 = any); returns how many were written.
int nearest_exemplars(const SteppingModel& model, const ModelTarget& target, const Foot* foot,
                      int step_count, std::span<int> out);

}  // namespace holostep::runtime
