// `holostep calibrate FILE... --truth GT.json`: sweeps the stance threshold over takes with
// reference contacts and reports containment, F1 and contact timing error per threshold.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "analysis/io/json_text.h"
#include "analysis/io/readers.h"
#include "analysis/stance/analyze_take.h"
#include "analysis/stance/stance_scoring.h"
#include "samples/cli/commands.h"

namespace holostep::cli {
namespace {

struct CalibrateArgs {
  std::vector<std::string> files;
  std::string truth;
  std::string markers = "auto";
  std::vector<double> thresholds;
  double from = 0.0001;
  double to = 0.003;
  int steps = 12;
  double tolerance_s = 0.02;
  bool json = false;
};

// holostep.groundtruth/1: {"files": {"<stem>": {"stances": [{foot, start_s, end_s, complete}]}}}
bool load_truth(const std::string& path,
                std::map<std::string, std::vector<stance::ReferenceContact>>& out,
                std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  nlohmann::json j;
  try {
    in >> j;
    for (const auto& [name, file] : j.at("files").items()) {
      auto& list = out[name];
      for (const auto& s : file.at("stances")) {
        stance::ReferenceContact r;
        r.foot =
            s.at("foot").get<std::string>() == "left" ? stance::Foot::kLeft : stance::Foot::kRight;
        r.start_s = s.at("start_s").get<double>();
        r.end_s = s.at("end_s").get<double>();
        r.complete = s.value("complete", true);
        list.push_back(r);
      }
    }
  } catch (const std::exception& e) {
    error = path + ": not a holostep.groundtruth/1 file: " + e.what();
    return false;
  }
  return true;
}

int run(const CalibrateArgs& args) {
  std::map<std::string, std::vector<stance::ReferenceContact>> truth;
  std::string error;
  if (!load_truth(args.truth, truth, error)) {
    std::cerr << "holostep calibrate: " << error << "\n";
    return 2;
  }
  std::vector<double> thresholds = args.thresholds;
  if (thresholds.empty()) {
    // Geometric steps: the useful thresholds span an order of magnitude or more.
    for (int i = 0; i < args.steps; ++i) {
      const double t = args.steps == 1 ? 0.0 : double(i) / (args.steps - 1);
      thresholds.push_back(args.from * std::pow(args.to / args.from, t));
    }
  }
  std::vector<io::Capture> captures;
  std::vector<std::string> names;
  int status = 0;
  for (const std::string& f : args.files) {
    const std::string stem = std::filesystem::path(f).stem().string();
    if (!truth.count(stem)) {
      std::cerr << "holostep calibrate: " << f << ": no reference contacts for '" << stem << "' in "
                << args.truth << "; skipped\n";
      continue;
    }
    auto c = io::read_capture(f);
    if (!c.ok()) {
      std::cerr << "holostep calibrate: " << c.error().message() << "\n";
      status = 1;
      continue;
    }
    captures.push_back(std::move(c.value()));
    names.push_back(stem);
  }
  nlohmann::json rows = nlohmann::json::array();
  if (!args.json) {
    std::printf("%-12s %8s %12s %9s %6s %16s %16s\n", "threshold", "contacts", "containment",
                "spanning", "F1", "|start err| ms", "|end err| ms");
  }
  for (double thr : thresholds) {
    stance::StanceScore total;
    for (std::size_t i = 0; i < captures.size(); ++i) {
      stance::AnalyzeTakeJob job;
      job.capture = &captures[i];
      job.markers = args.markers;
      job.settings.stance.threshold_per480 = thr;
      auto take = job.Run();
      if (!take.ok()) {
        std::cerr << "holostep calibrate: " << take.error().message() << "\n";
        status = 1;
        continue;
      }
      accumulate(total, stance::score_stances(take->stances, truth[names[i]], args.tolerance_s));
    }
    std::vector<double> abs_start;
    std::vector<double> abs_end;
    for (double e : total.start_error_s) abs_start.push_back(std::fabs(e) * 1000.0);
    for (double e : total.end_error_s) abs_end.push_back(std::fabs(e) * 1000.0);
    const double ms = stance::median(abs_start);
    const double me = stance::median(abs_end);
    if (args.json) {
      rows.push_back({{"threshold_per480", thr},
                      {"contacts", total.reference},
                      {"contained", total.contained},
                      {"spanning", total.spanning},
                      {"f1", total.f1()},
                      {"median_abs_start_error_ms", ms},
                      {"median_abs_end_error_ms", me}});
    } else {
      std::printf("%-12.6g %8d %7d/%-4d %9d %6.3f %16.1f %16.1f\n", thr, total.reference,
                  total.contained, total.reference, total.spanning, total.f1(), ms, me);
    }
  }
  if (args.json) std::cout << io::json_text(rows, 1) << "\n";
  return status;
}

}  // namespace

void register_calibrate(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Sweep the stance threshold over takes with reference contacts");
  cmd->add_option("files", args->files, "Capture files with reference contacts")->required();
  cmd->add_option("--truth", args->truth, "Reference contacts (holostep.groundtruth/1 JSON)")
      ->required();
  cmd->add_option("--markers", args->markers, "Marker-set preset or JSON (default auto)");
  cmd->add_option("--thresholds", args->thresholds, "Explicit thresholds per 480 Hz frame");
  cmd->add_option("--from", args->from, "Lowest threshold (default 0.0001)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--to", args->to, "Highest threshold (default 0.003)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--steps", args->steps, "Geometric steps (default 12)")
      ->check(CLI::Range(1, 200));
  cmd->add_option("--tolerance", args->tolerance_s, "Containment tolerance, s (default 0.02)");
  cmd->add_flag("--json", args->json, "Machine-readable rows");
  cmd->callback([args, &exit_code] { exit_code = run(*args); });
}

}  // namespace holostep::cli
