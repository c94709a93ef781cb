// `holostep figures TAKE_OR_DIR... --model MODEL.json --out DIR`: the seed paper's figures as SVG
// (docs/figures.md): left-foot shares, step-count and strategy Voronoi maps, starting foot with
// the model's QDA contours, and one footprint / criterion figure per take.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/figures/criteria_csv.h"
#include "analysis/figures/figure_data.h"
#include "analysis/figures/figure_model_info.h"
#include "analysis/figures/figures.h"
#include "analysis/io/atomic_file.h"
#include "analysis/model/take_reader.h"
#include "analysis/stance/stance_settings.h"
#include "runtime/model/model_loader.h"
#include "samples/cli/commands.h"

namespace holostep::cli {
namespace {

namespace fs = std::filesystem;

struct FiguresArgs {
  std::vector<std::string> inputs;
  std::string model;
  std::string out = "holostep-figures";
  std::string label;
  double max_reach_bh = 1.0;
  double threshold = 0.0;
  bool no_take_figures = false;
  bool quiet = false;
};

constexpr const char* kTakeSuffix = ".take.json";

// "<dir>/<stem>.take.json" -> stem.
std::string take_stem(const std::string& path) {
  std::string name = fs::path(path).filename().string();
  const std::string suffix = kTakeSuffix;
  if (name.size() > suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    name.resize(name.size() - suffix.size());
  }
  return name;
}

// A file name made of the stem's safe characters, unique among `used`.
std::string figure_name(const std::string& stem, std::set<std::string>& used) {
  std::string base;
  for (char c : stem) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '-' || c == '_';
    base += safe ? c : '_';
  }
  if (base.empty() || base[0] == '.') base = "take" + base;
  std::string name = base;
  for (int k = 2; used.count(name) > 0; ++k) name = base + "-" + std::to_string(k);
  used.insert(name);
  return name;
}

struct CriteriaLookup {
  std::unique_ptr<figures::CriteriaTable> table;
  std::string path;
  std::string note;     // why there is no table
  std::string problem;  // a file that exists but cannot be used (reported on stderr)
};

CriteriaLookup find_criteria(const model::TakeRecord& r) {
  CriteriaLookup c;
  const fs::path dir = fs::path(r.path).parent_path();
  std::vector<std::string> candidates = {(dir / (take_stem(r.path) + ".criteria.csv")).string()};
  // An episode of a session: the session's criteria cover it.
  if (r.episode.present && !r.episode.session.empty()) {
    candidates.push_back((dir / (r.episode.session + ".criteria.csv")).string());
  }
  std::error_code ec;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (!fs::exists(candidates[k], ec)) continue;
    c.path = candidates[k];
    auto read = figures::read_criteria_csv(c.path);
    if (!read.ok()) {
      c.problem = read.error().message();
      c.note = "unreadable: " + c.problem;
      return c;
    }
    const stance::Take& t = r.take;
    const std::size_t expected = t.analysed_last_frame - t.analysed_first_frame + 1;
    if (k == 0 && read->rows() != expected) {
      c.problem = c.path + ": " + std::to_string(read->rows()) +
                  " rows, but the take's analysed range has " + std::to_string(expected) +
                  " frames (from another analysis?)";
      c.note = c.problem;
      return c;
    }
    c.table = std::make_unique<figures::CriteriaTable>(std::move(read.value()));
    return c;
  }
  c.path = candidates.front();
  c.note = fs::path(c.path).filename().string() +
           " is absent beside the take (holostep analyze --dump-criteria writes it)";
  return c;
}

