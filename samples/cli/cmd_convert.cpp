// `holostep convert IN OUT [--format csv|trc]`: rewrite a capture's markers as CSV or TRC. The
// writers publish OUT atomically, so a failed run never leaves half a file behind.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "analysis/io/readers.h"
#include "analysis/io/writers.h"
#include "samples/cli/commands.h"

namespace holostep::cli {
namespace {

struct ConvertArgs {
  std::string input;
  std::string output;
  std::string format;  // empty: from OUT's extension
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

int run_convert(const ConvertArgs& args) {
  std::string format = lower(args.format);
  if (format.empty()) {
    format = lower(std::filesystem::path(args.output).extension().string());
    if (!format.empty()) {
      format.erase(0, 1);
    }
  }
  if (format != "csv" && format != "trc") {
    std::cerr << "holostep convert: " << args.output << ": cannot tell the output format from '"
              << format << "'; use an .csv or .trc name, or --format csv|trc\n";
    return 2;
  }
  auto capture = io::read_capture(args.input);
  if (!capture) {
    std::cerr << "holostep convert: " << capture.error().message() << "\n";
    return 1;
  }
  if (capture->markers.empty()) {
    std::cerr << "holostep convert: warning: " << args.input
              << " has no marker trajectories; the output holds only the frame and time columns\n";
  }
  auto written =
      format == "csv" ? io::write_csv(*capture, args.output) : io::write_trc(*capture, args.output);
  if (!written) {
    std::cerr << "holostep convert: " << written.error().message() << "\n";
    return 1;
  }
  std::cout << "wrote " << args.output << " (" << format << ", " << capture->markers.size()
            << " markers, " << capture->frames << " frames at " << capture->rate_hz << " Hz)\n";
  return 0;
}

}  // namespace

void register_convert(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand("convert", "Write a capture's markers as CSV or TRC");
  cmd->add_option("input", args->input, "Capture file (.c3d .trc .mot .sto .bvh)")->required();
  cmd->add_option("output", args->output, "Output file (.csv or .trc)")->required();
  cmd->add_option("--format", args->format, "csv or trc (default: from OUT's extension)")
      ->check(CLI::IsMember({"csv", "trc"}, CLI::ignore_case));
  cmd->callback([args, &exit_code] { exit_code = run_convert(*args); });
}

}  // namespace holostep::cli
