#include "runtime/model/stepping_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace holostep::runtime {
namespace {

constexpr double kSumTolerance = 1e-6;

struct Check {
  const std::string& file;
  std::optional<ModelError> error;
  void fail(const std::string& field, const std::string& reason) {
    if (!error) error = ModelError{file, field, reason};
  }
};

template <class Array>
double sum_of(const Array& a) {
  double s = 0.0;
  for (double v : a) s += v;
  return s;
}

std::string sum_text(double s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "probabilities sum to %.9g, not 1", s);
  return buf;
}

int circular_distance(int a, int b, int n) {
  const int d = a > b ? a - b : b - a;
  return d < n - d ? d : n - d;
}

std::string bin_path(const std::string& head, int b) {
  return head + "[" + std::to_string(b) + "]";
}

// A grid holds width values per node; a distribution's node needs some weight (the queries
// normalise after interpolating).
void check_grid(const TargetGrid& g, int width, bool distribution, const std::string& path,
                Check& check) {
  if (g.nx < 1 || g.ny < 1 || g.gamma_nodes < 1 || g.nx > kMaxGridNodesPerAxis ||
      g.ny > kMaxGridNodesPerAxis || g.gamma_nodes > kMaxGridGammaNodes) {
    check.fail(path, "node counts outside the format's capacity");
    return;
  }
  if (g.width != width || width < 1 || width > kMaxGridWidth) {
    check.fail(path, "holds " + std::to_string(g.width) + " values per node, expected " +
                         std::to_string(width));
    return;
  }
  if (g.values.size() != g.node_count() * static_cast<std::size_t>(width)) {
    check.fail(path + ".values", "has " + std::to_string(g.values.size()) + " values, expected " +
                                     std::to_string(g.node_count() * width));
    return;
  }
  if (!distribution) return;
  for (std::size_t n = 0; n < g.node_count(); ++n) {
    double sum = 0.0;
    for (int v = 0; v < width; ++v) sum += g.values[n * width + v];
    if (!(sum > 0.0)) {
      check.fail(path + ".values", "node " + std::to_string(n) + " has no weight");
      return;
    }
  }
}

void check_sub_model(SubModel& m, const std::string& path, Check& check) {
  const StartingFootModel& f = m.starting_foot;
  if (f.predictor == FootPredictor::kGrid) {
    check_grid(f.grid, 1, false, path + ".starting_foot.predictor.grid", check);
  }
  for (int b = 0; b < kGammaBinCount; ++b) {
    const QdaBin& q = f.qda[b];
    if (!q.fitted) continue;
    const double s = q.classes[0].prior + q.classes[1].prior;
    if (std::fabs(s - 1.0) > kSumTolerance) {
      check.fail(bin_path(path + ".starting_foot.qda.bins", b) + ".classes",
                 "priors " + sum_text(s));
    }
  }
  StepCountModel& c = m.step_count;
  const std::string cp = path + ".step_count.predictor";
  if (c.predictor == CountPredictor::kPerBin) {
    for (int b = 0; b < kGammaBinCount; ++b) {
      const double s = sum_of(c.per_bin[b]);
      if (std::fabs(s - 1.0) > kSumTolerance)
        check.fail(bin_path(cp + ".bins", b) + ".p", sum_text(s));
    }
  } else if (c.predictor == CountPredictor::kKnn) {
    if (c.knn_k < 1 || c.knn_k > kMaxKnnNeighbours) {
      check.fail(cp + ".k", "outside 1.." + std::to_string(kMaxKnnNeighbours));
    }
    if (c.knn_k > static_cast<int>(c.knn_points.size())) {
      check.fail(cp + ".k", "larger than the number of points");
    }
    for (KnnPoint& p : c.knn_points) {
      p.cos_g = std::cos(p.gamma_rad);
      p.sin_g = std::sin(p.gamma_rad);
    }
  } else if (c.predictor == CountPredictor::kMultinomial) {
    if (c.class_count < 1) check.fail(cp + ".counts", "empty");
  } else if (c.predictor == CountPredictor::kGrid) {
    check_grid(c.grid, c.class_count, true, cp + ".grid", check);
  }
  const StrategyModel& s = m.strategy;
  if (s.predictor == StrategyPredictor::kPerBin) {
    for (int b = 0; b < kGammaBinCount; ++b) {
      const double t = sum_of(s.per_bin[b]);
      if (std::fabs(t - 1.0) > kSumTolerance) {
        check.fail(bin_path(path + ".strategy.predictor.bins", b), sum_text(t));
      }
    }
  } else if (s.predictor == StrategyPredictor::kGrid) {
    check_grid(s.grid, kStrategyCount, true, path + ".strategy.predictor.grid", check);
  }
  // Placement: each (count, move) once; indexed so that a plan finds its moves by lookup.
  PlacementModel& pl = m.placement;
  for (auto& row : pl.index) row.fill(-1);
  for (std::size_t i = 0; i < pl.moves.size(); ++i) {
    const MovePlacement& mv = pl.moves[i];
    int& slot = pl.index[mv.count][mv.move];
    if (slot >= 0) {
      check.fail(path + ".placement.moves[" + std::to_string(i) + "]",
                 "count " + std::to_string(mv.count) + " move " + std::to_string(mv.move) +
                     " is given twice");
    }
    slot = static_cast<int>(i);
  }
  // Coverage: a cell is covered when its neighbourhood (circular in bin and sector) holds
  // min_count targets; derived once here so that covers() is a lookup.
  Coverage& v = m.coverage;
  if (v.ring_count < 0 || v.ring_count > kMaxCoverageRings || v.sector_count < 0 ||
      v.sector_count > kMaxCoverageSectors) {
    check.fail(path + ".coverage", "ring or sector count outside the format's capacity");
    return;
  }
  const int n = v.neighbourhood;
  for (int b = 0; b < kGammaBinCount; ++b) {
    for (int r = 0; r < v.ring_count; ++r) {
      for (int sec = 0; sec < v.sector_count; ++sec) {
        long total = 0;
        for (int bb = 0; bb < kGammaBinCount; ++bb) {
          if (circular_distance(b, bb, kGammaBinCount) > n) continue;
          for (int rr = std::max(0, r - n); rr <= std::min(v.ring_count - 1, r + n); ++rr) {
            for (int ss = 0; ss < v.sector_count; ++ss) {
              if (circular_distance(sec, ss, v.sector_count) <= n) total += v.counts[bb][rr][ss];
            }
          }
        }
        v.covered[b][r][sec] = total >= v.min_count ? 1 : 0;
      }
    }
  }
}

}  // namespace

