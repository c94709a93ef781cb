// The smoothing candidates of every head: k nearest targets and kernel-weighted means over
// (dx, dy, gamma), each evaluated at the nodes of a coarse grid (runtime/model/target_grid.h), so
// that the model holds the grid's values and never a fitted target; the fit scores the grid as
// the runtime reads it (quantised to the file's unit, interpolated by runtime::grid_values).
//
// Distance between targets: d^2 = ddx^2 + ddy^2 + s^2 ((d cos gamma)^2 + (d sin gamma)^2), s the
// gamma scale in body heights (as the kNN of holostep.model/1). At a node, the share of class c:
// (sum_i w_i [y_i = c] + a pi_c) / (sum_i w_i + a), pi the training shares and a the pseudo-count;
// kNN: w = 1 for the k nearest (ties: the earlier episode); kernel: w = exp(-d^2 / (2 h^2)).
// Aggregate-only data: no node may stand for fewer than min_aggregate_count episodes, so kNN with
// a smaller k is not storable and a kernel node whose effective count (sum w)^2 / sum w^2 is
// smaller holds the training shares.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "analysis/model/fit_settings.h"
#include "analysis/model/head_fits.h"
#include "runtime/model/target_grid.h"

namespace holostep::model {

struct SmootherSpec {
  enum class Kind { kKnn, kKernel } kind = Kind::kKnn;
  int k = 0;                    // kKnn
  double bandwidth_bh = 0.0;    // kKernel: h
  double gamma_scale_bh = 0.0;  // s
  std::string name() const;     // "knn k 10 gamma_scale_bh 0.2", "kernel h 0.1 gamma_scale_bh 0.2"
  const char* family() const { return kind == Kind::kKnn ? "knn" : "kernel"; }
};

// The candidates of FitSettings, simplest first within each kind (the widest neighbourhoods).
std::vector<SmootherSpec> smoother_specs(const FitSettings& settings);
// False for a spec the model may not hold for aggregate-only data.
bool smoother_storable(const SmootherSpec& spec, const FitSettings& settings, bool aggregate_only);

// The grid's nodes (values empty): the samples' dx, dy extent at settings.grid_step_bh (coarser
// when the extent needs more than the format's nodes per axis), gamma every 45 degrees.
runtime::TargetGrid grid_frame(const Samples& s, const FitSettings& settings);

// The kNN lists of a fold: for every node and kNN gamma scale, the kmax nearest training
// targets (positions in `train`), nearest first. They depend on the targets only, so every head
// of a fit shares them (NeighbourCache).
struct NeighbourLists {
  std::vector<double> scales;
  int kmax = 0;
  std::vector<int> lists;  // [(node * scales.size() + scale) * kmax + j]
};
NeighbourLists neighbour_lists(const std::vector<SmootherSpec>& specs,
                               const runtime::TargetGrid& frame, const Samples& s,
                               const std::vector<int>& train);
// Per fold key (the selection's fold index; -1 is every episode), computed on first use.
class NeighbourCache {
 public:
  const NeighbourLists& lists(int key, const std::vector<SmootherSpec>& specs,
                              const runtime::TargetGrid& frame, const Samples& s,
                              const std::vector<int>& train);

 private:
  std::map<int, NeighbourLists> lists_;
};

// For each spec, the grid of class shares (width = classes) smoothed from the `train` rows of
// `s` with labels[i] in [0, classes) for sample i, quantised to settings.grid_unit; `lists`
// (optional) are that fold's kNN lists.
std::vector<runtime::TargetGrid> smooth_grids(const std::vector<SmootherSpec>& specs,
                                              const runtime::TargetGrid& frame, const Samples& s,
                                              const std::vector<int>& labels, int classes,
                                              const std::vector<int>& train,
                                              const FitSettings& settings, bool aggregate_only,
                                              const NeighbourLists* lists = nullptr);

// A share grid's first class only (the starting foot's P(left)).
runtime::TargetGrid first_class(const runtime::TargetGrid& shares);

}  // namespace holostep::model
