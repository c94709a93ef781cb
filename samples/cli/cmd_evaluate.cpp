// `holostep evaluate TAKE_OR_DIR... [--folds K | --leave-one-subject-out]`: cross-validation of
// the whole fit (each fold refits, its own model selection included) predicted through the
// runtime, beside trivial baselines (docs/validation.md).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/model/corpus.h"
#include "analysis/model/evaluation.h"
#include "samples/cli/commands.h"
#include "samples/cli/runtime_predict.h"

namespace holostep::cli {
namespace {

struct EvaluateArgs {
  std::vector<std::string> inputs;
  int folds = 10;
  bool loso = false;
  std::string subjects;
  std::string repeats;
  double max_reach = 0.4;
  int cv_repeats = 3;
  unsigned seed = 2016;
};

std::string cell(double v, bool percent) {
  if (std::isnan(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, percent ? "%.1f %%" : "%.3f", percent ? 100.0 * v : v);
  return buf;
}

void row(const char* name, const model::Metrics& m) {
  std::cout << "| " << name << " | " << cell(m.foot_accuracy, true) << " | "
            << cell(m.count_exact, true) << " | " << cell(m.count_within_one, true) << " | "
            << cell(m.count_mae, false) << " | " << cell(m.strategy_accuracy, true) << " |\n";
}

// Takes -> group (repeated trials of one design entry): CSV with a header naming a take column
// (`take`, or `file` whose extension is dropped) and a group column (`group` or `target_index`).
bool read_repeats(const std::string& path, std::map<std::string, std::string>& group,
                  std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot be opened";
    return false;
  }
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) head.push_back(f);
  int take_col = -1;
  int group_col = -1;
  for (int i = 0; i < static_cast<int>(head.size()); ++i) {
    if (head[i] == "take" || head[i] == "file") take_col = i;
    if (head[i] == "group" || head[i] == "target_index") group_col = i;
  }
  if (take_col < 0 || group_col < 0) {
    error = path + ": line 1: needs a take (or file) and a group (or target_index) column";
    return false;
  }
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string v; std::getline(ls, v, ',');) f.push_back(v);
    if (static_cast<int>(f.size()) <= std::max(take_col, group_col)) continue;
    std::string take = f[take_col];
    const auto dot = take.rfind('.');
    if (head[take_col] == "file" && dot != std::string::npos) take = take.substr(0, dot);
    group[take] = f[group_col];
  }
  return true;
}

void report_repeats(const std::vector<model::EpisodeSample>& s, const model::EvaluationReport& r,
                    const std::map<std::string, std::string>& group) {
  std::map<std::string, std::vector<int>> members;
  for (int i = 0; i < static_cast<int>(s.size()); ++i) {
    const auto it = group.find(s[i].take);
    if (it != group.end()) members[it->second].push_back(i);
  }
  int pairs = 0;
  int agree = 0;
  int trials = 0;
  int hits = 0;
  for (const auto& [g, idx] : members) {
    if (idx.size() < 2) continue;
    for (std::size_t a = 0; a < idx.size(); ++a) {
      ++trials;
      hits += r.predicted_foot[idx[a]] == s[idx[a]].starting_foot;
      for (std::size_t b = a + 1; b < idx.size(); ++b) {
        ++pairs;
        agree += s[idx[a]].starting_foot == s[idx[b]].starting_foot;
      }
    }
  }
  if (pairs == 0) {
    std::cout << "\nRepeated trials: none among the fitted episodes.\n";
    return;
  }
  const double q = static_cast<double>(agree) / pairs;
  // Each trial departs from the subject's own choice at its target with probability e;
  // two repeats agree with probability (1 - e)^2 + e^2, so e = (1 - sqrt(2q - 1)) / 2 and no
  // predictor is right more often than 1 - e on average.
  const double e = 2.0 * q - 1.0 > 0.0 ? 0.5 * (1.0 - std::sqrt(2.0 * q - 1.0)) : 0.5;
  std::printf(
      "\nRepeated trials: %d pairs agree on the starting foot in %d (%.1f %%): a trial departs "
      "from its target's usual foot with probability %.3f, so no predictor's expected accuracy "
      "exceeds %.1f %%. The model: %.1f %% over all episodes, %d of %d on the repeated trials.\n",
      pairs, agree, 100.0 * q, e, 100.0 * (1.0 - e), 100.0 * r.model.foot_accuracy, hits, trials);
}

