// Cost of the per-frame stages of the stance analysis in isolation, to see where a take's time
// goes (analyze_bench times the whole take): the rigid fit of a foot cloud, by the quaternion
// route and by the Jacobi SVD it replaced, and the zero-phase filter of one pose signal.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <span>
#include <vector>

#include "analysis/stance/butterworth.h"
#include "analysis/stance/filtfilt.h"
#include "analysis/stance/rigid_fit.h"

namespace {

using holostep::stance::best_rotation;
using holostep::stance::best_rotation_svd;

// Cross-covariances of a 4-marker foot seen in 1024 poses with 1 mm of noise, and their bounds.
struct FitInputs {
  std::vector<Eigen::Matrix3d> h;
  std::vector<double> bound;
};

FitInputs make_fit_inputs() {
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0.0, 1.0);
  const Eigen::Vector3d ref[4] = {
      {-0.10, 0.0, 0.03}, {0.12, 0.04, 0.02}, {0.12, -0.04, 0.02}, {-0.02, 0.0, 0.08}};
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : ref) centroid += p / 4.0;
  FitInputs in;
  for (int i = 0; i < 1024; ++i) {
    const Eigen::Matrix3d rot = Eigen::Quaterniond(g(rng), 0.2 * g(rng), 0.2 * g(rng), g(rng))
                                    .normalized()
                                    .toRotationMatrix();
    Eigen::Vector3d cur[4];
    Eigen::Vector3d qm = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) {
      cur[k] = rot * ref[k] + 0.001 * Eigen::Vector3d(g(rng), g(rng), g(rng));
      qm += cur[k] / 4.0;
    }
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    double b = 0.0;
    for (int k = 0; k < 4; ++k) {
      h += (ref[k] - centroid) * (cur[k] - qm).transpose();
      b += 0.5 * ((ref[k] - centroid).squaredNorm() + (cur[k] - qm).squaredNorm());
    }
    in.h.push_back(h);
    in.bound.push_back(b);
  }
  return in;
}

void BM_RigidFitQuaternion(benchmark::State& state) {
  const FitInputs in = make_fit_inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(best_rotation(in.h[i], in.bound[i]));
    i = (i + 1) & 1023;
  }
}
BENCHMARK(BM_RigidFitQuaternion);

void BM_RigidFitJacobiSvd(benchmark::State& state) {
  const FitInputs in = make_fit_inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(best_rotation_svd(in.h[i]));
    i = (i + 1) & 1023;
  }
}
BENCHMARK(BM_RigidFitJacobiSvd);

// What registration runs: the heading direction of four fits at a time.
void BM_RigidFitDirectionsBatch(benchmark::State& state) {
  const FitInputs in = make_fit_inputs();
  const Eigen::Vector3d d(0.8, -0.6, 0.0);
  std::vector<Eigen::Vector3d> out(in.h.size());
  for (auto _ : state) {
    holostep::stance::best_rotated_directions(in.h, in.bound, d, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(in.h.size()));
}
BENCHMARK(BM_RigidFitDirectionsBatch);

// One foot coordinate of a 4 s, 480 Hz take through the order-3, 5 Hz zero-phase low-pass.
void BM_FiltfiltOneSignal(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<double> x(n);
  for (std::size_t f = 0; f < n; ++f) x[f] = std::sin(0.01 * static_cast<double>(f));
  const auto tf = holostep::stance::butterworth(3, 5.0, 480.0).value();
  for (auto _ : state) benchmark::DoNotOptimize(holostep::stance::filtfilt(tf, x));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
BENCHMARK(BM_FiltfiltOneSignal)->Arg(1966)->Arg(28800);

// N signals of a 4 s, 480 Hz take through filtfilt_in_place (interleaved); items = samples.
void BM_FiltfiltInPlace(benchmark::State& state) {
  const auto count = static_cast<std::size_t>(state.range(0));
  constexpr std::size_t kSamples = 1966;
  std::vector<std::vector<double>> x(count, std::vector<double>(kSamples));
  for (std::size_t s = 0; s < count; ++s) {
    for (std::size_t f = 0; f < kSamples; ++f) {
      x[s][f] = std::sin(0.01 * static_cast<double>(f * (s + 1)));
    }
  }
  const auto tf = holostep::stance::butterworth(3, 5.0, 480.0).value();
  std::vector<std::span<double>> spans(x.begin(), x.end());
  for (auto _ : state) benchmark::DoNotOptimize(holostep::stance::filtfilt_in_place(tf, spans));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count * kSamples));
}
BENCHMARK(BM_FiltfiltInPlace)->Arg(1)->Arg(3)->Arg(4)->Arg(8)->Arg(12);

}  // namespace

BENCHMARK_MAIN();
