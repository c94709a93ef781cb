// Reading throughput of read_c3d (MB/s of file bytes) on the developer C3D files and on a
// synthetic 10-minute take (480 Hz, 19 markers, 288000 frames) written once with write_c3d.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/io/readers.h"
#include "analysis/io/writers.h"

namespace {

using holostep::io::Capture;

void read_file(benchmark::State& state, const std::string& path) {
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  for (auto _ : state) {
    auto r = holostep::io::read_c3d(path);
    if (!r.ok()) {
      state.SkipWithError(r.error().message().c_str());
      break;
    }
    benchmark::DoNotOptimize(r->markers.data());
  }
  state.SetBytesProcessed(state.iterations() * bytes);
  state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
}

Capture ten_minute_take() {
  Capture c;
  c.rate_hz = 480;
  c.frames = 288000;
  for (int m = 0; m < 19; ++m) {
    holostep::io::Trajectory t;
    char label[8];
    std::snprintf(label, sizeof label, "M%03d", m);
    t.label = label;
    t.xyz.resize(3 * c.frames);
    t.residual.assign(c.frames, 0.001f);
    for (std::size_t f = 0; f < c.frames; ++f) {
      const double s = static_cast<double>(f) / c.rate_hz;
      t.xyz[3 * f] = static_cast<float>(std::sin(0.7 * s + m));
      t.xyz[3 * f + 1] = static_cast<float>(std::cos(0.4 * s + m));
      t.xyz[3 * f + 2] = static_cast<float>(0.1 * m);
    }
    c.markers.push_back(std::move(t));
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string shared = HOLOSTEP_SHARED_DATA;
  const std::vector<std::string> dev_files = {"btkdata-c3d/PiG_Motion-FlatFoot-Full.c3d",
                                              "btkdata-c3d/FunctionalWalk.c3d",
                                              "btkdata-c3d/sub_labels.c3d",
                                              "opensim-core-gait/walking2.c3d",
                                              "c3d-org-samples/Sample01_Eb015pr.c3d",
                                              "c3d-org-samples/Sample01_Eb015vi.c3d",
                                              "c3d-org-samples/Sample02_dec_real.c3d",
                                              "epfl-stepping-subject12/101.c3d"};
  for (const auto& rel : dev_files) {
    const std::string path = shared + "/" + rel;
    if (!std::filesystem::exists(path)) {
      std::fprintf(stderr, "skipping %s: not present\n", path.c_str());
      continue;
    }
    benchmark::RegisterBenchmark(("read_c3d/" + rel).c_str(), read_file, path)
        ->Unit(benchmark::kMillisecond);
  }

  // Written once per run; both storages, since integer decoding is a different loop.
  const Capture take = ten_minute_take();
  for (auto storage : {holostep::io::C3dStorage::kFloat, holostep::io::C3dStorage::kInteger}) {
    const bool is_float = storage == holostep::io::C3dStorage::kFloat;
    const std::string path = std::string("/tmp/holostep_read_bench_10min_480hz_") +
                             (is_float ? "float" : "int") + ".c3d";
    holostep::io::C3dWriteOptions opt;
    opt.storage = storage;
    auto w = holostep::io::write_c3d(take, path, opt);
    if (!w.ok()) {
      std::fprintf(stderr, "cannot write %s: %s\n", path.c_str(), w.error().message().c_str());
      return 1;
    }
    benchmark::RegisterBenchmark(
        (std::string("read_c3d/synthetic_10min_480Hz_19markers_") + (is_float ? "float" : "int"))
            .c_str(),
        read_file, path)
        ->Unit(benchmark::kMillisecond);
  }

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