int run(const EvaluateArgs& a) {
  model::CorpusOptions options;
  options.sample.max_reach_bh = a.max_reach;
  if (!a.subjects.empty()) {
    auto rules = model::read_subject_map(a.subjects);
    if (!rules.ok()) {
      std::cerr << "holostep evaluate: " << rules.error().message() << "\n";
      return 2;
    }
    options.subjects = rules.value();
  }
  const model::Corpus corpus = model::load_corpus(a.inputs, options);
  for (const std::string& e : corpus.errors) std::cerr << "holostep evaluate: " << e << "\n";
  if (!corpus.skipped.empty()) {
    std::cerr << "holostep evaluate: " << corpus.skipped.size() << " episodes not used:";
    for (const auto& [why, n] : corpus.skipped_by_reason)
      std::cerr << " " << why << " " << n << ";";
    std::cerr << "\n";
  }
  if (corpus.samples.size() < 2) {
    std::cerr << "holostep evaluate: nothing usable: " << corpus.samples.size() << " episodes in "
              << corpus.files << " take files\n";
    return 2;
  }
  model::EvaluationSettings settings;
  settings.folds = a.folds;
  settings.leave_one_subject_out = a.loso;
  settings.seed = a.seed;
  settings.fit.max_reach_bh = a.max_reach;
  settings.fit.cv_repeats = a.cv_repeats;
  model::EvaluationReport report;
  std::string error;
  if (!model::evaluate(corpus.samples, settings, predict_through_runtime, report, error)) {
    std::cerr << "holostep evaluate: " << error << "\n";
    return 2;
  }
  std::cout << (a.loso ? "Leave-one-subject-out" : std::to_string(a.folds) + "-fold")
            << " cross-validation over " << report.model.n << " episodes (" << corpus.skipped.size()
            << " not used); each fold refits the model, predictions "
            << "through the runtime.\n\n"
            << "| predictor | starting foot | steps exact | steps within 1 | steps MAE | "
               "strategy |\n|---|---|---|---|---|---|\n";
  row("model", report.model);
  row("majority class", report.majority);
  row("same side as the target", report.same_side);
  row("per-bin median count", report.per_bin_median);
  std::cout << "\nHeads chosen per fold:\n";
  for (const std::string& c : report.chosen) std::cout << "- " << c << "\n";
  if (!a.repeats.empty()) {
    std::map<std::string, std::string> group;
    if (!read_repeats(a.repeats, group, error)) {
      std::cerr << "holostep evaluate: " << error << "\n";
      return 2;
    }
    report_repeats(corpus.samples, report, group);
  }
  return corpus.errors.empty() ? 0 : 1;
}

}  // namespace

void register_evaluate(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<EvaluateArgs>();
  CLI::App* cmd =
      app.add_subcommand("evaluate", "Cross-validate the stepping model against trivial baselines");
  cmd->add_option("inputs", a->inputs, "*.take.json files or folders of them")->required();
  auto* folds = cmd->add_option("--folds", a->folds, "K-fold cross-validation (default 10)")
                    ->check(CLI::Range(2, 100000));
  cmd->add_flag("--leave-one-subject-out", a->loso, "One fold per subject (needs --subjects)")
      ->excludes(folds);
  cmd->add_option("--subjects", a->subjects, "CSV pattern,subject[,aggregate_only[,attribution]]");
  cmd->add_option("--repeats", a->repeats,
                  "CSV of repeated trials (take or file, group or target_index): their "
                  "agreement bound");
  cmd->add_option("--max-reach", a->max_reach, "Farthest target used, body heights (default 0.4)")
      ->check(CLI::Range(0.01, 10.0));
  cmd->add_option("--cv-repeats", a->cv_repeats,
                  "Repeats of each fit's model selection (default 3)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--seed", a->seed, "Seed of the outer folds (default 2016)");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace holostep::cli
