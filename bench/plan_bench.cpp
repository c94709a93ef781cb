// Speed of the footprint planner: one benchmark iteration = one plan (PlanFootstepsJob::Run) of
// the next goal of a grid (distance 0 .. 0.4 body heights in 2 cm steps, bearings every 30
// degrees, gamma -180 .. 180 in 15 degree steps), with the default start, auto options and
// variability 0. Counters: the median and 99th percentile of the time of one plan (each plan
// timed alone with the steady clock) and the heap allocations per plan (operator new is replaced
// in this program and counted; the planner must make none).
//
//   build/bin/plan_bench [--benchmark_filter=plan]
//   HOLOSTEP_PLAN_MODEL=model.json build/bin/plan_bench   # adds a benchmark with that model
//
// Every benchmark here plans and its name says "plan"; no other benchmark of bench/ does.
#include <benchmark/benchmark.h>

#include "tests/support/counting_operator_new.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "runtime/model/model_loader.h"
#include "runtime/planner/plan_footsteps_job.h"

namespace {

std::atomic<long> g_allocations{0};

}  // namespace

// Every form of new counted (tests/support/counting_operator_new.h).
HOLOSTEP_COUNT_GLOBAL_NEW(g_allocations)

namespace {

using namespace holostep::runtime;

std::vector<PlanRequest> goal_grid(const SteppingModel* model) {
  const float bh = 1.75f;
  const PlannerSettings settings;
  const RestPose start =
      side_by_side_start({}, default_rest_gap_m(model, kPopulationSubject, bh, settings));
  std::vector<PlanRequest> out;
  const int rings = static_cast<int>(std::floor(0.4f * bh / 0.02f + 1e-4f));
  for (int ring = 0; ring <= rings; ++ring) {
    for (int bearing = 0; bearing < 360; bearing += 30) {
      if (ring == 0 && bearing > 0) break;
      for (int gamma = -180; gamma <= 180; gamma += 15) {
        const float r = 0.02f * static_cast<float>(ring);
        const float b = static_cast<float>(bearing) * 3.14159265f / 180.0f;
        PlanRequest q;
        q.body_height_m = bh;
        q.start = start;
        q.goal = {{-r * std::sin(b), r * std::cos(b)},
                  static_cast<float>(gamma) * 3.14159265f / 180.0f};
        out.push_back(q);
      }
    }
  }
  return out;
}

void plan_grid(benchmark::State& state, const SteppingModel* model) {
  const std::vector<PlanRequest> grid = goal_grid(model);
  PlanFootstepsJob job;
  job.model = model;
  job.limits = default_limits(model, kPopulationSubject);
  Plan plan;
  job.output = &plan;
  std::vector<double> ns;
  ns.reserve(1 << 21);
  std::size_t i = 0;
  long failures = 0;
  const long allocations_before = g_allocations.load();
  for (auto _ : state) {
    job.request = grid[i];
    i = i + 1 == grid.size() ? 0 : i + 1;
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult r = job.Run();
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(plan);
    failures += !r.ok();
    if (ns.size() < ns.capacity())
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  const long allocations = g_allocations.load() - allocations_before;
  std::sort(ns.begin(), ns.end());
  const auto at = [&](double q) {
    return ns.empty() ? 0.0 : ns[std::min(ns.size() - 1, static_cast<std::size_t>(q * ns.size()))];
  };
  state.counters["median_ns"] = at(0.5);
  state.counters["p99_ns"] = at(0.99);
  state.counters["allocs_per_plan"] =
      static_cast<double>(allocations) /
      static_cast<double>(std::max<std::int64_t>(state.iterations(), 1));
  state.counters["failed"] = static_cast<double>(failures);
  state.counters["goals"] = static_cast<double>(grid.size());
}

void plan_rule_only(benchmark::State& state) { plan_grid(state, nullptr); }

void plan_builtin_model(benchmark::State& state) {
  static const ModelPtr model = load_default_model().value();
  plan_grid(state, model.get());
}

}  // namespace

BENCHMARK(plan_rule_only);
BENCHMARK(plan_builtin_model);

int main(int argc, char** argv) {
  ModelPtr fitted;
  if (const char* path = std::getenv("HOLOSTEP_PLAN_MODEL")) {
    auto m = load_model_file(path);
    if (!m.ok()) {
      std::fprintf(stderr, "plan_bench: %s\n", m.error().message().c_str());
      return 1;
    }
    fitted = m.value();
    benchmark::RegisterBenchmark("plan_fitted_model",
                                 [&fitted](benchmark::State& s) { plan_grid(s, fitted.get()); });
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
