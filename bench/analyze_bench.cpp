// The whole stance analysis per take (read -> Take) on the developer files and on a 60 s, 480 Hz
// synthetic stepping take, the same inputs as bench/python/run_peer.py measures for the SciPy peer.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "analysis/io/batch_heap.h"
#include "analysis/io/readers.h"
#include "analysis/io/writers.h"
#include "analysis/stance/analysis_input.h"
#include "analysis/stance/analyze_take.h"
#include "analysis/stance/helper_thread.h"
#include "analysis/synth/synthetic_take.h"

namespace {

namespace fs = std::filesystem;
using holostep::stance::AnalyzeTakeJob;

// `full_read`: every point and the analog data, as a general reader would; otherwise what
// `holostep analyze` reads (analysis_read_options).
// `helper`: a second thread for the take (AnalyzeTakeJob::helper), as `holostep analyze` gives a
// lone take on a machine with a spare core.
void analyze_file(benchmark::State& state, const std::string& path, bool full_read,
                  holostep::stance::HelperThread* helper) {
  const holostep::io::ReadOptions options =
      full_read ? holostep::io::ReadOptions{} : holostep::stance::analysis_read_options();
  for (auto _ : state) {
    auto capture = holostep::io::read_capture(path, options);
    if (!capture.ok()) {
      state.SkipWithError(capture.error().message().c_str());
      break;
    }
    AnalyzeTakeJob job;
    job.capture = &capture.value();
    job.helper = helper;
    auto take = job.Run();
    if (!take.ok()) {
      state.SkipWithError(take.error().message().c_str());
      break;
    }
    benchmark::DoNotOptimize(take->stances.data());
  }
}

// Steps forward and back, alternating feet, for 60 s: 0.5 s swings, 0.45 s double support.
std::string sixty_second_take() {
  std::string path = (fs::temp_directory_path() / "holostep_bench_60s_480hz.c3d").string();
  if (fs::exists(path)) return path;
  holostep::synth::StepScript script;
  script.name = "bench-60s";
  double t = 0.8;
  int i = 0;
  while (t < 58.0) {
    const auto foot = i % 2 == 0 ? holostep::synth::Foot::kLeft : holostep::synth::Foot::kRight;
    const double x = foot == holostep::synth::Foot::kLeft ? -0.1 : 0.1;
    const double y = (i / 2) % 2 == 0 ? 0.3 : 0.0;
    script.steps.push_back(holostep::synth::step_to(foot, t, 0.5, x, y, 0.0));
    t += 0.95;
    ++i;
  }
  holostep::synth::TakeOptions options;
  options.rate_hz = 480.0;
  options.noise_mm = 0.5;
  auto take = holostep::synth::generate_take(script, options);
  if (!take.ok() || !holostep::io::write_c3d(take->capture, path).ok()) return "";
  return path;
}

// Names: analyze/ (one thread), analyze_full_read/ (one thread, every point and the analog data),
// analyze_2threads/ (with a helper thread: wall time, and CPU time of both threads).
void register_one(const std::string& stem, const std::string& path,
                  holostep::stance::HelperThread* helper) {
  for (bool full : {false, true}) {
    benchmark::RegisterBenchmark(
        ("analyze" + std::string(full ? "_full_read/" : "/") + stem).c_str(), analyze_file, path,
        full, nullptr)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark(("analyze_2threads/" + stem).c_str(), analyze_file, path, false,
                               helper)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MeasureProcessCPUTime();
}

void register_all(holostep::stance::HelperThread* helper) {
  const fs::path data(HOLOSTEP_SHARED_DATA);
  for (const char* rel :
       {"btkdata-c3d/FunctionalWalk.c3d", "btkdata-c3d/PiG_Motion-FlatFoot-Full.c3d",
        "btkdata-c3d/sub_labels.c3d", "opensim-core-gait/walking2.c3d",
        "opensim-core-gait/subject01_walk1.trc", "epfl-stepping-subject12/101.c3d",
        "epfl-stepping-subject12/171.c3d", "epfl-stepping-subject12/313.c3d",
        "cmu-stepping/131_02.bvh", "100style-transitions/Neutral_TR1.bvh",
        "bandai-namco-motion-nc/dataset-1_walk_normal_001.bvh"}) {
    const fs::path p = data / rel;
    if (fs::exists(p)) register_one(p.stem().string(), p.string(), helper);
  }
  const std::string synthetic = sixty_second_take();
  if (!synthetic.empty()) register_one("synthetic_60s_480hz", synthetic, helper);
}

}  // namespace

int main(int argc, char** argv) {
  // As `holostep analyze` does (batch_heap.h); --benchmark_filter=... with
  // HOLOSTEP_BENCH_DEFAULT_HEAP=1 measures glibc's default policy instead.
  if (std::getenv("HOLOSTEP_BENCH_DEFAULT_HEAP") == nullptr) {
    holostep::io::keep_freed_memory_for_reuse();
  }
  holostep::stance::HelperThread helper;
  register_all(&helper);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
