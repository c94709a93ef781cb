// The helper thread and the analysis split over two threads: tasks run in order and report what
// they throw, and a take analysed with a helper is the same, to the last digit, as without one.
#include "analysis/stance/helper_thread.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/io/readers.h"
#include "analysis/stance/analysis_input.h"
#include "analysis/stance/analyze_take.h"
#include "analysis/stance/take_json.h"
#include "analysis/synth/scenarios.h"
#include "analysis/synth/synthetic_take.h"
#include "tests/support/shared_data.h"

namespace holostep::stance {
namespace {

TEST(HelperThread, RunsTasksInOrderAndWaitsForEach) {
  HelperThread helper;
  std::vector<int> order;
  const auto a = helper.submit([&] { order.push_back(1); });
  const auto b = helper.submit([&] { order.push_back(2); });
  helper.wait(b);
  helper.wait(a);  // already done: returns at once
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
}

TEST(HelperThread, RethrowsATaskFailureToItsWaiter) {
  HelperThread helper;
  const auto bad = helper.submit([] { throw std::runtime_error("task failed"); });
  EXPECT_THROW(helper.wait(bad), std::runtime_error);
  int ran = 0;
  const auto next = helper.submit([&] { ran = 1; });
  helper.wait(next);
  EXPECT_EQ(ran, 1);  // the helper goes on after a failed task
}

TEST(HelperThread, DeferredRunsInlineWithoutAHelperAndWaitsOnDestruction) {
  int value = 0;
  {
    const Deferred now(nullptr, [&] { value = 1; });
    EXPECT_EQ(value, 1);
  }
  HelperThread helper;
  {
    Deferred later(&helper, [&] { value = 2; });
  }  // the destructor waits
  EXPECT_EQ(value, 2);
}

std::string analysed_json(const io::Capture& capture, HelperThread* helper) {
  AnalyzeTakeJob job;
  job.capture = &capture;
  job.helper = helper;
  auto take = job.Run();
  EXPECT_TRUE(take.ok()) << (take.ok() ? "" : take.error().message());
  return take.ok() ? take_to_json(take.value()).dump() : std::string();
}

// The scenarios are 480 Hz takes of 3-4.5 s with four markers per foot, above the size from which
// the analysis hands work to the helper (kHelperMinWork).
TEST(HelperThread, AnalysisWithAHelperEqualsTheAnalysisWithout) {
  HelperThread helper;
  for (const auto& info : synth::scenario_list()) {
    auto script = synth::make_scenario(info.name);
    ASSERT_TRUE(script.ok());
    synth::TakeOptions options;
    options.noise_mm = 0.5;
    options.gaps.push_back({"M001", 1.0, 0.2});
    auto take = synth::generate_take(script.value(), options);
    ASSERT_TRUE(take.ok()) << take.error().message();
    const std::string alone = analysed_json(take->capture, nullptr);
    ASSERT_FALSE(alone.empty());
    EXPECT_EQ(analysed_json(take->capture, &helper), alone) << info.name;
  }
}

// 101.c3d goes to the helper; FunctionalWalk and the 131_02 skeleton are too small and stay on one
// thread even when given one.
TEST(HelperThread, RealTakesWithAHelperEqualTheAnalysisWithout) {
  HOLOSTEP_SHARED_FILE(epfl, "epfl-stepping-subject12/101.c3d");
  HOLOSTEP_SHARED_FILE(gait, "btkdata-c3d/FunctionalWalk.c3d");
  HOLOSTEP_SHARED_FILE(bvh, "cmu-stepping/131_02.bvh");
  HelperThread helper;
  for (const std::string& path : {epfl, gait, bvh}) {
    auto capture = io::read_capture(path, analysis_read_options());
    ASSERT_TRUE(capture.ok()) << capture.error().message();
    EXPECT_EQ(analysed_json(capture.value(), &helper), analysed_json(capture.value(), nullptr))
        << path;
  }
}

}  // namespace
}  // namespace holostep::stance
