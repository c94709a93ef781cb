#include "samples/cli/demo_takes.h"

#include <filesystem>

#include "analysis/figures/criteria_csv.h"
#include "analysis/io/atomic_file.h"
#include "analysis/io/readers.h"
#include "analysis/io/writers.h"
#include "analysis/stance/analysis_input.h"
#include "analysis/stance/analyze_take.h"
#include "analysis/stance/take_json.h"
#include "analysis/synth/scenarios.h"
#include "analysis/synth/synthetic_take.h"
#include "analysis/synth/truth_json.h"

namespace holostep::cli {

namespace fs = std::filesystem;

io::Result<AnalysedTake> analyse_capture(const std::string& capture, const std::string& dir,
                                         const std::string& stem) {
  auto read = io::read_capture(capture, stance::analysis_read_options("auto"));
  if (!read) return read.error();
  stance::FrameCriteria criteria;
  stance::AnalyzeTakeJob job;
  job.capture = &read.value();
  job.criteria = &criteria;
  std::string why;
  if (!job.Validate(why)) return io::ReadError{capture, "", why};
  auto take = job.Run();
  if (!take) {
    const io::ReadError& e = take.error();
    if (e.file == capture) return e;
    return io::ReadError{capture, "", "cannot be analysed: " + e.message()};
  }
  AnalysedTake out;
  out.capture_path = capture;
  out.take_path = (fs::path(dir) / (stem + ".take.json")).string();
  out.criteria_path = (fs::path(dir) / (stem + ".criteria.csv")).string();
  auto written = stance::write_take_json(take.value(), out.take_path);
  if (written) {
    written = io::write_atomically(out.criteria_path,
                                   figures::criteria_csv_text(criteria, take->rate_hz));
  }
  if (!written) return written.error();
  out.take = std::move(take.value());
  return out;
}

io::Result<std::string> write_synthetic_capture(const std::string& scenario,
                                                const std::string& dir) {
  auto script = synth::make_scenario(scenario);
  if (!script) return script.error();
  const synth::TakeOptions options;  // 480 Hz, the seed's marker layout, no noise
  auto take = synth::generate_take(script.value(), options);
  if (!take) return take.error();
  const std::string c3d = (fs::path(dir) / (scenario + ".c3d")).string();
  auto written = io::write_c3d(take->capture, c3d);
  if (written) {
    written = synth::write_truth_json(take->truth, options,
                                      (fs::path(dir) / (scenario + ".truth.json")).string());
  }
  if (!written) return written.error();
  return c3d;
}

}  // namespace holostep::cli
