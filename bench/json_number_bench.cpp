// The plan JSON's number printer (runtime/planner/json_number.h) against the C++ library's
// std::to_chars it replaced, and what it costs a whole plan's JSON: docs/planner.md quotes
//   build/bin/json_number_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <charconv>
#include <random>
#include <vector>

#include "runtime/model/model_loader.h"
#include "runtime/planner/json_number.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "runtime/planner/plan_json.h"

namespace {

using namespace holostep::runtime;

// Floats as a plan holds them: positions within a metre or two, seconds, probabilities.
std::vector<float> plan_like_floats() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> d(-2.0f, 4.0f);
  std::vector<float> v(4096);
  for (float& x : v) x = d(rng);
  return v;
}

void shortest_float_own(benchmark::State& state) {
  const std::vector<float> v = plan_like_floats();
  std::size_t i = 0;
  for (auto _ : state) {
    char buf[detail::kShortestFloatCharsMax];
    benchmark::DoNotOptimize(detail::shortest_float_chars(v[i++ & 4095], buf));
    benchmark::DoNotOptimize(buf);
  }
}
BENCHMARK(shortest_float_own);

void shortest_float_to_chars(benchmark::State& state) {
  const std::vector<float> v = plan_like_floats();
  std::size_t i = 0;
  for (auto _ : state) {
    char buf[32];
    benchmark::DoNotOptimize(std::to_chars(buf, buf + sizeof buf, v[i++ & 4095]).ptr);
    benchmark::DoNotOptimize(buf);
  }
}
BENCHMARK(shortest_float_to_chars);

// A plan of the built-in model (a 135-degree turn) written as holostep.plan/1.
void plan_to_json_builtin_model(benchmark::State& state) {
  const auto model = load_default_model();
  Plan plan;
  PlanFootstepsJob job;
  job.model = model.value().get();
  job.request.body_height_m = 1.75f;
  job.request.start = side_by_side_start({}, 0.238f);
  job.request.goal = {{-0.5f, 0.0f}, 2.36f};
  job.request.goal_frame = GoalFrame::kStartPelvis;
  job.output = &plan;
  if (!job.Run().ok()) state.SkipWithError("the plan failed");
  for (auto _ : state) benchmark::DoNotOptimize(plan_to_json(plan));
  state.counters["steps"] = static_cast<double>(plan.step_count);
}
BENCHMARK(plan_to_json_builtin_model);

}  // namespace

BENCHMARK_MAIN();
