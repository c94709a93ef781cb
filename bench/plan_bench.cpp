// Speed of the footprint planner: one benchmark iteration = one plan (PlanFootstepsJob::Run) of
// the next goal of a grid (distance 0 .. 0.4 body heights in 2 cm steps, bearings every 30
// degrees, gamma -180 .. 180 in 15 degree steps), with the default start, auto options and
// variability 0. Counters: the median and 99th percentile of the time of one plan (each plan
// timed alone with the steady clock) and the heap allocations per plan (operator new is replaced
// in this program and counted; the planner must make none). plan_obstacles_* plan the generated
// obstacle scenes of docs/validation.md instead (tests/planner/obstacle_scenes.h) and also give
// the median of each plan's thread CPU time and the share refused.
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
#include <ctime>
#include <new>
#include <string>
#include <vector>

#include "runtime/model/model_loader.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "tests/planner/obstacle_scenes.h"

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

// The calling thread's CPU time: on a shared machine a plan preempted half way would otherwise
// count the other program's time too.
double thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

// Obstacle scenes (tests/planner/obstacle_scenes.h, docs/validation.md): 2,000 of one kind,
// planned in turn; `unplanned` counts the scenes refused (no_clear_plan) per pass over them.
std::vector<PlanRequest> scenes(holostep::test::SceneKind kind) {
  std::vector<PlanRequest> out;
  out.reserve(2000);
  for (int i = 0; i < 2000; ++i) out.push_back(holostep::test::obstacle_scene(kind, 1, i).request);
  return out;
}

void plan_requests(benchmark::State& state, const SteppingModel* model,
                   const std::vector<PlanRequest>& requests) {
  PlanFootstepsJob job;
  job.model = model;
  job.limits = default_limits(model, kPopulationSubject);
  Plan plan;
  job.output = &plan;
  std::vector<double> ns;
  std::vector<double> cpu_ns;
  ns.reserve(1 << 21);
  cpu_ns.reserve(1 << 21);
  std::size_t i = 0;
  long failures = 0;
  const long allocations_before = g_allocations.load();
  for (auto _ : state) {
    job.request = requests[i];
    i = i + 1 == requests.size() ? 0 : i + 1;
    const double c0 = thread_cpu_ns();
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult r = job.Run();
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = thread_cpu_ns();
    benchmark::DoNotOptimize(plan);
    failures += !r.ok();
    if (ns.size() < ns.capacity()) {
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
      cpu_ns.push_back(c1 - c0);
    }
  }
  const long allocations = g_allocations.load() - allocations_before;
  std::sort(ns.begin(), ns.end());
  std::sort(cpu_ns.begin(), cpu_ns.end());
  const auto at = [&](double q) {
    return ns.empty() ? 0.0 : ns[std::min(ns.size() - 1, static_cast<std::size_t>(q * ns.size()))];
  };
  state.counters["median_cpu_ns"] =
      cpu_ns.empty() ? 0.0 : cpu_ns[std::min(cpu_ns.size() - 1, cpu_ns.size() / 2)];
  const double passes = static_cast<double>(std::max<std::int64_t>(state.iterations(), 1)) /
                        static_cast<double>(requests.size());
  state.counters["median_ns"] = at(0.5);
  state.counters["p90_ns"] = at(0.9);
  state.counters["p99_ns"] = at(0.99);
  state.counters["allocs_per_plan"] =
      static_cast<double>(allocations) /
      static_cast<double>(std::max<std::int64_t>(state.iterations(), 1));
  state.counters["unplanned_pct"] =
      100.0 * static_cast<double>(failures) / (passes * static_cast<double>(requests.size()));
}

void plan_obstacles(benchmark::State& state, const SteppingModel* model,
                    holostep::test::SceneKind kind) {
  static const std::vector<PlanRequest> kScenes[3] = {
      scenes(holostep::test::SceneKind::kCircles), scenes(holostep::test::SceneKind::kPost),
      scenes(holostep::test::SceneKind::kSixteenCircles)};
  plan_requests(state, model, kScenes[static_cast<int>(kind)]);
}

const SteppingModel* builtin_model() {
  static const ModelPtr model = load_default_model().value();
  return model.get();
}

void plan_obstacles_circles(benchmark::State& s) {
  plan_obstacles(s, builtin_model(), holostep::test::SceneKind::kCircles);
}
void plan_obstacles_sixteen_circles(benchmark::State& s) {
  plan_obstacles(s, builtin_model(), holostep::test::SceneKind::kSixteenCircles);
}
void plan_obstacles_posts(benchmark::State& s) {
  plan_obstacles(s, builtin_model(), holostep::test::SceneKind::kPost);
}
void plan_obstacles_posts_rule_only(benchmark::State& s) {
  plan_obstacles(s, nullptr, holostep::test::SceneKind::kPost);
}

void plan_rule_only(benchmark::State& state) { plan_grid(state, nullptr); }

void plan_builtin_model(benchmark::State& state) {
  static const ModelPtr model = load_default_model().value();
  plan_grid(state, model.get());
}

}  // namespace

BENCHMARK(plan_rule_only);
BENCHMARK(plan_builtin_model);
BENCHMARK(plan_obstacles_circles);
BENCHMARK(plan_obstacles_sixteen_circles);
BENCHMARK(plan_obstacles_posts);
BENCHMARK(plan_obstacles_posts_rule_only);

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