const char* to_string(StrategyFeature f) {
  switch (f) {
    case StrategyFeature::kExtraRotationDeg:
      return "extra_rotation_deg";
    case StrategyFeature::kExtraDistanceBh:
      return "extra_distance_bh";
    case StrategyFeature::kMeanStepRotationDeg:
      return "mean_step_rotation_deg";
    case StrategyFeature::kStepLengthBh:
      return "step_length_bh";
    case StrategyFeature::kFirstStepShare:
      return "first_step_share";
  }
  return "?";
}

ModelResult<std::shared_ptr<const SteppingModel>> ModelBuilder::Build(
    RawSteppingModel raw, const std::string& file) const {
  Check check{file, std::nullopt};
  check_sub_model(raw.population, "population", check);
  for (std::size_t s = 0; s < raw.subjects.size(); ++s) {
    check_sub_model(raw.subjects[s], "subjects[" + std::to_string(s) + "]", check);
    for (std::size_t t = 0; t < s; ++t) {
      if (raw.subjects[t].id == raw.subjects[s].id) {
        check.fail("subjects[" + std::to_string(s) + "].id",
                   "'" + raw.subjects[s].id + "' is given twice");
      }
    }
  }
  if (raw.exemplar_takes.size() != raw.exemplars.size() ||
      raw.exemplar_subjects.size() != raw.exemplars.size()) {
    check.fail("exemplars.items", "each exemplar needs its take and subject");
  }
  for (std::size_t i = 0; i < raw.exemplars.size(); ++i) {
    const Exemplar& e = raw.exemplars[i];
    const std::string ip = "exemplars.items[" + std::to_string(i) + "]";
    if (e.footprint_count < 1 || e.footprint_count > kMaxExemplarFootprints) {
      check.fail(ip + ".moves", "move count outside 1.." + std::to_string(kMaxExemplarFootprints));
      continue;
    }
    for (int m = 1; m < e.footprint_count; ++m) {
      if (e.footprints[m].lift_s < e.footprints[m - 1].lift_s) {
        check.fail(ip + ".moves[" + std::to_string(m) + "]", "lifts before the previous move");
      }
    }
  }
  if (check.error) return *check.error;

  auto model = std::shared_ptr<SteppingModel>(new SteppingModel());
  model->population_ = std::move(raw.population);
  model->subjects_ = std::move(raw.subjects);
  model->exemplars_ = std::move(raw.exemplars);
  model->exemplar_takes_ = std::move(raw.exemplar_takes);
  model->exemplar_subjects_ = std::move(raw.exemplar_subjects);
  model->exemplar_gamma_scale_bh_ = raw.exemplar_gamma_scale_bh;
  model->provenance_ = std::move(raw.provenance);
  model->exemplar_keys_.reserve(model->exemplars_.size());
  for (const Exemplar& e : model->exemplars_) {
    KnnPoint k;
    k.dx_bh = e.target.dx_bh;
    k.dy_bh = e.target.dy_bh;
    k.gamma_rad = e.target.gamma_deg * 3.14159265358979323846 / 180.0;
    k.cos_g = std::cos(k.gamma_rad);
    k.sin_g = std::sin(k.gamma_rad);
    k.count = e.step_count;
    model->exemplar_keys_.push_back(k);
  }
  return std::shared_ptr<const SteppingModel>(std::move(model));
}

}  // namespace holostep::runtime
