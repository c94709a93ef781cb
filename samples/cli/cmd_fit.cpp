// `holostep fit TAKE_OR_DIR... --out MODEL.json`: the stepping model (holostep.model/1) from
// analysed takes (docs/model-format.md).
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "analysis/model/corpus.h"
#include "analysis/model/model_writer.h"
#include "samples/cli/commands.h"

namespace holostep::cli {
namespace {

struct FitArgs {
  std::vector<std::string> inputs;
  std::string out;
  std::string subjects;
  std::string note;
  bool aggregate_only = false;
  double max_reach = 0.0;
  int cv_folds = 10;
  int cv_repeats = 3;
  double selection_z = model::FitSettings{}.selection_noise_z;
  double admission_z = model::FitSettings{}.admission_noise_z;
  bool quiet = false;
};

std::string default_note(const model::ModelFit& fit) {
  std::map<std::string, int> per;
  for (const model::EpisodeSample& e : fit.samples)
    ++per[e.subject.empty() ? "(no subject)" : e.subject];
  std::string s = std::to_string(fit.samples.size()) + " episodes of " +
                  std::to_string(per.size()) + " subject" + (per.size() == 1 ? "" : "s") + ":";
  for (const auto& [id, n] : per) s += " " + id + " (" + std::to_string(n) + ")";
  return s + ".";
}

int run(const FitArgs& a) {
  model::CorpusOptions options;
  options.sample.max_reach_bh = a.max_reach;
  options.aggregate_only = a.aggregate_only;
  if (!a.subjects.empty()) {
    auto rules = model::read_subject_map(a.subjects);
    if (!rules.ok()) {
      std::cerr << "holostep fit: " << rules.error().message() << "\n";
      return 2;
    }
    options.subjects = rules.value();
  }
  model::Corpus corpus = model::load_corpus(a.inputs, options);
  for (const std::string& e : corpus.errors) std::cerr << "holostep fit: " << e << "\n";
  for (const std::string& s : corpus.skipped) {
    if (!a.quiet) std::cerr << "holostep fit: skipped " << s << "\n";
  }
  if (!corpus.skipped.empty()) {
    std::cerr << "holostep fit: " << corpus.skipped.size() << " episodes not fitted:";
    for (const auto& [why, n] : corpus.skipped_by_reason)
      std::cerr << " " << why << " " << n << ";";
    std::cerr << "\n";
  }
  if (corpus.unassigned > 0) {
    std::cerr << "holostep fit: " << corpus.unassigned
              << " takes match no --subjects rule (population only)\n";
  }
  if (corpus.samples.empty()) {
    std::cerr << "holostep fit: nothing usable: no episode to fit in " << corpus.files
              << " take files (" << corpus.errors.size() << " unreadable, " << corpus.skipped.size()
              << " out of range); no model written\n";
    return 2;
  }
  model::FitSettings settings;
  settings.max_reach_bh = a.max_reach;
  settings.cv_folds = a.cv_folds;
  settings.cv_repeats = a.cv_repeats;
  settings.selection_noise_z = a.selection_z;
  settings.admission_noise_z = a.admission_z;
  int duplicates = 0;
  const model::ModelFit fit = model::fit_model(std::move(corpus.samples), settings, duplicates);
  model::FitProvenance prov;
  prov.holostep_version = HOLOSTEP_VERSION;
  prov.note = (a.note.empty() ? "" : a.note + " ") + default_note(fit);
  prov.skipped = corpus.skipped_by_reason;
  prov.attribution = corpus.attribution;
  prov.duplicates = duplicates;
  auto written = model::write_model(a.out, fit, prov);
  if (!written.ok()) {
    std::cerr << "holostep fit: " << written.error().message() << "\n";
    return 2;
  }
  if (!a.quiet) {
    std::cout << a.out << ": " << fit.samples.size() << " episodes, " << fit.subjects.size()
              << " subjects, " << fit.exemplars.size() << " exemplars"
              << (duplicates > 0 ? ", " + std::to_string(duplicates) + " duplicates dropped" : "")
              << "\n  coverage: targets up to " << fit.population.coverage.ring_outer_bh.back()
              << " bh (beyond it, or where no fitted target is near, a plan is extrapolated)"
              << "\n  starting foot: " << fit.population.foot.chosen
              << "\n  step count: " << fit.population.count.chosen
              << "\n  strategy: " << fit.population.strategy.chosen << "\n";
  }
  return corpus.errors.empty() ? 0 : 1;
}

}  // namespace

void register_fit(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<FitArgs>();
  CLI::App* cmd =
      app.add_subcommand("fit", "Fit the stepping model (holostep.model/1) on analysed takes");
  cmd->add_option("inputs", a->inputs, "*.take.json files or folders of them")->required();
  cmd->add_option("--out", a->out, "Model file to write")->required();
  cmd->add_option(
      "--subjects", a->subjects,
      "CSV pattern,subject[,aggregate_only[,attribution]] (fnmatch on take name or source)");
  cmd->add_flag("--aggregate-only", a->aggregate_only,
                "Store no per-episode value (exemplars, kNN points) of any take");
  cmd->add_option("--max-reach", a->max_reach,
                  "Farthest target fitted, body heights (default: every target; the model's "
                  "coverage reaches as far as its data)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--cv-folds", a->cv_folds, "Folds of the model selection (default 10)")
      ->check(CLI::Range(2, 100));
  cmd->add_option("--admission-z", a->admission_z,
                  "A candidate must beat the baseline's hit rate by this many standard errors "
                  "(default 1.645: one-sided 5 %)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--selection-z", a->selection_z,
                  "A simpler candidate is kept within this many standard errors of the best loss "
                  "(default 1)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--cv-repeats", a->cv_repeats, "Repeats of the model selection (default 3)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--note", a->note, "Provenance note (what the data is)");
  cmd->add_flag("--quiet", a->quiet, "Only errors");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace holostep::cli