int run(const FiguresArgs& args) {
  const char* me = "holostep figures: ";
  if (args.model.empty()) {
    std::cerr << me
              << "--model MODEL.json is required (the QDA contours come from it; `holostep "
                 "fit` writes one, `--model default` uses the built-in model)\n";
    return 2;
  }
  runtime::ModelResult<runtime::ModelPtr> loaded = args.model == "default"
                                                       ? runtime::load_default_model()
                                                       : runtime::load_model_file(args.model);
  if (!loaded.ok()) {
    std::cerr << me << "cannot use the model: " << loaded.error().message() << "\n";
    return 2;
  }
  const runtime::SteppingModel& model = *loaded.value();
  std::string model_json;
  if (args.model == "default") {
    model_json = std::string(runtime::default_model_json());
  } else {
    std::ifstream in(args.model, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    model_json = text.str();
  }
  const figures::ModelInfo info = figures::model_info(
      model, args.model == "default" ? "the built-in default model" : args.model, model_json);

  std::vector<std::string> errors;
  const std::vector<std::string> files = model::list_take_files(args.inputs, errors);
  std::size_t failures = errors.size();
  for (const std::string& e : errors) std::cerr << me << e << "\n";
  std::vector<model::TakeRecord> takes;
  for (const std::string& f : files) {
    auto r = model::read_take_json(f);
    if (!r.ok()) {
      std::cerr << me << r.error().message() << "\n";
      ++failures;
      continue;
    }
    takes.push_back(std::move(r.value()));
  }
  if (takes.empty()) {
    std::cerr << me << "no readable take file among the inputs (" << files.size()
              << " take files found)\n";
    return 2;
  }

  std::error_code ec;
  const fs::path out(args.out);
  fs::create_directories(out, ec);
  if (!args.no_take_figures) fs::create_directories(out / "takes", ec);
  if (ec) {
    std::cerr << me << "cannot create output folder " << args.out << ": " << ec.message() << "\n";
    return 2;
  }
  std::size_t written = 0;
  const auto write = [&](const fs::path& path, const std::string& svg) {
    auto w = io::write_atomically(path.string(), svg);
    if (!w.ok()) {
      std::cerr << me << w.error().message() << "\n";
      ++failures;
      return;
    }
    ++written;
    if (!args.quiet) std::cout << path.string() << "\n";
  };

  figures::FigureSettings settings;
  settings.max_reach_bh = args.max_reach_bh;
  settings.label = args.label;
  if (settings.label.empty()) {
    for (const std::string& in : args.inputs) {
      const fs::path p(in);
      const std::string name =
          (p.filename().empty() ? p.parent_path().filename() : p.filename()).string();
      if (!settings.label.empty()) settings.label += ", ";
      settings.label += name;
    }
    if (args.inputs.size() > 3) settings.label = std::to_string(args.inputs.size()) + " inputs";
  }
  const figures::FigureData data = figures::collect_episodes(takes, settings);
  write(out / "left_foot_percentage.svg", figures::left_foot_figure(data));
  write(out / "step_count_voronoi.svg", figures::step_count_voronoi_figure(data));
  write(out / "starting_foot_qda.svg", figures::starting_foot_qda_figure(data, info));
  write(out / "strategy_map.svg", figures::strategy_map_figure(data));

  std::size_t with_criteria = 0;
  if (!args.no_take_figures) {
    std::set<std::string> used;
    const double threshold =
        args.threshold > 0.0 ? args.threshold : stance::StanceSettings{}.threshold_per480;
    for (const model::TakeRecord& r : takes) {
      CriteriaLookup c = find_criteria(r);
      if (!c.problem.empty()) {
        std::cerr << me << c.problem << " (the figure of " << r.path << " is drawn without it)\n";
        ++failures;
      }
      figures::TakeFigureInput in;
      in.record = &r;
      in.criteria = c.table.get();
      in.criteria_note = c.note;
      in.criteria_path = c.path;
      in.threshold_per480 = threshold;
      with_criteria += c.table != nullptr ? 1 : 0;
      write(out / "takes" / (figure_name(take_stem(r.path), used) + ".svg"),
            figures::take_figure(in));
    }
  }
  std::cerr << me << written << " figures in " << args.out << " from " << takes.size() << " of "
            << files.size() << " take files (" << data.counts_line() << ")";
  if (!args.no_take_figures) {
    std::cerr << "; per-frame criteria for " << with_criteria << " of " << takes.size() << " takes";
  }
  std::cerr << "\n";
  return failures > 0 ? 1 : 0;
}

}  // namespace

void register_figures(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<FiguresArgs>();
  CLI::App* cmd = app.add_subcommand(
      "figures", "SVG figures of the seed paper from analysed takes and a model (docs/figures.md)");
  cmd->add_option("inputs", args->inputs, "*.take.json files or folders of them")->required();
  cmd->add_option("--model", args->model,
                  "Model file (holostep.model/1) for the QDA contours, or 'default'");
  cmd->add_option("--out", args->out, "Output folder (default holostep-figures)");
  cmd->add_option("--label", args->label, "Names the data in the titles (default: the inputs)");
  cmd->add_option("--max-reach", args->max_reach_bh,
                  "Leave out targets farther than this, body heights (default 1.0)")
      ->check(CLI::Range(0.01, 100.0));
  cmd->add_option("--threshold", args->threshold,
                  "Stance threshold drawn per take, per 480 Hz frame (default: the analysis's)")
      ->check(CLI::Range(1e-7, 1.0));
  cmd->add_flag("--no-take-figures", args->no_take_figures, "Only the population figures");
  cmd->add_flag("--quiet", args->quiet, "Do not list the files written");
  cmd->callback([args, &exit_code] { exit_code = run(*args); });
}

}  // namespace holostep::cli
