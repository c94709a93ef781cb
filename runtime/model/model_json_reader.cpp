#include "runtime/model/model_json_reader.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "runtime/model/model_priors.h"

namespace holostep::runtime {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

// Inside the reader a bad field ends the read by this exception; read_model_json turns it into a
// ModelError, so nothing escapes.
struct FieldError {
  std::string field;
  std::string reason;
};

[[noreturn]] void fail(const std::string& path, std::string reason) {
  throw FieldError{path, std::move(reason)};
}

std::string num_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string at(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}
std::string at(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

const json& member(const json& obj, std::string_view key, const std::string& path) {
  if (!obj.is_object()) fail(path, "not an object");
  const auto it = obj.find(key);
  if (it == obj.end()) fail(at(path, key), "missing");
  return *it;
}

const json* optional_member(const json& obj, std::string_view key, const std::string& path) {
  if (!obj.is_object()) fail(path, "not an object");
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

double number(const json& j, const std::string& path, double lo, double hi) {
  if (!j.is_number()) fail(path, "not a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(path, "not finite");
  if (v < lo) fail(path, num_text(v) + " is below " + num_text(lo));
  if (v > hi) fail(path, num_text(v) + " is above " + num_text(hi));
  return v;
}

double number(const json& obj, std::string_view key, const std::string& path, double lo,
              double hi) {
  return number(member(obj, key, path), at(path, key), lo, hi);
}

int integer(const json& j, const std::string& path, long lo, long hi) {
  if (!j.is_number_integer()) {
    if (j.is_number_float()) {
      const double v = j.get<double>();
      if (!std::isfinite(v) || v != std::floor(v)) fail(path, "not an integer");
      if (v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
        fail(path, num_text(v) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
      }
      return static_cast<int>(v);
    }
    fail(path, "not an integer");
  }
  if (j.is_number_unsigned() && j.get<unsigned long long>() > static_cast<unsigned long long>(hi)) {
    fail(path, "is above " + std::to_string(hi));
  }
  const long long v = j.get<long long>();
  if (v < lo || v > hi) {
    fail(path, std::to_string(v) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  return static_cast<int>(v);
}

int integer(const json& obj, std::string_view key, const std::string& path, long lo, long hi) {
  return integer(member(obj, key, path), at(path, key), lo, hi);
}

const std::string& text(const json& j, const std::string& path) {
  if (!j.is_string()) fail(path, "not a string");
  return j.get_ref<const std::string&>();
}

const json& array(const json& j, const std::string& path, std::size_t min_size,
                  std::size_t max_size) {
  if (!j.is_array()) fail(path, "not an array");
  if (j.size() < min_size || j.size() > max_size) {
    fail(path,
         "has " + std::to_string(j.size()) + " elements, expected " +
             (min_size == max_size ? std::to_string(min_size)
                                   : std::to_string(min_size) + ".." + std::to_string(max_size)));
  }
  return j;
}

const json& array(const json& obj, std::string_view key, const std::string& path,
                  std::size_t min_size, std::size_t max_size) {
  return array(member(obj, key, path), at(path, key), min_size, max_size);
}

constexpr double kHuge = 1e12;  // bound on coefficients: anything larger is a broken fit

// {"terms": [names], "coef": [numbers]} (or the coefficient array given by `coef` when the
// terms are shared by several forms).
LinearForm linear_form(const json& terms, const std::string& terms_path, const json& coef,
                       const std::string& coef_path) {
  array(terms, terms_path, 1, kTermCount);
  array(coef, coef_path, terms.size(), terms.size());
  LinearForm f;
  std::array<bool, kTermCount> seen{};
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const std::string& name = text(terms[i], at(terms_path, i));
    const auto t = term_from_name(name);
    if (!t) fail(at(terms_path, i), "unknown term '" + name + "'");
    const int k = static_cast<int>(*t);
    if (seen[k]) fail(at(terms_path, i), "term '" + name + "' given twice");
    seen[k] = true;
    f.coef[k] = number(coef[i], at(coef_path, i), -kHuge, kHuge);
  }
  return f;
}

std::array<double, 2> pair(const json& j, const std::string& path, double lo, double hi) {
  array(j, path, 2, 2);
  return {number(j[0], at(path, 0), lo, hi), number(j[1], at(path, 1), lo, hi)};
}

// ---- grids -----------------------------------------------------------------------------------

// {"dx0_bh", "dy0_bh", "step_bh", "nx", "ny", "gamma_nodes", "unit", "values": [integers]}:
// `width` values per node, each a weight (or a probability) in [0, 1] once times the unit.
TargetGrid target_grid(const json& j, const std::string& path, int width) {
  TargetGrid g;
  g.dx0_bh = number(j, "dx0_bh", path, -100.0, 100.0);
  g.dy0_bh = number(j, "dy0_bh", path, -100.0, 100.0);
  g.step_bh = number(j, "step_bh", path, 1e-3, 100.0);
  g.nx = integer(j, "nx", path, 1, kMaxGridNodesPerAxis);
  g.ny = integer(j, "ny", path, 1, kMaxGridNodesPerAxis);
  g.gamma_nodes = integer(j, "gamma_nodes", path, 1, kMaxGridGammaNodes);
  g.width = width;
  const double unit = number(j, "unit", path, 1e-9, 1.0);
  const std::size_t n = g.node_count() * static_cast<std::size_t>(width);
  const json& values = array(j, "values", path, n, n);
  g.values.resize(n);
  const double top = 1.0 / unit;
  for (std::size_t i = 0; i < n; ++i) {
    g.values[i] = number(values[i], at(at(path, "values"), i), 0.0, top * (1.0 + 1e-9)) * unit;
  }
  return g;
}

// ---- starting foot ---------------------------------------------------------------------------

QdaBin qda_bin(const json& j, const std::string& path) {
  QdaBin b;
  b.count = integer(j, "count", path, 0, 100000000);
  const json& fitted = member(j, "fitted", path);
  if (!fitted.is_boolean()) fail(at(path, "fitted"), "not true or false");
  b.fitted = fitted.get<bool>();
  if (!b.fitted) {
    text(member(j, "reason", path), at(path, "reason"));
    return b;
  }
  const json& classes = array(j, "classes", path, 2, 2);
  const char* labels[2] = {"left", "right"};
  for (int k = 0; k < 2; ++k) {
    const std::string p = at(at(path, "classes"), k);
    const json& c = classes[k];
    if (text(member(c, "label", p), at(p, "label")) != labels[k]) {
      fail(at(p, "label"), std::string("expected \"") + labels[k] + "\" (np.unique order)");
    }
    QdaClass& q = b.classes[k];
    q.count = integer(c, "count", p, 2, 100000000);
    q.prior = number(c, "prior", p, 1e-12, 1.0);
    q.mean = pair(member(c, "mean", p), at(p, "mean"), -kHuge, kHuge);
    const json& rot = array(c, "rotation", p, 2, 2);
    for (int r = 0; r < 2; ++r) {
      const auto row = pair(rot[r], at(at(p, "rotation"), r), -1.0 - 1e-9, 1.0 + 1e-9);
      q.rotation[r] = row;
    }
    q.scalings = pair(member(c, "scalings", p), at(p, "scalings"), 1e-300, kHuge);
    if (q.scalings[0] <= 0.0 || q.scalings[1] <= 0.0) fail(at(p, "scalings"), "not positive");
  }
  if (b.classes[0].count + b.classes[1].count != b.count) {
    fail(at(path, "count"), "differs from the sum of the classes' counts");
  }
  return b;
}

StartingFootModel starting_foot(const json& j, const std::string& path) {
  StartingFootModel m;
  const json& qda = member(j, "qda", path);
  const std::string qp = at(path, "qda");
  m.reg_param = number(qda, "reg_param", qp, 0.0, 1.0);
  const json& bins = array(qda, "bins", qp, kGammaBinCount, kGammaBinCount);
  for (int b = 0; b < kGammaBinCount; ++b) m.qda[b] = qda_bin(bins[b], at(at(qp, "bins"), b));

  const std::string pp = at(path, "predictor");
  const json& p = member(j, "predictor", path);
  const std::string& kind = text(member(p, "kind", pp), at(pp, "kind"));
  if (kind == "prior") {
    m.predictor = FootPredictor::kPrior;
  } else if (kind == "logistic") {
    m.predictor = FootPredictor::kLogistic;
    m.logit =
        linear_form(member(p, "terms", pp), at(pp, "terms"), member(p, "coef", pp), at(pp, "coef"));
  } else if (kind == "qda") {
    m.predictor = FootPredictor::kQda;
  } else if (kind == "qda_shrunk") {
    m.predictor = FootPredictor::kQdaShrunk;
    m.prior_episodes = number(p, "prior_episodes", pp, 0.0, 1e9);
  } else if (kind == "same_side") {
    m.predictor = FootPredictor::kSameSide;
    m.p_same = number(p, "p_same", pp, 0.0, 1.0);
  } else if (kind == "grid") {
    m.predictor = FootPredictor::kGrid;
    m.grid = target_grid(member(p, "grid", pp), at(pp, "grid"), 1);
  } else {
    fail(at(pp, "kind"),
         "unknown predictor '" + kind + "' (prior, logistic, qda, qda_shrunk, same_side, grid)");
  }
  return m;
}

// ---- step count ------------------------------------------------------------------------------

CountDistribution count_distribution(const json& j, const std::string& path) {
  if (!j.is_object() || j.empty()) fail(path, "not an object of count: probability");
  CountDistribution d{};
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string p = at(path, it.key());
    int c = -1;
    if (it.key().empty() || it.key().size() > 2 ||
        it.key().find_first_not_of("0123456789") != std::string::npos) {
      fail(p, "key is not a step count");
    }
    c = std::stoi(it.key());
    if (c > kMaxStepCount) fail(p, "step count above " + std::to_string(kMaxStepCount));
    d[c] = number(it.value(), p, 0.0, 1.0);
  }
  return d;
}

StepCountModel step_count(const json& j, const std::string& path) {
  StepCountModel m;
  const std::string pp = at(path, "predictor");
  const json& p = member(j, "predictor", path);
  const std::string& kind = text(member(p, "kind", pp), at(pp, "kind"));
  if (kind == "prior") {
    m.predictor = CountPredictor::kPrior;
  } else if (kind == "per_bin") {
    m.predictor = CountPredictor::kPerBin;
    const json& bins = array(p, "bins", pp, kGammaBinCount, kGammaBinCount);
    for (int b = 0; b < kGammaBinCount; ++b) {
      const std::string bp = at(at(pp, "bins"), b);
      m.per_bin[b] = count_distribution(member(bins[b], "p", bp), at(bp, "p"));
    }
  } else if (kind == "knn") {
    m.predictor = CountPredictor::kKnn;
    m.knn_k = integer(p, "k", pp, 1, kMaxKnnNeighbours);
    m.knn_gamma_scale_bh = number(p, "gamma_scale_bh", pp, 0.0, 100.0);
    const double pos = number(p, "position_unit_bh", pp, 1e-9, 1.0);
    const double head = number(p, "heading_unit_deg", pp, 1e-9, 360.0);
    const json& pts = array(p, "points", pp, 1, 10000000);
    m.knn_points.reserve(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::string q = at(at(pp, "points"), i);
      array(pts[i], q, 4, 4);
      KnnPoint k;
      k.dx_bh = number(pts[i][0], at(q, 0), -1e9, 1e9) * pos;
      k.dy_bh = number(pts[i][1], at(q, 1), -1e9, 1e9) * pos;
      const double g = number(pts[i][2], at(q, 2), -1e9, 1e9) * head;
      if (std::fabs(k.dx_bh) > 100.0 || std::fabs(k.dy_bh) > 100.0) fail(q, "too far");
      if (g <= -180.0 - 1e-6 || g > 180.0 + 1e-6) fail(at(q, 2), "gamma outside (-180, 180]");
      k.gamma_rad = g * kPi / 180.0;
      k.count = integer(pts[i][3], at(q, 3), 0, kMaxStepCount);
      m.knn_points.push_back(k);
    }
  } else if (kind == "multinomial") {
    m.predictor = CountPredictor::kMultinomial;
    const json& counts = array(p, "counts", pp, 1, kMaxStepCount + 1);
    const json& coef = array(p, "coef", pp, counts.size(), counts.size());
    m.class_count = static_cast<int>(counts.size());
    for (std::size_t i = 0; i < counts.size(); ++i) {
      m.classes[i] = integer(counts[i], at(at(pp, "counts"), i), 0, kMaxStepCount);
      if (i > 0 && m.classes[i] <= m.classes[i - 1]) {
        fail(at(at(pp, "counts"), i), "counts must increase");
      }
      m.class_score[i] =
          linear_form(member(p, "terms", pp), at(pp, "terms"), coef[i], at(at(pp, "coef"), i));
    }
  } else if (kind == "grid") {
    m.predictor = CountPredictor::kGrid;
    const json& counts = array(p, "counts", pp, 1, kMaxStepCount + 1);
    m.class_count = static_cast<int>(counts.size());
    for (std::size_t i = 0; i < counts.size(); ++i) {
      m.classes[i] = integer(counts[i], at(at(pp, "counts"), i), 0, kMaxStepCount);
      if (i > 0 && m.classes[i] <= m.classes[i - 1]) {
        fail(at(at(pp, "counts"), i), "counts must increase");
      }
    }
    m.grid = target_grid(member(p, "grid", pp), at(pp, "grid"), m.class_count);
  } else {
    fail(at(pp, "kind"),
         "unknown predictor '" + kind + "' (prior, per_bin, knn, multinomial, grid)");
  }
  return m;
}

// ---- strategy --------------------------------------------------------------------------------

StrategyDistribution strategy_distribution(const json& j, const std::string& path) {
  array(j, path, kStrategyCount, kStrategyCount);
  StrategyDistribution d{};
  for (int i = 0; i < kStrategyCount; ++i) d[i] = number(j[i], at(path, i), 0.0, 1.0);
  return d;
}

StrategyModel strategy(const json& j, const std::string& path) {
  StrategyModel m;
  m.turn_in_place_bh = number(j, "turn_in_place_bh", path, 0.0, 10.0);
  const json& counts = array(j, "counts", path, kGammaBinCount, kGammaBinCount);
  for (int b = 0; b < kGammaBinCount; ++b) {
    const std::string cp = at(at(path, "counts"), b);
    array(counts[b], cp, kStrategyCount, kStrategyCount);
    for (int i = 0; i < kStrategyCount; ++i) {
      m.counts[b][i] = integer(counts[b][i], at(cp, i), 0, 100000000);
    }
  }
  const std::string pp = at(path, "predictor");
  const json& p = member(j, "predictor", path);
  const std::string& kind = text(member(p, "kind", pp), at(pp, "kind"));
  if (kind == "prior") {
    m.predictor = StrategyPredictor::kPrior;
  } else if (kind == "per_bin") {
    m.predictor = StrategyPredictor::kPerBin;
    const json& bins = array(p, "bins", pp, kGammaBinCount, kGammaBinCount);
    for (int b = 0; b < kGammaBinCount; ++b) {
      m.per_bin[b] = strategy_distribution(bins[b], at(at(pp, "bins"), b));
    }
  } else if (kind == "softmax") {
    m.predictor = StrategyPredictor::kSoftmax;
    const json& coef = array(p, "coef", pp, kStrategyCount, kStrategyCount);
    for (int i = 0; i < kStrategyCount; ++i) {
      m.score[i] =
          linear_form(member(p, "terms", pp), at(pp, "terms"), coef[i], at(at(pp, "coef"), i));
    }
  } else if (kind == "grid") {
    m.predictor = StrategyPredictor::kGrid;
    m.grid = target_grid(member(p, "grid", pp), at(pp, "grid"), kStrategyCount);
  } else {
    fail(at(pp, "kind"), "unknown predictor '" + kind + "' (prior, per_bin, softmax, grid)");
  }
  return m;
}

StrategyFeatureModels strategy_features(const json& j, const std::string& path) {
  StrategyFeatureModels m{};
  for (int i = 0; i < kStrategyFeatureCount; ++i) {
    const char* name = to_string(static_cast<StrategyFeature>(i));
    const std::string fp = at(path, name);
    const json& f = member(j, name, path);
    const std::string& kind = text(member(f, "kind", fp), at(fp, "kind"));
    if (kind == "prior") continue;
    if (kind != "linear") fail(at(fp, "kind"), "unknown kind '" + kind + "' (prior, linear)");
    m[i].fitted = true;
    m[i].mean =
        linear_form(member(f, "terms", fp), at(fp, "terms"), member(f, "coef", fp), at(fp, "coef"));
    const json& sd = array(f, "sd_by_bin", fp, kGammaBinCount, kGammaBinCount);
    for (int b = 0; b < kGammaBinCount; ++b) {
      m[i].sd_by_bin[b] = number(sd[b], at(at(fp, "sd_by_bin"), b), 0.0, kHuge);
    }
  }
  return m;
}

// ---- step statistics -------------------------------------------------------------------------

// {"count": n, "q": [9 values]}; {"count": 0} alone is the documented prior.
Quantiles quantiles(const json& j, const std::string& path, double lo, double hi,
                    const Quantiles& prior) {
  Quantiles q;
  q.count = integer(j, "count", path, 0, 2000000000);
  if (q.count == 0 && optional_member(j, "q", path) == nullptr) return prior;
  const json& v = array(j, "q", path, kQuantileLevels.size(), kQuantileLevels.size());
  for (std::size_t i = 0; i < kQuantileLevels.size(); ++i) {
    q.values[i] = static_cast<float>(number(v[i], at(at(path, "q"), i), lo, hi));
    if (i > 0 && q.values[i] < q.values[i - 1]) {
      fail(at(at(path, "q"), i), "quantiles must not decrease");
    }
  }
  return q;
}

StepStatistics step_statistics(const json& j, const std::string& path) {
  const StepStatistics prior = prior_step_statistics();
  StepStatistics s;
  s.swing_s = quantiles(member(j, "swing_s", path), at(path, "swing_s"), 0.0, 60.0, prior.swing_s);
  s.double_support_s = quantiles(member(j, "double_support_s", path), at(path, "double_support_s"),
                                 0.0, 60.0, prior.double_support_s);
  s.first_lift_s = quantiles(member(j, "first_lift_s", path), at(path, "first_lift_s"), 0.0, 60.0,
                             prior.first_lift_s);
  s.settle_s =
      quantiles(member(j, "settle_s", path), at(path, "settle_s"), 0.0, 60.0, prior.settle_s);
  s.rest_foot_gap_bh = quantiles(member(j, "rest_foot_gap_bh", path), at(path, "rest_foot_gap_bh"),
                                 0.0, 10.0, prior.rest_foot_gap_bh);
  const json& kinds = member(j, "by_kind", path);
  for (int k = 0; k < kStepKindCount; ++k) {
    const char* name = to_string(static_cast<StepKind>(k));
    const std::string kp = at(at(path, "by_kind"), name);
    const json& e = member(kinds, name, at(path, "by_kind"));
    s.kind_count[k] = integer(e, "count", kp, 0, 2000000000);
    s.length_bh[k] =
        quantiles(member(e, "length_bh", kp), at(kp, "length_bh"), -10.0, 10.0, prior.length_bh[k]);
    s.width_bh[k] =
        quantiles(member(e, "width_bh", kp), at(kp, "width_bh"), -10.0, 10.0, prior.width_bh[k]);
    s.heading_change_deg[k] =
        quantiles(member(e, "heading_change_deg", kp), at(kp, "heading_change_deg"), -360.0, 360.0,
                  prior.heading_change_deg[k]);
  }
  return s;
}

// ---- limits, placement, timing (optional sections: absent, the planner's priors apply) -------

SupportLimits support_limits(const json& j, const std::string& path) {
  SupportLimits l;
  l.fitted = true;
  l.support_poses = integer(j, "support_poses", path, 1, 2000000000);
  l.moves = integer(j, "moves", path, 0, 2000000000);
  // The ranges of the planner's HumanLimits (human_limits.cpp invalid_limit).
  auto value = [&](const char* key, double lo, double hi) {
    return static_cast<float>(number(j, key, path, lo, hi));
  };
  l.max_step_bh = value("max_step_bh", 0.01, 2.0);
  l.max_step_length_bh = value("max_step_length_bh", 0.01, 2.0);
  l.max_back_step_length_bh = value("max_back_step_length_bh", 0.01, 2.0);
  l.max_step_width_bh = value("max_step_width_bh", 0.01, 2.0);
  l.max_step_turn_deg = value("max_step_turn_deg", 1.0, 180.0);
  l.min_feet_gap_bh = value("min_feet_gap_bh", -0.5, 0.5);
  l.max_feet_distance_bh = value("max_feet_distance_bh", 0.01, 2.0);
  l.max_feet_yaw_deg = value("max_feet_yaw_deg", 0.0, 180.0);
  l.max_feet_toe_in_deg = value("max_feet_toe_in_deg", 0.0, 180.0);
  l.max_feet_crossing_bh = value("max_feet_crossing_bh", -0.5, 0.5);
  l.min_swing_s = value("min_swing_s", 0.01, 10.0);
  l.min_double_support_s = value("min_double_support_s", 0.0, 10.0);
  l.foot_length_bh = value("foot_length_bh", 0.0, 0.5);
  l.foot_width_bh = value("foot_width_bh", 0.0, l.foot_length_bh);
  return l;
}

PlacementModel placement(const json& j, const std::string& path) {
  PlacementModel p;
  p.fitted = true;
  p.wide_turn_deg = static_cast<float>(number(j, "wide_turn_deg", path, 0.0, 180.0));
  const json& terms = member(j, "terms", path);
  const std::string tp = at(path, "terms");
  const json& moves = array(j, "moves", path, 0, (kMaxFootprints + 1) * kMaxFootprints);
  for (std::size_t i = 0; i < moves.size(); ++i) {
    const std::string mp = at(at(path, "moves"), i);
    const json& m = moves[i];
    MovePlacement mv;
    mv.count = integer(m, "count", mp, 3, kMaxFootprints);
    mv.move = integer(m, "move", mp, 0, mv.count - 3);
    mv.episodes = integer(m, "episodes", mp, 1, 2000000000);
    mv.progress = static_cast<float>(number(m, "progress", mp, -1.0, 2.0));
    const json& coef = array(m, "coef", mp, 3, 3);
    for (int k = 0; k < 3; ++k) mv.mean[k] = linear_form(terms, tp, coef[k], at(at(mp, "coef"), k));
    const json& spread = array(m, "spread", mp, 6, 6);
    for (int k = 0; k < 6; ++k) {
      const double lo = (k == 0 || k == 2 || k == 5) ? 0.0 : -kHuge;
      mv.spread[k] = static_cast<float>(number(spread[k], at(at(mp, "spread"), k), lo, kHuge));
    }
    p.moves.push_back(mv);
  }
  if (const json* f = optional_member(j, "final", path)) {
    const std::string fp = at(path, "final");
    p.final_fitted = true;
    p.final_episodes = integer(*f, "episodes", fp, 1, 2000000000);
    const json& mean = array(*f, "mean", fp, 6, 6);
    for (int k = 0; k < 6; ++k) {
      p.final_mean[k] = static_cast<float>(number(mean[k], at(at(fp, "mean"), k), -kHuge, kHuge));
    }
    const json& spread = array(*f, "spread", fp, 21, 21);
    for (int k = 0; k < 21; ++k) {
      p.final_spread[k] =
          static_cast<float>(number(spread[k], at(at(fp, "spread"), k), -kHuge, kHuge));
    }
  }
  return p;
}

DurationModel duration(const json& j, const std::string& path, std::size_t coefficients) {
  DurationModel d;
  d.fitted = true;
  const json& coef = array(j, "coef", path, coefficients, coefficients);
  for (std::size_t i = 0; i < coefficients; ++i) {
    d.coef[i] = number(coef[i], at(at(path, "coef"), i), -kHuge, kHuge);
  }
  const Quantiles none;
  d.episode_residual = quantiles(member(j, "episode_residual", path), at(path, "episode_residual"),
                                 -60.0, 60.0, none);
  const json& moves = member(j, "move_residual", path);
  const std::string mp = at(path, "move_residual");
  const char* places[kPlacesInPlan] = {"first", "between", "last"};
  for (int k = 0; k < kPlacesInPlan; ++k) {
    d.move_residual[k] =
        quantiles(member(moves, places[k], mp), at(mp, places[k]), -60.0, 60.0, none);
  }
  return d;
}

TimingModel timing(const json& j, const std::string& path) {
  TimingModel t;
  t.swing_s = duration(member(j, "swing_s", path), at(path, "swing_s"), kSwingTermCount);
  t.double_support_s = duration(member(j, "double_support_s", path), at(path, "double_support_s"),
                                kDoubleSupportTermCount);
  t.double_support_s.tempo_correlation =
      number(member(j, "double_support_s", path), "tempo_correlation", at(path, "double_support_s"),
             -1.0, 1.0);
  return t;
}

// ---- coverage --------------------------------------------------------------------------------

Coverage coverage(const json& j, const std::string& path) {
  Coverage c;
  const json& rings = array(j, "ring_outer_bh", path, 1, kMaxCoverageRings);
  c.ring_count = static_cast<int>(rings.size());
  for (int r = 0; r < c.ring_count; ++r) {
    c.ring_outer_bh[r] = number(rings[r], at(at(path, "ring_outer_bh"), r), 1e-6, 100.0);
    if (r > 0 && c.ring_outer_bh[r] <= c.ring_outer_bh[r - 1]) {
      fail(at(at(path, "ring_outer_bh"), r), "rings must grow outward");
    }
  }
  c.sector_count = integer(j, "sectors", path, 1, kMaxCoverageSectors);
  c.neighbourhood = integer(j, "neighbourhood", path, 0, 8);
  c.min_count = integer(j, "min_count", path, 1, 100000000);
  const json& counts = array(j, "counts", path, kGammaBinCount, kGammaBinCount);
  for (int b = 0; b < kGammaBinCount; ++b) {
    const std::string bp = at(at(path, "counts"), b);
    array(counts[b], bp, c.ring_count, c.ring_count);
    for (int r = 0; r < c.ring_count; ++r) {
      const std::string rp = at(bp, r);
      array(counts[b][r], rp, c.sector_count, c.sector_count);
      for (int s = 0; s < c.sector_count; ++s) {
        c.counts[b][r][s] = integer(counts[b][r][s], at(rp, s), 0, 100000000);
      }
    }
  }
  return c;
}

// ---- sub-models ------------------------------------------------------------------------------

// A subject may leave out any head: it then answers with the population's (docs/model-format.md).
SubModel sub_model(const json& j, const std::string& path, const SubModel* population) {
  if (!j.is_object()) fail(path, "not an object");
  SubModel m = population != nullptr ? *population : SubModel{};
  if (population != nullptr) m.id = text(member(j, "id", path), at(path, "id"));
  if (population != nullptr && m.id.empty()) fail(at(path, "id"), "empty");
  m.episodes = integer(j, "episodes", path, 0, 2000000000);
  auto head = [&](std::string_view key) -> const json* {
    return population != nullptr ? optional_member(j, key, path) : &member(j, key, path);
  };
  if (const json* h = head("coverage")) m.coverage = coverage(*h, at(path, "coverage"));
  if (const json* h = head("starting_foot")) {
    m.starting_foot = starting_foot(*h, at(path, "starting_foot"));
  }
  if (const json* h = head("step_count")) m.step_count = step_count(*h, at(path, "step_count"));
  if (const json* h = head("strategy")) m.strategy = strategy(*h, at(path, "strategy"));
  if (const json* h = head("strategy_features")) {
    m.strategy_features = strategy_features(*h, at(path, "strategy_features"));
  }
  if (const json* h = head("step_statistics")) {
    m.step_statistics = step_statistics(*h, at(path, "step_statistics"));
  }
  if (const json* h = optional_member(j, "limits", path)) {
    m.limits = support_limits(*h, at(path, "limits"));
  }
  if (const json* h = optional_member(j, "placement", path)) {
    m.placement = placement(*h, at(path, "placement"));
  }
  if (const json* h = optional_member(j, "timing", path)) m.timing = timing(*h, at(path, "timing"));
  return m;
}

// ---- exemplars -------------------------------------------------------------------------------

// Exemplar items are positional (docs/model-format.md §Exemplars): the layout string names them.
constexpr std::string_view kExemplarLayout =
    "take, subject, dx, dy, gamma, foot, strategy, [rest left x, y, heading, rest right x, y, "
    "heading], [[foot, x, y, heading, lift, land], ...], first_lift, settle";

void exemplars(const json& j, const std::string& path, RawSteppingModel& raw) {
  if (text(member(j, "layout", path), at(path, "layout")) != kExemplarLayout) {
    fail(at(path, "layout"), "not the holostep.model/1 exemplar layout");
  }
  const double pos = number(j, "position_unit_bh", path, 1e-9, 1.0);
  const double head = number(j, "heading_unit_deg", path, 1e-9, 360.0) * kPi / 180.0;
  const double time = number(j, "time_unit_s", path, 1e-9, 60.0);
  raw.exemplar_gamma_scale_bh = number(j, "gamma_scale_bh", path, 0.0, 100.0);
  const json& subjects = array(j, "subjects", path, 0, 100000);
  for (std::size_t s = 0; s < subjects.size(); ++s) text(subjects[s], at(at(path, "subjects"), s));
  const json& items = array(j, "items", path, 0, 1000000);
  raw.exemplars.reserve(items.size());
  auto scaled = [&](const json& v, const std::string& p, double unit, double limit) {
    const double x = number(v, p, -1e9, 1e9) * unit;
    if (std::fabs(x) > limit) fail(p, "outside -" + num_text(limit) + " .. " + num_text(limit));
    return x;
  };
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string ip = at(at(path, "items"), i);
    const json& e = array(items[i], ip, 11, 11);
    Exemplar x;
    raw.exemplar_takes.push_back(text(e[0], at(ip, 0)));
    const int subject = integer(e[1], at(ip, 1), 0, static_cast<long>(subjects.size()) - 1);
    raw.exemplar_subjects.push_back(subjects[subject].get<std::string>());
    x.target.dx_bh = scaled(e[2], at(ip, 2), pos, 100.0);
    x.target.dy_bh = scaled(e[3], at(ip, 3), pos, 100.0);
    x.target.gamma_deg = scaled(e[4], at(ip, 4), head * 180.0 / kPi, 180.0 + 1e-6);
    if (x.target.gamma_deg <= -180.0 - 1e-6) fail(at(ip, 4), "gamma outside (-180, 180]");
    x.starting_foot = static_cast<Foot>(integer(e[5], at(ip, 5), 0, 1));
    x.strategy = static_cast<Strategy>(integer(e[6], at(ip, 6), 0, kStrategyCount - 1));
    const std::string rp = at(ip, 7);
    const json& rest = array(e[7], rp, 6, 6);
    auto pose = [&](const json& a, std::size_t k, const std::string& p, Foot foot) {
      ExemplarFootprint f;
      f.foot = foot;
      f.x_bh = static_cast<float>(scaled(a[k], at(p, k), pos, 100.0));
      f.y_bh = static_cast<float>(scaled(a[k + 1], at(p, k + 1), pos, 100.0));
      f.heading_rad = static_cast<float>(scaled(a[k + 2], at(p, k + 2), head, 8.0 * kPi));
      return f;
    };
    x.start_left = pose(rest, 0, rp, Foot::kLeft);
    x.start_right = pose(rest, 3, rp, Foot::kRight);
    const std::string mp = at(ip, 8);
    const json& moves = array(e[8], mp, 1, kMaxExemplarFootprints);
    x.footprint_count = static_cast<int>(moves.size());
    x.step_count = x.footprint_count;
    for (std::size_t m = 0; m < moves.size(); ++m) {
      const std::string p = at(mp, m);
      const json& mv = array(moves[m], p, 6, 6);
      ExemplarFootprint f = pose(mv, 1, p, static_cast<Foot>(integer(mv[0], at(p, 0), 0, 1)));
      f.lift_s = static_cast<float>(scaled(mv[4], at(p, 4), time, 600.0));
      f.land_s = static_cast<float>(scaled(mv[5], at(p, 5), time, 600.0));
      if (f.lift_s < 0.0f) fail(at(p, 4), "lifts before the first lift");
      if (f.land_s < f.lift_s) fail(at(p, 5), "lands before it lifts");
      x.footprints[m] = f;
    }
    x.first_lift_s = static_cast<float>(scaled(e[9], at(ip, 9), time, 600.0));
    x.settle_s = static_cast<float>(scaled(e[10], at(ip, 10), time, 600.0));
    if (x.first_lift_s < 0.0f) fail(at(ip, 9), "negative");
    if (x.settle_s < 0.0f) fail(at(ip, 10), "negative");
    raw.exemplars.push_back(x);
  }
}

RawSteppingModel read_document(const json& doc) {
  if (!doc.is_object()) fail("", "the document is not a JSON object");
  const std::string& schema = text(member(doc, "schema", ""), "schema");
  if (schema != kModelSchema) {
    fail("schema", "'" + schema + "' is not " + std::string(kModelSchema));
  }
  RawSteppingModel raw;
  const json& prov = member(doc, "provenance", "");
  raw.provenance.holostep_version =
      text(member(prov, "holostep_version", "provenance"), "provenance.holostep_version");
  raw.provenance.created_by =
      text(member(prov, "created_by", "provenance"), "provenance.created_by");
  raw.provenance.note = text(member(prov, "note", "provenance"), "provenance.note");
  raw.provenance.episode_count = integer(prov, "episodes", "provenance", 0, 2000000000);
  const json& bins = array(doc, "gamma_bin_centres_deg", "", kGammaBinCount, kGammaBinCount);
  for (int b = 0; b < kGammaBinCount; ++b) {
    if (number(bins[b], at("gamma_bin_centres_deg", b), -180.0, 180.0) != kGammaBinCentreDeg[b]) {
      fail(at("gamma_bin_centres_deg", b),
           "holostep.model/1 fixes the bins at 0, 45, 90, 135, "
           "180, -135, -90, -45");
    }
  }
  raw.population = sub_model(member(doc, "population", ""), "population", nullptr);
  raw.population.id.clear();
  const json& subjects = array(doc, "subjects", "", 0, 100000);
  for (std::size_t s = 0; s < subjects.size(); ++s) {
    raw.subjects.push_back(sub_model(subjects[s], at("subjects", s), &raw.population));
  }
  exemplars(member(doc, "exemplars", ""), "exemplars", raw);
  return raw;
}

}  // namespace

ModelResult<RawSteppingModel> read_model_json(std::string_view text, std::string_view file) {
  const std::string name(file);
  try {
    json doc;
    try {
      doc = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
      // The parser's message gives the byte, e.g. "number overflow parsing '1e999'".
      return ModelError{name, "", std::string("not valid JSON: ") + e.what()};
    }
    return read_document(doc);
  } catch (const FieldError& e) {
    return ModelError{name, e.field, e.reason};
  } catch (const std::exception& e) {
    return ModelError{name, "", std::string("cannot be read: ") + e.what()};
  } catch (...) {
    return ModelError{name, "", "cannot be read"};
  }
}

}  // namespace holostep::runtime
