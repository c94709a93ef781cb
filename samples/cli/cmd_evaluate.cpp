// `holostep evaluate TAKE_OR_DIR... [--folds K [--draws R] | --split CSV |
// --leave-one-subject-out]`: the whole fit judged on episodes it never saw (each fold refits, its
// own model selection included), predicted through the runtime, beside the trivial baselines and
// every candidate family of each head (docs/validation.md).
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
  int draws = 1;
  bool loso = false;
  std::string split;
  std::string subjects;
  std::string repeats;
  double max_reach = 0.0;
  int cv_repeats = 3;
  double selection_z = model::FitSettings{}.selection_noise_z;
  double admission_z = model::FitSettings{}.admission_noise_z;
  unsigned seed = 2016;
};

std::string cell(double v, bool percent) {
  if (std::isnan(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, percent ? "%.1f %%" : "%.3f", percent ? 100.0 * v : v);
  return buf;
}

void row(const char* name, double foot, double exact, double within, double mae, double strategy) {
  std::cout << "| " << name << " | " << cell(foot, true) << " | " << cell(exact, true) << " | "
            << cell(within, true) << " | " << cell(mae, false) << " | " << cell(strategy, true)
            << " |\n";
}

void row(const char* name, const model::Metrics& m) {
  row(name, m.foot_accuracy, m.count_exact, m.count_within_one, m.count_mae, m.strategy_accuracy);
}

const model::FamilyFigures* find_row(const std::vector<model::FamilyFigures>& rows,
                                     const std::string& family) {
  for (const model::FamilyFigures& f : rows) {
    if (f.family == family) return &f;
  }
  return nullptr;
}

// "+2.1 [-0.5, +4.7]" in percentage points (or raw units).
std::string interval(const model::Interval& i, bool percent) {
  const double k = percent ? 100.0 : 1.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, percent ? "%+.1f [%+.1f, %+.1f]" : "%+.3f [%+.3f, %+.3f]",
                k * i.mean, k * i.low, k * i.high);
  return buf;
}

std::string members(const model::FamilyFigures& f) {
  std::string out;
  for (const auto& [name, count] : f.members) {
    if (!out.empty()) out += "; ";
    out += name + " (" + std::to_string(count) + ")";
  }
  return out;
}

// Per head, the model's choice and each candidate family with its paired interval against the
// baseline.
void family_tables(const model::EvaluationReport& r) {
  for (int h = 0; h < model::kHeadCount; ++h) {
    const bool counts = h == 1;
    std::cout << "\n"
              << model::head_name(h)
              << ": the model's choice and each candidate family (its best member by the inner "
                 "cross-validation), minus the baseline with its 95 % interval\n\n";
    if (counts) {
      std::cout << "| predictor | exact | vs baseline | within 1 | MAE | vs baseline | RPS | "
                   "vs baseline | members (folds) |\n|---|---|---|---|---|---|---|---|---|\n";
    } else {
      std::cout << "| predictor | accuracy | vs baseline | log-loss | vs baseline | members "
                   "(folds) |\n|---|---|---|---|---|---|\n";
    }
    for (const model::FamilyFigures& f : r.heads[h]) {
      const bool base = f.family == "baseline";
      std::cout << "| " << f.family << " | " << cell(f.hit, true) << " | "
                << (base ? "–" : interval(f.hit_vs_baseline, true)) << " | ";
      if (counts) {
        std::cout << cell(f.within, true) << " | " << cell(f.mae, false) << " | "
                  << (base ? "–" : interval(f.mae_vs_baseline, false)) << " | ";
      }
      std::cout << cell(f.loss, false) << " | "
                << (base ? "–" : interval(f.loss_vs_baseline, false)) << " | " << members(f)
                << " |\n";
    }
  }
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
  settings.repeats = a.draws;
  settings.leave_one_subject_out = a.loso;
  settings.seed = a.seed;
  settings.fit.max_reach_bh = a.max_reach;
  settings.fit.cv_repeats = a.cv_repeats;
  settings.fit.selection_noise_z = a.selection_z;
  settings.fit.admission_noise_z = a.admission_z;
  std::string error;
  if (!a.split.empty() && !model::read_halves(a.split, settings.halves, error)) {
    std::cerr << "holostep evaluate: " << error << "\n";
    return 2;
  }
  model::EvaluationReport report;
  if (!model::evaluate(corpus.samples, settings, report, error)) {
    std::cerr << "holostep evaluate: " << error << "\n";
    return 2;
  }
  std::cout << report.protocol << " over " << report.model.n << " predictions of "
            << corpus.samples.size() << " episodes (" << corpus.skipped.size()
            << " not used); each fit chooses its heads by repeated " << settings.fit.cv_folds
            << "-fold cross-validation (" << settings.fit.cv_repeats
            << " repeats) on its own training episodes, predictions through the runtime.\n\n"
            << "| predictor | starting foot | steps exact | steps within 1 | steps MAE | "
               "strategy |\n|---|---|---|---|---|---|\n";
  row("model", report.model);
  row("majority class", report.majority);
  const double na = std::nan("");
  if (const auto* f = find_row(report.heads[0], "baseline")) {
    row("same side as the target", f->hit, na, na, na, na);
  }
  if (const auto* f = find_row(report.heads[1], "baseline")) {
    row("per-bin median count", na, f->hit, f->within, f->mae, na);
  }
  if (const auto* f = find_row(report.heads[2], "baseline")) {
    row("per-bin mode strategy", na, na, na, na, f->hit);
  }
  family_tables(report);
  std::cout << "\nHeads chosen per fit:\n";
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
  auto* draws = cmd->add_option("--draws", a->draws,
                                "Draws of the outer folds (seed, seed + 1, ...; default 1)")
                    ->check(CLI::Range(1, 100));
  auto* split = cmd->add_option("--split", a->split,
                                "CSV of a fixed split (take or file, and half or the seed's "
                                "target_index): fit on each half, score the other")
                    ->excludes(folds)
                    ->excludes(draws);
  cmd->add_flag("--leave-one-subject-out", a->loso, "One fold per subject (needs --subjects)")
      ->excludes(folds)
      ->excludes(split);
  cmd->add_option("--subjects", a->subjects, "CSV pattern,subject[,aggregate_only[,attribution]]");
  cmd->add_option("--repeats", a->repeats,
                  "CSV of repeated trials (take or file, group or target_index): their "
                  "agreement bound");
  cmd->add_option("--max-reach", a->max_reach,
                  "Farthest target used, body heights (default: every target)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--admission-z", a->admission_z,
                  "A candidate must beat the baseline's hit rate by this many standard errors "
                  "(default 1.645: one-sided 5 %)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--selection-z", a->selection_z,
                  "A simpler candidate is kept within this many standard errors of the best loss "
                  "(default 1)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--cv-repeats", a->cv_repeats,
                  "Repeats of each fit's model selection (default 3)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--seed", a->seed, "Seed of the outer folds (default 2016)");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace holostep::cli
