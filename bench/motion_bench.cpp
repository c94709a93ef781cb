// Cost of driving a skeleton through a plan (runtime/motion): one character-frame (feet from the
// plan, pelvis with sway and reach limit, two-leg IK, local-to-model for every joint) on the
// built-in mannequin (23 joints) and on RiggedFigure (19 joints), and one frame of 10,000
// characters on two threads (docs/performance.md). Each agent follows its own plan from a grid
// of 15 goals, at its own time, advanced by 1/60 s per iteration.
#include <benchmark/benchmark.h>

#include <barrier>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/mannequin.h"
#include "runtime/motion/evaluate_pose.h"
#include "runtime/motion/two_bone_ik.h"
#include "tests/support/plan_fixtures.h"

namespace {

using namespace holostep::runtime;

std::unique_ptr<gltf::CharacterFile> mannequin() {
  return gltf::load_character_model(gltf::make_mannequin(), "mannequin", {}).file;
}

std::unique_ptr<gltf::CharacterFile> rigged_figure() {
  return gltf::load_character_file(HOLOSTEP_SHARED_DATA "/gltf-rigged-figure/RiggedFigure.glb", {})
      .file;
}

// Plans for every goal of the grid, sized for `c`.
std::vector<Plan> plans_for(const Character& c) {
  std::vector<Plan> plans;
  for (const auto& g : holostep::test::fixture_goals()) {
    plans.push_back(holostep::test::make_fixture_plan(g, c.rest_height_m));
  }
  return plans;
}

void advance(MotionAgent& a) {
  a.time_s += 1.0f / 60.0f;
  if (a.time_s > a.timeline.duration_s) a.time_s -= a.timeline.duration_s;
}

void character_frame(benchmark::State& state, const gltf::CharacterFile* file,
                     const MotionSettings& settings = MotionSettings{}) {
  if (file == nullptr) {
    state.SkipWithError("character not available (shared data missing?)");
    return;
  }
  const Character& c = file->character;
  const std::vector<Plan> plans = plans_for(c);
  MotionAgent agent;
  start_plan(c, plans[8], settings, &agent);  // the 180 degree turn: every phase
  std::vector<JointTransform> locals(static_cast<std::size_t>(c.joint_count()));
  std::vector<ModelTransform> models(static_cast<std::size_t>(c.joint_count()));
  EvaluatePoseJob job;
  job.character = &c;
  job.agent = &agent;
  job.locals = locals;
  job.models = models;
  for (auto _ : state) {
    advance(agent);
    benchmark::DoNotOptimize(job.Run());
    benchmark::ClobberMemory();
  }
  state.counters["joints"] = c.joint_count();
  state.SetItemsProcessed(state.iterations());
}

void BM_CharacterFrame_Mannequin(benchmark::State& state) {
  static const auto file = mannequin();
  character_frame(state, file.get());
}
BENCHMARK(BM_CharacterFrame_Mannequin)->Name("CharacterFrame/mannequin");

// The profile by variants (docs/performance.md): the same frame without the parts that the
// stepping pose added after the ozz comparison of issue 20 (each variant drops one more).
MotionSettings without_clearance() {
  MotionSettings s;
  s.thigh_radius_bh = 0.0f;  // no hand-to-thigh clearance (the arms still hang, swing, limit)
  s.hand_radius_bh = 0.0f;
  return s;
}
MotionSettings without_arm_motion() {
  MotionSettings s = without_clearance();
  s.arm_swing_max_deg = 0.0f;         // no counter-swing
  s.arm_max_from_hanging_deg = 0.0f;  // no limit from hanging
  return s;
}
MotionSettings without_lead() {
  MotionSettings s = without_arm_motion();
  s.trunk_yaw_lead_s = 0.0f;  // trunk and head turn with the pelvis
  s.head_yaw_lead_s = 0.0f;
  return s;
}

void BM_CharacterFrame_MannequinNoClearance(benchmark::State& state) {
  static const auto file = mannequin();
  character_frame(state, file.get(), without_clearance());
}
BENCHMARK(BM_CharacterFrame_MannequinNoClearance)->Name("CharacterFrame/mannequin/no_clearance");

void BM_CharacterFrame_MannequinNoArmMotion(benchmark::State& state) {
  static const auto file = mannequin();
  character_frame(state, file.get(), without_arm_motion());
}
BENCHMARK(BM_CharacterFrame_MannequinNoArmMotion)
    ->Name("CharacterFrame/mannequin/no_clearance_swing_limit");

void BM_CharacterFrame_MannequinNoLead(benchmark::State& state) {
  static const auto file = mannequin();
  character_frame(state, file.get(), without_lead());
}
BENCHMARK(BM_CharacterFrame_MannequinNoLead)
    ->Name("CharacterFrame/mannequin/no_clearance_swing_limit_lead");

void BM_CharacterFrame_RiggedFigure(benchmark::State& state) {
  static const auto file = rigged_figure();
  character_frame(state, file.get());
}
BENCHMARK(BM_CharacterFrame_RiggedFigure)->Name("CharacterFrame/RiggedFigure");

// One frame of many characters: the batch split in two halves, one per thread, a persistent
// helper thread meeting the benchmark's thread at a barrier (no thread start per frame).
void BM_Batch(benchmark::State& state) {
  static const auto file = mannequin();
  const Character& c = file->character;
  const auto count = static_cast<std::size_t>(state.range(0));
  const std::vector<Plan> plans = plans_for(c);
  std::vector<MotionAgent> agents(count);
  for (std::size_t i = 0; i < count; ++i) {
    start_plan(c, plans[i % plans.size()], MotionSettings{}, &agents[i]);
    agents[i].time_s = std::fmod(0.013f * static_cast<float>(i), agents[i].timeline.duration_s);
  }
  const auto n = static_cast<std::size_t>(c.joint_count());
  std::vector<JointTransform> locals(count * n);
  std::vector<ModelTransform> models(count * n);
  EvaluateBatchJob batch;
  batch.character = &c;
  batch.agents = agents;
  batch.locals = locals;
  batch.models = models;
  const std::size_t half = count / 2;
  const EvaluateBatchJob first = batch.slice(0, half);
  const EvaluateBatchJob second = batch.slice(half, count - half);
  std::barrier sync(2);
  bool stop = false;
  std::thread helper([&] {
    for (;;) {
      sync.arrive_and_wait();  // frame start
      if (stop) return;
      second.Run();
      sync.arrive_and_wait();  // frame done
    }
  });
  for (auto _ : state) {
    for (MotionAgent& a : agents) advance(a);
    sync.arrive_and_wait();
    first.Run();
    sync.arrive_and_wait();
    benchmark::ClobberMemory();
  }
  stop = true;
  sync.arrive_and_wait();
  helper.join();
  state.counters["characters"] = static_cast<double>(count);
  state.counters["ns_per_character"] =
      benchmark::Counter(static_cast<double>(count), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}
BENCHMARK(BM_Batch)
    ->Name("Batch/characters:10000/threads:2")
    ->Arg(10000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The leg solve alone (for comparison with ozz's IKTwoBoneJob at ~0.2 us).
void BM_TwoBoneIk(benchmark::State& state) {
  glm::vec3 knee, ankle, hinge;
  float reach = 0.0f;
  bool reached = false;
  TwoBoneIkJob job;
  job.hip = {0.09f, 0.92f, 0.0f};
  job.pole = {0.0f, 0.0f, 1.0f};
  job.thigh_length_m = 0.42f;
  job.shin_length_m = 0.41f;
  job.knee = &knee;
  job.ankle = &ankle;
  job.hinge = &hinge;
  job.reach_fraction = &reach;
  job.reached = &reached;
  float x = 0.0f;
  for (auto _ : state) {
    x = x > 0.2f ? -0.2f : x + 0.001f;
    job.target = {0.09f + x, 0.12f, 0.1f * x};
    benchmark::DoNotOptimize(job.Run());
    benchmark::DoNotOptimize(knee);
  }
}
BENCHMARK(BM_TwoBoneIk)->Name("TwoBoneIk/leg");

}  // namespace

BENCHMARK_MAIN();
