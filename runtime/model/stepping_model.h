// The stepping model in memory (holostep.model/1, docs/model-format.md): a population sub-model,
// one sub-model per subject, and the captured exemplars. Made in three stages, as ozz makes a
// skeleton: the reader (model_json_reader.h) or a program fills a RawSteppingModel, ModelBuilder
// checks it and derives what the queries need, and the result is an immutable SteppingModel that
// the queries (model_queries.h) read from any number of threads.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "runtime/model/gamma_bins.h"
#include "runtime/model/model_error.h"
#include "runtime/model/model_queries.h"
#include "runtime/model/model_terms.h"
#include "runtime/model/placement_model.h"
#include "runtime/model/support_limits.h"
#include "runtime/model/target_grid.h"
#include "runtime/model/timing_model.h"

namespace holostep::runtime {

// ---- starting foot ---------------------------------------------------------------------------
// kSameSide: the foot on the target's side (same_side_foot, predictors.h) with probability
// p_same; kGrid: P(left) on a coarse grid of targets (a smoother's values at its nodes).
enum class FootPredictor : std::uint8_t { kPrior, kLogistic, kQda, kQdaShrunk, kSameSide, kGrid };

// One class of scikit-learn's QuadraticDiscriminantAnalysis over (dx_bh, dy_bh): priors_[k],
// means_[k], rotations_[k] (columns are the principal axes) and scalings_[k] (the regularised
// variances along them).
struct QdaClass {
  int count = 0;
  double prior = 0.0;
  std::array<double, 2> mean{};
  std::array<std::array<double, 2>, 2> rotation{};  // rotation[row][column]
  std::array<double, 2> scalings{};
};
// The plain QDA of one gamma bin; `fitted` false: the bin falls back to the prior (too few
// samples, or one class only; the file says which).
struct QdaBin {
  bool fitted = false;
  int count = 0;
  std::array<QdaClass, 2> classes{};  // [0] "left", [1] "right": np.unique order
};
// log P(left) / P(right) of a fitted bin at (dx, dy): sklearn's decision function with the
// classes swapped (d_left - d_right).
double qda_logit_left(const QdaBin& bin, double dx_bh, double dy_bh);

struct StartingFootModel {
  FootPredictor predictor = FootPredictor::kPrior;
  LinearForm logit;             // kLogistic: logit P(left) over the terms
  double prior_episodes = 0.0;  // kQdaShrunk: m in w = m / (n_bin + m), the prior's weight
  double reg_param = 0.0;       // the plain QDA's (informational: scalings are already shrunk)
  std::array<QdaBin, kGammaBinCount> qda{};
  double p_same = 0.5;  // kSameSide
  TargetGrid grid;      // kGrid: width 1, P(left)
};

// ---- step count ------------------------------------------------------------------------------
// kGrid: per node the weights of `classes` (a smoother's distribution at the node, normalised
// after interpolation).
enum class CountPredictor : std::uint8_t { kPrior, kPerBin, kKnn, kMultinomial, kGrid };
using CountDistribution = std::array<double, kMaxStepCount + 1>;

struct KnnPoint {
  double dx_bh = 0.0;
  double dy_bh = 0.0;
  double gamma_rad = 0.0;
  int count = 0;
  double cos_g = 1.0;  // derived by the builder
  double sin_g = 0.0;
};
// Neighbours a k-nearest-neighbour query may use (the query keeps them on the stack).
inline constexpr int kMaxKnnNeighbours = 32;
struct StepCountModel {
  CountPredictor predictor = CountPredictor::kPrior;
  std::array<CountDistribution, kGammaBinCount> per_bin{};  // kPerBin
  int knn_k = 0;                                            // kKnn
  double knn_gamma_scale_bh = 0.0;
  std::vector<KnnPoint> knn_points;
  int class_count = 0;  // kMultinomial: softmax over these counts; kGrid: the grid's counts
  std::array<int, kMaxStepCount + 1> classes{};
  std::array<LinearForm, kMaxStepCount + 1> class_score{};
  TargetGrid grid;  // kGrid: width class_count
};

// ---- strategy --------------------------------------------------------------------------------
// kGrid: per node the weights of the three strategies (normalised after interpolation).
enum class StrategyPredictor : std::uint8_t { kPrior, kPerBin, kSoftmax, kGrid };
using StrategyDistribution = std::array<double, kStrategyCount>;
struct StrategyModel {
  StrategyPredictor predictor = StrategyPredictor::kPrior;
  // The analysis labels a take "other" below this translation (a turn in place); the prior
  // answers so there. (The fitted predictors learn it: the label measures the translation over
  // the movement, the target between the rests' mean poses, so the two disagree near it.)
  double turn_in_place_bh = 0.1;
  std::array<StrategyDistribution, kGammaBinCount> per_bin{};            // kPerBin
  std::array<LinearForm, kStrategyCount> score{};                        // kSoftmax
  std::array<std::array<int, kStrategyCount>, kGammaBinCount> counts{};  // observed labels
  TargetGrid grid;                                                       // kGrid: width 3
};

// ---- strategy features -----------------------------------------------------------------------
enum class StrategyFeature : std::uint8_t {
  kExtraRotationDeg = 0,
  kExtraDistanceBh,
  kMeanStepRotationDeg,
  kStepLengthBh,
  kFirstStepShare,
};
inline constexpr int kStrategyFeatureCount = 5;
const char* to_string(StrategyFeature f);
struct FeatureModel {
  bool fitted = false;  // false: the documented prior
  LinearForm mean;
  std::array<double, kGammaBinCount> sd_by_bin{};
};
using StrategyFeatureModels = std::array<FeatureModel, kStrategyFeatureCount>;

// ---- coverage --------------------------------------------------------------------------------
inline constexpr int kMaxCoverageRings = 8;
inline constexpr int kMaxCoverageSectors = 16;
// Counts of fitted targets per (gamma bin, distance ring, bearing sector); a target is covered
// when the cells within `neighbourhood` of its own (circular in bin and sector) hold at least
// `min_count` of them and it lies inside the outer ring. The innermost ring is one cell (bearing
// means nothing there): its count is repeated in every sector.
struct Coverage {
  int ring_count = 0;
  std::array<double, kMaxCoverageRings> ring_outer_bh{};
  int sector_count = 0;
  int neighbourhood = 1;
  int min_count = 1;
  using Cells = std::array<std::array<std::array<int, kMaxCoverageSectors>, kMaxCoverageRings>,
                           kGammaBinCount>;
  Cells counts{};
  Cells covered{};  // derived by the builder: 1 where the neighbourhood holds min_count
};

// ---- one sub-model ---------------------------------------------------------------------------
struct SubModel {
  std::string id;  // subject id; "" for the population
  int episodes = 0;
  StartingFootModel starting_foot;
  StepCountModel step_count;
  StrategyModel strategy;
  StrategyFeatureModels strategy_features{};
  StepStatistics step_statistics;
  Coverage coverage;
  SupportLimits limits;      // the support poses' extremes (runtime/model/support_limits.h)
  PlacementModel placement;  // footprints by count and move (placement_model.h)
  TimingModel timing;        // swing and double-support durations (timing_model.h)
};

struct ModelProvenance {
  std::string holostep_version;
  std::string created_by;
  std::string note;
  int episode_count = 0;
};

// What the reader fills (or a program, for tests); nothing is checked yet.
struct RawSteppingModel {
  SubModel population;
  std::vector<SubModel> subjects;
  std::vector<Exemplar> exemplars;
  std::vector<std::string> exemplar_takes;     // beside `exemplars`, one each
  std::vector<std::string> exemplar_subjects;  // beside `exemplars`, one each
  double exemplar_gamma_scale_bh = 0.2;
  ModelProvenance provenance;
};

class SteppingModel {
 public:
  // subject in [0, subject_count()) or kPopulation; anything else answers as the population.
  const SubModel& sub_model(int subject) const {
    return subject >= 0 && subject < static_cast<int>(subjects_.size()) ? subjects_[subject]
                                                                        : population_;
  }
  int subject_count() const { return static_cast<int>(subjects_.size()); }
  std::span<const Exemplar> exemplar_list() const { return exemplars_; }
  const std::string& exemplar_take(int i) const { return exemplar_takes_[i]; }
  const std::string& exemplar_subject(int i) const { return exemplar_subjects_[i]; }
  double exemplar_gamma_scale_bh() const { return exemplar_gamma_scale_bh_; }
  const ModelProvenance& provenance() const { return provenance_; }
  std::span<const KnnPoint> exemplar_keys() const { return exemplar_keys_; }

 private:
  friend class ModelBuilder;
  SteppingModel() = default;
  SubModel population_;
  std::vector<SubModel> subjects_;
  std::vector<Exemplar> exemplars_;
  std::vector<std::string> exemplar_takes_;
  std::vector<std::string> exemplar_subjects_;
  std::vector<KnnPoint> exemplar_keys_;  // each exemplar's target, for nearest_exemplars
  double exemplar_gamma_scale_bh_ = 0.2;
  ModelProvenance provenance_;
};

// Checks a raw model (probabilities, orderings, capacities; errors name the file's field) and
// makes the immutable model.
class ModelBuilder {
 public:
  // `file` names the source in errors.
  ModelResult<std::shared_ptr<const SteppingModel>> Build(RawSteppingModel raw,
                                                          const std::string& file) const;
};

}  // namespace holostep::runtime
