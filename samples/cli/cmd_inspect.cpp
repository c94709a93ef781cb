// `holostep inspect FILE... [--json] [--markers PRESET|file.json]`: what is in each capture and
// which markers the analysis would use. One bad file does not stop the others.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/io/json_text.h"
#include "samples/cli/commands.h"
#include "samples/cli/inspect_report.h"

namespace holostep::cli {
namespace {

struct InspectArgs {
  std::vector<std::string> files;
  bool json = false;
  std::string markers = "auto";
};

int run_inspect(const InspectArgs& args) {
  auto choice = parse_marker_choice(args.markers);
  if (!choice) {
    // A bad --markers argument would fail every file the same way: say it once.
    std::cerr << "holostep inspect: --markers: " << choice.error().message() << "\n";
    return 2;
  }
  int status = 0;
  nlohmann::json all = nlohmann::json::array();
  for (const auto& file : args.files) {
    nlohmann::json report = inspect_file(file, *choice);
    const bool failed = report_failed(report);
    if (failed) {
      status = 1;
    }
    if (args.json) {
      all.push_back(std::move(report));
    } else if (failed && !report.contains("format")) {
      std::cerr << "holostep inspect: " << report["error"].get<std::string>() << "\n";
    } else {
      if (failed) {
        std::cerr << "holostep inspect: " << report["error"].get<std::string>() << "\n";
      }
      std::cout << inspect_text(report) << std::flush;
    }
  }
  if (args.json) {
    std::cout << io::json_text(all, 2) << "\n";
  }
  return status;
}

}  // namespace

void register_inspect(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<InspectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "inspect", "Describe capture files: format, sampling, markers, marker set, events, plates");
  cmd->add_option("files", args->files, "Capture files (.c3d .trc .mot .sto .bvh)")->required();
  cmd->add_flag("--json", args->json, "Print a JSON array, one object per file");
  cmd->add_option("--markers", args->markers,
                  "Marker set: auto (default), a preset (" + io::marker_preset_names() +
                      "), labels or position (one rule of auto), or a marker-set .json file");
  cmd->callback([args, &exit_code] { exit_code = run_inspect(*args); });
}

}  // namespace holostep::cli
