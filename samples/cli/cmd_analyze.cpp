// `holostep analyze FILE...`: the stance analysis of each take, written as DIR/<take>.take.json.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include "analysis/figures/criteria_csv.h"
#include "analysis/io/atomic_file.h"
#include "analysis/io/readers.h"
#include "analysis/model/episodes.h"
#include "analysis/stance/analysis_input.h"
#include "analysis/stance/analyze_take.h"
#include "analysis/stance/helper_thread.h"
#include "analysis/stance/take_json.h"
#include "samples/cli/commands.h"
#include "samples/cli/parallel_batch.h"

namespace holostep::cli {
namespace {

struct AnalyzeArgs {
  std::vector<std::string> files;
  std::string markers = "auto";
  std::string out = "holostep-out";
  std::string calibration;  // "A:B" frames
  double body_height = 0.0;
  double threshold = 0.0;
  double max_gap = -1.0;
  double strike_speed = 0.0;
  double off_speed = 0.0;
  double contact_height = 0.0;
  unsigned jobs = 0;
  unsigned take_threads = 0;  // 0: 2 when a core is left over per job, else 1
  bool dump_criteria = false;
  bool motion = false;  // --motion: <take>.motion.json (holostep.take-motion/1) for the preview
  bool quiet = false;
  bool episodes = false;   // --episodes: split sessions at their rests
  double max_reach = 0.4;  // --max-reach, body heights
};

// --episodes: writes the take's episodes (or the take with its episode block) and says what it
// did, every episode not used counted with its reason.
bool write_episodes(const stance::Take& take, const stance::PelvisPath& path, double max_reach,
                    const std::string& base, std::string& summary, std::string& err) {
  model::EpisodeSettings es;
  es.max_reach_bh = max_reach;
  const model::SessionSplit split = model::split_session(take, path, es);
  std::ostringstream o;
  auto write = [&](const model::TakeRecord& r, const std::string& file) {
    nlohmann::json j = stance::take_to_json(r.take);
    model::add_episode_block(j, r.episode);
    auto w = io::write_atomically(file, j.dump(1) + "\n");
    if (!w.ok()) err = w.error().message();
    return w.ok();
  };
  if (split.episodes.empty()) {
    model::EpisodeInfo info;
    info.present = true;
    info.session = take.name;
    info.motion_end_s = take.frames > 0 ? static_cast<double>(take.frames - 1) / take.rate_hz : 0.0;
    info.in_range = false;
    info.out_of_range_reason = split.not_rest_to_rest.empty()
                                   ? "not rest to rest: no movement between two rests"
                                   : split.not_rest_to_rest.front();
    if (!write({base + ".take.json", take, info}, base + ".take.json")) return false;
    o << "  episodes: none rest to rest; " << info.out_of_range_reason << "\n";
  } else if (split.single) {
    if (!write(split.episodes.front(), base + ".take.json")) return false;
    const model::EpisodeInfo& e = split.episodes.front().episode;
    o << "  episodes: 1 (the take itself)" << (e.in_range ? "" : ", " + e.out_of_range_reason)
      << "\n";
  } else {
    int in_range = 0;
    for (const model::TakeRecord& r : split.episodes) {
      if (!write(r, base + ".ep" + std::to_string(r.episode.index) + ".take.json")) return false;
      in_range += r.episode.in_range ? 1 : 0;
    }
    o << "  episodes: " << split.episodes.size() << " rest to rest (" << in_range << " in range), "
      << split.rests.size() << " rests\n";
    for (const model::TakeRecord& r : split.episodes) {
      if (!r.episode.in_range)
        o << "    " << r.take.name << ": " << r.episode.out_of_range_reason << "\n";
    }
  }
  for (const std::string& why : split.not_rest_to_rest) {
    if (!split.episodes.empty()) o << "    not used: " << why << "\n";
  }
  summary += o.str();
  return true;
}

std::string summary(const stance::Take& t) {
  std::ostringstream o;
  o.precision(3);
  o << t.name << ": " << t.stances.size() << " stances, steps " << t.step_count
    << ", starting foot " << (t.starting_foot ? stance::to_string(*t.starting_foot) : "none")
    << ", target (" << t.dx_m << ", " << t.dy_m << ") m, gamma " << t.gamma_deg << " deg, "
    << stance::to_string(t.strategy) << "\n";
  o << "  body height " << t.body_height_m << " m: " << t.body_height_source << "\n";
  for (const stance::Stance& s : t.stances) {
    o << "  " << (s.foot == stance::Foot::kLeft ? "L" : "R") << " " << s.start_s << "-" << s.end_s
      << " s  contact " << s.contact_start_s << "-" << s.contact_end_s << " s  at (" << s.pose.x_m
      << ", " << s.pose.y_m << ") m, " << s.pose.heading_rad * 57.29577951308232 << " deg\n";
  }
  for (const std::string& w : t.warnings) o << "  warning: " << w << "\n";
  return o.str();
}

bool parse_calibration(const std::string& text, stance::CalibrationSettings& cal,
                       std::string& error) {
  long a = -1;
  long b = -1;
  char colon = 0;
  std::istringstream in(text);
  if (!(in >> a >> colon >> b) || colon != ':' || a < 0 || b < a) {
    error = "--calibration takes FIRST:LAST frames (0-based, FIRST <= LAST), got '" + text + "'";
    return false;
  }
  cal.user_first_frame = a;
  cal.user_last_frame = b;
  return true;
}

int run(const AnalyzeArgs& args) {
  stance::AnalysisSettings settings;
  if (args.body_height != 0.0) settings.body.body_height_m = args.body_height;
  if (args.threshold != 0.0) settings.stance.threshold_per480 = args.threshold;
  if (args.max_gap >= 0.0) settings.stance.max_gap_s = args.max_gap;
  if (args.strike_speed > 0.0) settings.contact.strike_speed_mps = args.strike_speed;
  if (args.off_speed > 0.0) settings.contact.off_speed_mps = args.off_speed;
  if (args.contact_height > 0.0) settings.contact.low_height_m = args.contact_height;
  std::string error;
  if (!args.calibration.empty() &&
      !parse_calibration(args.calibration, settings.calibration, error)) {
    std::cerr << "holostep analyze: " << error << "\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  if (ec) {
    std::cerr << "holostep analyze: cannot create output folder " << args.out << ": "
              << ec.message() << "\n";
    return 2;
  }
  std::vector<std::string> summaries(args.files.size());
  // A take gets a helper thread when every job can have two cores (one take on a multi-core
  // machine); results are the same either way (AnalyzeTakeJob::helper).
  const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
  const std::size_t jobs = std::min<std::size_t>(args.jobs == 0 ? cores : args.jobs,
                                                 std::max<std::size_t>(1, args.files.size()));
  const bool helpers = args.take_threads == 0 ? 2 * jobs <= cores : args.take_threads >= 2;
  // Built once per batch, not per file: the label filters sort every preset's labels.
  const io::ReadOptions read_options = stance::analysis_read_options(args.markers);
  const BatchOutcome outcome =
      run_batch(args.files.size(), args.jobs, !args.quiet, [&](std::size_t i, std::string& err) {
        // One helper per batch worker thread, made on its first take.
        thread_local std::unique_ptr<stance::HelperThread> helper;
        if (helpers && helper == nullptr) helper = std::make_unique<stance::HelperThread>();
        const std::string& file = args.files[i];
        auto capture = io::read_capture(file, read_options);
        if (!capture.ok()) {
          err = capture.error().message();
          return false;
        }
        stance::FrameCriteria criteria;
        stance::AnalyzeTakeJob job;
        job.capture = &capture.value();
        job.markers = args.markers;
        job.settings = settings;
        job.criteria = args.dump_criteria ? &criteria : nullptr;
        job.helper = helper.get();
        stance::PelvisPath pelvis;
        job.pelvis_path = args.episodes ? &pelvis : nullptr;
        stance::TakeMotion motion;
        job.motion = args.motion ? &motion : nullptr;
        auto take = job.Run();
        if (!take.ok()) {
          err = take.error().message();
          return false;
        }
        const std::string base =
            (std::filesystem::path(args.out) / std::filesystem::path(file).stem()).string();
        std::string episode_summary;
        if (args.episodes) {
          if (!write_episodes(take.value(), pelvis, args.max_reach, base, episode_summary, err)) {
            return false;
          }
        }
        auto written = args.episodes ? io::Result<bool>(true)
                                     : stance::write_take_json(take.value(), base + ".take.json");
        if (written.ok() && args.dump_criteria) {
          written = io::write_atomically(base + ".criteria.csv",
                                         figures::criteria_csv_text(criteria, take->rate_hz));
        }
        if (written.ok() && args.motion) {
          written = stance::write_take_motion_json(motion, take->name, base + ".motion.json");
        }
        if (!written.ok()) {
          err = written.error().message();
          return false;
        }
        summaries[i] = summary(take.value()) + episode_summary;
        return true;
      });
  for (const std::string& s : summaries) std::cout << s;
  for (const std::string& e : outcome.errors) std::cerr << "holostep analyze: " << e << "\n";
  if (outcome.failed > 0) {
    std::cerr << "holostep analyze: " << outcome.failed << " of " << args.files.size()
              << " takes failed\n";
    return 1;
  }
  return 0;
}

}  // namespace

void register_analyze(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "analyze", "Detect stances, contacts, starting foot, steps, target and strategy per take");
  cmd->add_option("files", args->files, "Capture files (.c3d .trc .bvh)")->required();
  cmd->add_option("--markers", args->markers, "Marker-set preset or JSON file (default: auto)");
  cmd->add_option("--body-height", args->body_height, "Body height in metres (default: estimated)")
      ->check(CLI::Range(0.5, 2.5));
  cmd->add_option("--threshold", args->threshold,
                  "Stance threshold per 480 Hz frame (default 0.0002)")
      ->check(CLI::Range(1e-7, 1.0));
  cmd->add_option("--max-gap", args->max_gap, "Longest gap filled, seconds (default 0.25)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--strike-speed", args->strike_speed,
                  "Foot strike: a low foot point slower than this, m/s (default 0.25)")
      ->check(CLI::Range(0.01, 5.0));
  cmd->add_option("--off-speed", args->off_speed,
                  "Foot off: the last low foot point slower than this, m/s (default 1.2)")
      ->check(CLI::Range(0.01, 5.0));
  cmd->add_option("--contact-height", args->contact_height,
                  "... and within this of its lowest height, m (default 0.03)")
      ->check(CLI::Range(0.001, 0.5));
  cmd->add_option("--calibration", args->calibration,
                  "Calibration frames FIRST:LAST (default: first still window)");
  cmd->add_option("--out", args->out, "Output folder (default holostep-out)");
  cmd->add_option("--jobs", args->jobs, "Parallel takes (default: all cores)");
  cmd->add_option("--take-threads", args->take_threads,
                  "Threads per take, 1 or 2 (default: 2 when each job has two cores)")
      ->check(CLI::Range(1, 2));
  cmd->add_flag("--dump-criteria", args->dump_criteria,
                "Also write <take>.criteria.csv with per-frame V, C and state");
  cmd->add_flag(
      "--motion", args->motion,
      "Also write <take>.motion.json: feet, pelvis and head at 60 Hz for the web preview");
  cmd->add_flag("--quiet", args->quiet, "No progress line");
  cmd->add_flag("--episodes", args->episodes,
                "Split sessions at rests: DIR/<take>.ep<N>.take.json per episode (a take of one "
                "episode keeps <take>.take.json), each with an episode block");
  cmd->add_option("--max-reach", args->max_reach,
                  "--episodes: farther targets are out of range, body heights (default 0.4)")
      ->check(CLI::Range(0.01, 10.0));
  cmd->callback([args, &exit_code] { exit_code = run(*args); });
}

}  // namespace holostep::cli
