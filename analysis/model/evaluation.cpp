#include "analysis/model/evaluation.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include "analysis/model/candidate_selection.h"
#include "analysis/model/cv_folds.h"
#include "analysis/model/model_writer.h"
#include "runtime/model/model_loader.h"
#include "runtime/model/predictors.h"

namespace holostep::model {
namespace {

constexpr double kNotApplicable = std::numeric_limits<double>::quiet_NaN();

struct Tally {
  int n = 0;
  double foot = 0, exact = 0, within = 0, err = 0, strategy = 0;
  void add(const EpisodeSample& e, int foot_pred, int count_pred, int strategy_pred) {
    ++n;
    foot += foot_pred == e.starting_foot;
    exact += count_pred == e.step_count;
    within += std::abs(count_pred - e.step_count) <= 1;
    err += std::abs(count_pred - e.step_count);
    strategy += strategy_pred == e.strategy;
  }
  Metrics metrics() const {
    Metrics m;
    m.n = n;
    const double d = std::max(1, n);
    m.foot_accuracy = foot / d;
    m.count_exact = exact / d;
    m.count_within_one = within / d;
    m.count_mae = err / d;
    m.strategy_accuracy = strategy / d;
    return m;
  }
};

template <std::size_t N>
int mode_of(const std::array<int, N>& counts) {
  return static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
}

// One held-out episode's scores under one predictor (a row of a head's table).
struct Record {
  int episode = 0;  // index into the samples
  int fold = 0;     // outer fold id (over all draws)
  double hit = 0.0, within = 0.0, err = 0.0, loss = 0.0;
};
struct Tape {
  std::vector<Record> records;
  std::map<int, std::string> member_of_fold;  // which member stood for the row in each fold
};

// Rows per head, in order of first appearance ("model" first).
struct Tapes {
  std::array<std::vector<std::string>, kHeadCount> order;
  std::array<std::map<std::string, Tape>, kHeadCount> rows;
  Tape& at(int head, const std::string& row) {
    if (rows[head].find(row) == rows[head].end()) order[head].push_back(row);
    return rows[head][row];
  }
};

runtime::ModelTarget target_of(const EpisodeSample& e) { return {e.dx_bh, e.dy_bh, e.gamma_deg}; }

Record foot_record(double p_left, const EpisodeSample& e, double floor) {
  Record r;
  r.hit = ((p_left >= 0.5) == (e.starting_foot == 0)) ? 1.0 : 0.0;
  r.loss = foot_log_loss(p_left, e.starting_foot, floor);
  return r;
}

Record count_record(std::span<const double, kMaxCount + 1> p, const EpisodeSample& e) {
  Record r;
  const int mode = runtime::most_likely_step_count(p);
  r.hit = mode == e.step_count ? 1.0 : 0.0;
  r.within = std::abs(mode - e.step_count) <= 1 ? 1.0 : 0.0;
  r.err = std::abs(mode - e.step_count);
  r.loss = ranked_probability_score(p, e.step_count);
  return r;
}

Record strategy_record(const std::array<double, 3>& p, const EpisodeSample& e, double floor) {
  Record r;
  const int arg = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
  r.hit = arg == e.strategy ? 1.0 : 0.0;
  r.loss = class_log_loss(p[e.strategy], floor);
  return r;
}

void push(Tape& tape, Record r, int episode, int fold, const std::string& member) {
  r.episode = episode;
  r.fold = fold;
  tape.records.push_back(r);
  if (!member.empty()) tape.member_of_fold[fold] = member;
}

// Fits on `train`, predicts `test` (indices into samples) through the runtime and records every
// row of every head.
bool score_split(const std::vector<EpisodeSample>& samples, std::vector<EpisodeSample> train,
                 const std::vector<int>& test, int fold, const std::string& name,
                 const EvaluationSettings& settings, Tapes& tapes, Tally& model, Tally& majority,
                 EvaluationReport& report, std::string& error) {
  std::array<int, 2> feet{};
  std::array<int, kMaxCount + 1> counts{};
  std::array<int, 3> strategies{};
  for (const EpisodeSample& e : train) {
    ++feet[e.starting_foot];
    ++counts[e.step_count];
    ++strategies[e.strategy];
  }
  int dup = 0;
  FitSettings fs = settings.fit;
  fs.family_fits = true;
  const ModelFit fit = fit_model(std::move(train), fs, dup);
  const SubModelFit& pop = fit.population;
  report.chosen.push_back(name + ": foot " + pop.foot.chosen + "; count " + pop.count.chosen +
                          "; strategy " + pop.strategy.chosen);
  auto loaded = runtime::load_model_buffer(model_to_json(fit, FitProvenance{}), "<fold model>");
  if (!loaded.ok()) {
    error = name + ": " + loaded.error().message();
    return false;
  }
  const runtime::SteppingModel& m = *loaded.value();
  const int pop_id = runtime::kPopulation;
  const double floor = settings.fit.probability_floor;
  // Outside the coverage every answer is the prior, for the families as for the model.
  runtime::StartingFootModel foot_prior;
  runtime::StepCountModel count_prior;
  runtime::StrategyModel strategy_prior;
  strategy_prior.turn_in_place_bh = settings.fit.turn_in_place_bh;
  const int foot_major = feet[1] > feet[0] ? 1 : 0;
  const int count_major = mode_of(counts);
  const int strategy_major = mode_of(strategies);
  std::array<double, kMaxCount + 1> p{};
  for (int i : test) {
    const EpisodeSample& e = samples[i];
    const runtime::ModelTarget t = target_of(e);
    const bool covered = runtime::covers(m, pop_id, t);
    const double p_left = runtime::predict_p_left(m, pop_id, t);
    runtime::predict_step_count(m, pop_id, t, p);
    const int count = runtime::most_likely_step_count(p);
    const auto ps = runtime::predict_strategy(m, pop_id, t);
    const int strategy = static_cast<int>(std::max_element(ps.begin(), ps.end()) - ps.begin());
    model.add(e, p_left >= 0.5 ? 0 : 1, count, strategy);
    majority.add(e, foot_major, count_major, strategy_major);
    report.predicted_foot[i] = p_left >= 0.5 ? 0 : 1;
    report.predicted_count[i] = count;
    push(tapes.at(0, "model"), foot_record(p_left, e, floor), i, fold, pop.foot.chosen);
    push(tapes.at(1, "model"), count_record(p, e), i, fold, pop.count.chosen);
    push(tapes.at(2, "model"), strategy_record(ps, e, floor), i, fold, pop.strategy.chosen);
    for (const auto& f : pop.foot.families) {
      const double q = runtime::starting_foot_p_left(covered ? f.predictor : foot_prior, t);
      push(tapes.at(0, f.family), foot_record(q, e, floor), i, fold, f.member);
    }
    for (const auto& f : pop.count.families) {
      runtime::step_count_probabilities(covered ? f.predictor : count_prior, t, p);
      push(tapes.at(1, f.family), count_record(p, e), i, fold, f.member);
    }
    for (const auto& f : pop.strategy.families) {
      const auto q = runtime::strategy_probabilities(covered ? f.predictor : strategy_prior, t);
      push(tapes.at(2, f.family), strategy_record(q, e, floor), i, fold, f.member);
    }
  }
  report.folds.push_back(name + ": " + std::to_string(test.size()) + " held out");
  return true;
}

// Paired differences from the baseline row: per outer fold (cross-validation: the resampled-t
// correction with n_test / n_train = ratio), or per episode (held-out halves, ratio 0).
Interval versus(const Tape& row, const Tape& base, double Record::*field, bool per_fold,
                double ratio) {
  std::map<std::pair<int, int>, double> b;
  for (const Record& r : base.records) b[{r.fold, r.episode}] = r.*field;
  std::map<int, std::pair<double, int>> by_fold;
  std::vector<double> d;
  for (const Record& r : row.records) {
    const auto it = b.find({r.fold, r.episode});
    if (it == b.end()) continue;
    if (per_fold) {
      auto& f = by_fold[r.fold];
      f.first += r.*field - it->second;
      ++f.second;
    } else {
      d.push_back(r.*field - it->second);
    }
  }
  for (const auto& [fold, f] : by_fold) d.push_back(f.first / f.second);
  return paired_interval(d, per_fold ? ratio : 0.0);
}

FamilyFigures figures_of(const std::string& name, const Tape& tape, const Tape* base, bool per_fold,
                         double ratio) {
  FamilyFigures f;
  f.family = name;
  for (const auto& [fold, member] : tape.member_of_fold) ++f.members[member];
  for (const Record& r : tape.records) {
    f.hit += r.hit;
    f.within += r.within;
    f.mae += r.err;
    f.loss += r.loss;
  }
  f.n = static_cast<int>(tape.records.size());
  const double d = std::max(1, f.n);
  f.hit /= d;
  f.within /= d;
  f.mae /= d;
  f.loss /= d;
  if (base != nullptr) {
    f.hit_vs_baseline = versus(tape, *base, &Record::hit, per_fold, ratio);
    f.mae_vs_baseline = versus(tape, *base, &Record::err, per_fold, ratio);
    f.loss_vs_baseline = versus(tape, *base, &Record::loss, per_fold, ratio);
  }
  return f;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ls(line);
  for (std::string v; std::getline(ls, v, ',');) {
    if (!v.empty() && v.back() == '\r') v.pop_back();
    f.push_back(v);
  }
  return f;
}

}  // namespace

const char* head_name(int head) {
  return head == 0 ? "starting foot" : head == 1 ? "step count" : "strategy";
}

bool read_halves(const std::string& path, std::map<std::string, int>& halves, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot be opened";
    return false;
  }
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head = split_csv(line);
  int take_col = -1;
  int half_col = -1;
  int index_col = -1;
  for (int i = 0; i < static_cast<int>(head.size()); ++i) {
    if (head[i] == "take" || head[i] == "file") take_col = i;
    if (head[i] == "half") half_col = i;
    if (head[i] == "target_index") index_col = i;
  }
  if (take_col < 0 || (half_col < 0 && index_col < 0)) {
    error = path + ": line 1: needs a take (or file) column and a half (or target_index) column";
    return false;
  }
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv(line);
    const int need = std::max(take_col, half_col >= 0 ? half_col : index_col);
    if (static_cast<int>(f.size()) <= need) {
      error = path + ": line " + std::to_string(row) + ": too few fields";
      return false;
    }
    std::string take = f[take_col];
    const auto dot = take.rfind('.');
    if (head[take_col] == "file" && dot != std::string::npos) take = take.substr(0, dot);
    char* end = nullptr;
    const std::string& v = half_col >= 0 ? f[half_col] : f[index_col];
    const long x = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || x < 0 || (half_col >= 0 && x > 1)) {
      error = path;
      error += ": line " + std::to_string(row) + ": '";
      error += v;
      error += half_col >= 0 ? "' is not a half (0 or 1)" : "' is not a target index";
      return false;
    }
    halves[take] =
        half_col >= 0 ? static_cast<int>(x) : static_cast<int>((x / 8 + (x % 8) / 2) % 2);
  }
  return true;
}

