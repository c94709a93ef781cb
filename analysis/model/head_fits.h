// The fit of each head of a sub-model, each chosen among its candidates by repeated K-fold
// cross-validation (model_fit.cpp calls them; one file per head).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "analysis/model/model_fit.h"

namespace holostep::model {

using Samples = std::vector<const EpisodeSample*>;

// Terms of every sample, one row each (all kTermCount columns).
Eigen::MatrixXd term_matrix(const Samples& s);
// The columns `terms` of rows `rows` of a term matrix.
Eigen::MatrixXd design(const Eigen::MatrixXd& terms, const std::vector<int>& rows,
                       const TermSet& set);

// The heads share `near` (the smoothers' kNN lists per selection fold, target_smoothers.h).
class NeighbourCache;
FootHead fit_foot_head(const Samples& s, const Eigen::MatrixXd& terms, const FitSettings& settings,
                       bool aggregate_only, NeighbourCache& near);
CountHead fit_count_head(const Samples& s, const Eigen::MatrixXd& terms,
                         const FitSettings& settings, bool aggregate_only, NeighbourCache& near);
StrategyHead fit_strategy_head(const Samples& s, const Eigen::MatrixXd& terms,
                               const FitSettings& settings, bool aggregate_only,
                               NeighbourCache& near);
FeatureHead fit_feature_head(const Samples& s, const Eigen::MatrixXd& terms, int feature,
                             const FitSettings& settings, bool aggregate_only);
StatisticsFit fit_statistics(const Samples& s, const FitSettings& settings, bool aggregate_only);
CoverageFit fit_coverage(const Samples& s, const FitSettings& settings);

// Quantiles at the format's levels (linear interpolation between order statistics, numpy's
// default); count 0 when fewer than `min_count` values.
QuantileSummary summarise(std::vector<double> values, int min_count);

}  // namespace holostep::model
