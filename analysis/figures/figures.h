// The figures of `holostep figures` (docs/figures.md), each an SVG document as a string: the
// seed's population figures (Boulic et al. CASA 2016; Pisupati et al. 2014) drawn from the
// episodes of FigureData, and the per-take figure. Each element that stands for a datum carries
// its value in data-* attributes (data-steps, data-p, ...) so tests can check the drawing
// against the data.
#pragma once

#include <array>
#include <string>

#include "analysis/figures/criteria_csv.h"
#include "analysis/figures/figure_data.h"
#include "analysis/model/take_reader.h"
#include "runtime/model/stepping_model.h"

namespace holostep::figures {

// Percentage of episodes that start with the left foot, per re-orientation bin and per target
// distance ring and side, with Wilson 95% intervals.
std::string left_foot_figure(const FigureData& data);

// Per bin, the Voronoi cells of the episodes' targets coloured by step count.
std::string step_count_voronoi_figure(const FigureData& data);

// Per bin, the Voronoi cells of the targets coloured by strategy label.
std::string strategy_map_figure(const FigureData& data);

// The probability levels of the QDA contours and their logits ln(p / (1 - p)).
inline constexpr std::array<double, 5> kQdaContourLevels = {0.2, 0.4, 0.5, 0.6, 0.8};
// Grid the QDA logit is sampled on before marching squares (per side of a panel).
inline constexpr std::size_t kQdaGridPoints = 161;

struct ModelInfo {
  std::string source;      // the model file (or "built-in default model")
  std::string provenance;  // created_by / episodes, for the notes
  const runtime::StartingFootModel* starting_foot = nullptr;  // the population's
  std::array<std::string, 8> bin_notes;  // why a bin's QDA is not fitted (the file's reason)
};

// Per bin, each episode's starting foot at its target and the model's plain QDA probability
// contours P(left) = 0.2, 0.4, 0.5, 0.6, 0.8.
std::string starting_foot_qda_figure(const FigureData& data, const ModelInfo& model);

struct TakeFigureInput {
  const model::TakeRecord* record = nullptr;
  const CriteriaTable* criteria = nullptr;  // null: not available, `criteria_note` says why
  std::string criteria_note;
  std::string criteria_path;  // where it was read from (or looked for)
  double threshold_per480 = 0.0002;
};

// One take: its footprints in order (foot outlines at each stance's pose, numbered, left and
// right coloured, pelvis start and goal) and both feet's criteria over time with the threshold
// and the stance intervals.
std::string take_figure(const TakeFigureInput& input);

}  // namespace holostep::figures
