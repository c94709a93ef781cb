// The stepping model: `fit` on 10,000 synthetic episodes (aim <= 1 s) and one prediction of each
// runtime query (aim <= 1 us, no allocation: the `allocs` counter counts operator new calls per
// query). Results in docs/performance.md.
#include <benchmark/benchmark.h>

#include "tests/support/counting_operator_new.h"

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "analysis/model/model_fit.h"
#include "analysis/model/model_writer.h"
#include "analysis/model/synthetic_episodes.h"
#include "runtime/model/model_loader.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Every form of new counted (tests/support/counting_operator_new.h).
HOLOSTEP_COUNT_GLOBAL_NEW(g_allocations)

namespace {

using namespace holostep;

std::vector<model::EpisodeSample> synthetic_samples(int n) {
  model::SyntheticEpisodeSettings s;
  s.count = n;
  s.seed = 2024;
  std::vector<model::EpisodeSample> out;
  for (const stance::Take& t : model::synthetic_episodes(s)) {
    model::TakeRecord r;
    r.take = t;
    std::string why;
    if (auto e = model::make_sample(r, model::SampleSettings{}, why)) out.push_back(*e);
  }
  return out;
}

// The whole fit (every head's cross-validated selection) and the model text, default settings.
void BM_Fit(benchmark::State& state) {
  const std::vector<model::EpisodeSample> samples =
      synthetic_samples(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    int dup = 0;
    const model::ModelFit fit = model::fit_model(samples, model::FitSettings{}, dup);
    const std::string text = model::model_to_json(fit, model::FitProvenance{});
    benchmark::DoNotOptimize(text.data());
  }
  state.counters["episodes"] = static_cast<double>(samples.size());
}
BENCHMARK(BM_Fit)->Arg(400)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(1);

// A model fitted on 400 synthetic episodes (so it holds 400 exemplars), loaded by the runtime.
const runtime::SteppingModel& fitted_model() {
  static const runtime::ModelPtr model = [] {
    int dup = 0;
    model::FitSettings settings;
    settings.cv_repeats = 1;
    const model::ModelFit fit = model::fit_model(synthetic_samples(400), settings, dup);
    auto m = runtime::load_model_buffer(model::model_to_json(fit, model::FitProvenance{}));
    if (!m.ok()) std::abort();
    return m.value();
  }();
  return *model;
}

const runtime::SteppingModel& default_model() { return *runtime::load_default_model().value(); }

// Targets cycling over the space, so that no branch is always taken.
runtime::ModelTarget target_at(int i) {
  return {0.03 * (i % 11) - 0.15, 0.025 * (i % 13) - 0.15, 23.0 * (i % 16) - 179.0};
}

template <class Query>
void run_query(benchmark::State& state, Query&& query) {
  int i = 0;
  const long before = g_allocations.load();
  for (auto _ : state) query(target_at(i++ & 1023));
  state.counters["allocs"] = benchmark::Counter(static_cast<double>(g_allocations.load() - before),
                                                benchmark::Counter::kAvgIterations);
}

void BM_PredictPLeft(benchmark::State& state) {
  const runtime::SteppingModel& m = default_model();
  run_query(state, [&](const runtime::ModelTarget& t) {
    benchmark::DoNotOptimize(runtime::predict_p_left(m, runtime::kPopulation, t));
  });
}
BENCHMARK(BM_PredictPLeft);

void BM_PredictStepCount(benchmark::State& state) {
  const runtime::SteppingModel& m = default_model();
  std::array<double, runtime::kMaxStepCount + 1> p{};
  run_query(state, [&](const runtime::ModelTarget& t) {
    runtime::predict_step_count(m, runtime::kPopulation, t, p);
    benchmark::DoNotOptimize(p.data());
  });
}
BENCHMARK(BM_PredictStepCount);

void BM_PredictStrategy(benchmark::State& state) {
  const runtime::SteppingModel& m = default_model();
  run_query(state, [&](const runtime::ModelTarget& t) {
    benchmark::DoNotOptimize(runtime::predict_strategy(m, runtime::kPopulation, t));
  });
}
BENCHMARK(BM_PredictStrategy);

void BM_PredictStrategyFeatures(benchmark::State& state) {
  const runtime::SteppingModel& m = default_model();
  run_query(state, [&](const runtime::ModelTarget& t) {
    benchmark::DoNotOptimize(runtime::predict_strategy_features(m, runtime::kPopulation, t));
  });
}
BENCHMARK(BM_PredictStrategyFeatures);

// All three choices the planner makes for one request.
void BM_PredictAll(benchmark::State& state) {
  const runtime::SteppingModel& m = default_model();
  std::array<double, runtime::kMaxStepCount + 1> p{};
  run_query(state, [&](const runtime::ModelTarget& t) {
    benchmark::DoNotOptimize(runtime::predict_p_left(m, runtime::kPopulation, t));
    runtime::predict_step_count(m, runtime::kPopulation, t, p);
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(runtime::predict_strategy(m, runtime::kPopulation, t));
  });
}
BENCHMARK(BM_PredictAll);

// The same 400-episode fit with its kNN and kernel families' grids as the count and strategy
// predictors (the grid query: trilinear interpolation of the node values, then normalised).
const runtime::SteppingModel& grid_model() {
  static const runtime::ModelPtr model = [] {
    int dup = 0;
    model::FitSettings settings;
    settings.cv_repeats = 1;
    settings.family_fits = true;
    model::ModelFit fit = model::fit_model(synthetic_samples(400), settings, dup);
    for (const auto& f : fit.population.count.families) {
      if (f.family == "knn") fit.population.count.predictor = f.predictor;
    }
    for (const auto& f : fit.population.strategy.families) {
      if (f.family == "kernel") fit.population.strategy.predictor = f.predictor;
    }
    auto m = runtime::load_model_buffer(model::model_to_json(fit, model::FitProvenance{}));
    if (!m.ok()) std::abort();
    return m.value();
  }();
  return *model;
}

void BM_PredictStepCountGrid(benchmark::State& state) {
  const runtime::SteppingModel& m = grid_model();
  std::array<double, runtime::kMaxStepCount + 1> p{};
  run_query(state, [&](const runtime::ModelTarget& t) {
    runtime::predict_step_count(m, runtime::kPopulation, t, p);
    benchmark::DoNotOptimize(p.data());
  });
}
BENCHMARK(BM_PredictStepCountGrid);

void BM_PredictStrategyGrid(benchmark::State& state) {
  const runtime::SteppingModel& m = grid_model();
  run_query(state, [&](const runtime::ModelTarget& t) {
    benchmark::DoNotOptimize(runtime::predict_strategy(m, runtime::kPopulation, t));
  });
}
BENCHMARK(BM_PredictStrategyGrid);

void BM_Covers(benchmark::State& state) {
  const runtime::SteppingModel& m = default_model();
  run_query(state, [&](const runtime::ModelTarget& t) {
    benchmark::DoNotOptimize(runtime::covers(m, runtime::kPopulation, t));
  });
}
BENCHMARK(BM_Covers);

void BM_NearestExemplars400(benchmark::State& state) {
  const runtime::SteppingModel& m = fitted_model();
  std::array<int, 8> out{};
  run_query(state, [&](const runtime::ModelTarget& t) {
    benchmark::DoNotOptimize(runtime::nearest_exemplars(m, t, nullptr, 0, out));
  });
}
BENCHMARK(BM_NearestExemplars400);

void BM_LoadDefaultModelJson(benchmark::State& state) {
  const std::string_view text = runtime::default_model_json();
  for (auto _ : state) {
    auto m = runtime::load_model_buffer(text, "default");
    benchmark::DoNotOptimize(m.ok());
  }
}
BENCHMARK(BM_LoadDefaultModelJson)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