bool evaluate(const std::vector<EpisodeSample>& samples, const EvaluationSettings& settings,
              EvaluationReport& report, std::string& error) {
  const int n = static_cast<int>(samples.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const EpisodeSample& x = samples[a];
    const EpisodeSample& y = samples[b];
    return std::tie(x.take, x.subject, x.dx_bh, x.dy_bh, x.gamma_deg) <
           std::tie(y.take, y.subject, y.dx_bh, y.dy_bh, y.gamma_deg);
  });
  // Draws of the outer folds: fold[d][i], with names.
  std::vector<std::vector<int>> draws;
  std::vector<std::string> names;
  bool per_fold = true;
  if (!settings.halves.empty()) {
    std::vector<int> fold(n, -1);
    int in[2] = {0, 0};
    for (int i = 0; i < n; ++i) {
      const auto it = settings.halves.find(samples[i].take);
      if (it == settings.halves.end()) {
        error = "take '" + samples[i].take + "' is in neither half of the split";
        return false;
      }
      fold[i] = it->second;
      ++in[it->second];
    }
    if (in[0] < 2 || in[1] < 2) {
      error = "each half of the split needs at least 2 episodes (" + std::to_string(in[0]) +
              " and " + std::to_string(in[1]) + ")";
      return false;
    }
    draws.push_back(fold);
    names = {"half 0 held out", "half 1 held out"};
    per_fold = false;
    report.protocol = "held-out halves (fit on one half, score the other, both ways)";
  } else if (settings.leave_one_subject_out) {
    std::set<std::string> subjects;
    for (const EpisodeSample& e : samples) subjects.insert(e.subject);
    if (subjects.size() < 2) {
      error = "leave-one-subject-out needs episodes of at least two subjects (--subjects); found " +
              std::to_string(subjects.size());
      return false;
    }
    names.assign(subjects.begin(), subjects.end());
    std::vector<int> fold(n);
    for (int i = 0; i < n; ++i) {
      fold[i] = static_cast<int>(std::find(names.begin(), names.end(), samples[i].subject) -
                                 names.begin());
    }
    draws.push_back(fold);
    report.protocol = "leave-one-subject-out cross-validation";
  } else {
    if (settings.folds < 2 || settings.folds > n) {
      error = "--folds must be between 2 and the number of episodes (" + std::to_string(n) + ")";
      return false;
    }
    for (int d = 0; d < std::max(1, settings.repeats); ++d) {
      const std::vector<int> f = assign_folds(n, settings.folds, settings.seed + d, 0);
      std::vector<int> fold(n);
      for (int r = 0; r < n; ++r) fold[order[r]] = f[r];
      draws.push_back(fold);
    }
    for (int k = 0; k < settings.folds; ++k) names.push_back("fold " + std::to_string(k + 1));
    report.protocol = std::to_string(settings.folds) + "-fold nested cross-validation, " +
                      std::to_string(draws.size()) + (draws.size() == 1 ? " draw" : " draws");
  }
  {
    EvaluationReport fresh;
    fresh.protocol = std::move(report.protocol);
    report = std::move(fresh);
  }
  report.predicted_foot.assign(n, -1);
  report.predicted_count.assign(n, -1);
  Tapes tapes;
  Tally model;
  Tally majority;
  const int groups = static_cast<int>(names.size());
  for (std::size_t d = 0; d < draws.size(); ++d) {
    for (int k = 0; k < groups; ++k) {
      std::vector<EpisodeSample> train;
      std::vector<int> test;
      for (int i = 0; i < n; ++i) {
        if (draws[d][i] == k) {
          test.push_back(i);
        } else {
          train.push_back(samples[i]);
        }
      }
      if (test.empty()) continue;
      const std::string name =
          draws.size() > 1 ? "draw " + std::to_string(d + 1) + " " + names[k] : names[k];
      if (train.size() < 2) {
        error = name + ": fewer than 2 episodes to fit on";
        return false;
      }
      const int fold_id = static_cast<int>(d) * groups + k;
      if (!score_split(samples, std::move(train), test, fold_id, name, settings, tapes, model,
                       majority, report, error)) {
        return false;
      }
    }
  }
  report.model = model.metrics();
  report.majority = majority.metrics();
  const double ratio = groups > 1 ? 1.0 / (groups - 1) : 1.0;
  for (int h = 0; h < kHeadCount; ++h) {
    const auto base = tapes.rows[h].find("baseline");
    const Tape* b = base == tapes.rows[h].end() ? nullptr : &base->second;
    for (const std::string& row : tapes.order[h]) {
      report.heads[h].push_back(figures_of(row, tapes.rows[h][row], b, per_fold, ratio));
    }
  }
  return true;
}

}  // namespace holostep::model
