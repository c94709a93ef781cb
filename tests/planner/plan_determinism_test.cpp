// The same request and seed give the same plan, bit for bit: in one thread, across threads, and
// whatever was planned before.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "runtime/planner/plan_footsteps_job.h"
#include "runtime/planner/plan_json.h"
#include "tests/planner/plan_request_fixtures.h"

namespace holostep::runtime {
namespace {

std::string plan_text(const PlanRequest& r) {
  Plan plan;
  PlanFootstepsJob job;
  job.request = r;
  job.output = &plan;
  if (!job.Run().ok()) return "error";
  return plan_to_json(plan);
}

std::vector<PlanRequest> requests() {
  std::vector<PlanRequest> out;
  for (int g = -180; g <= 180; g += 15) {
    for (int b = 0; b < 360; b += 45) {
      const float a = static_cast<float>(b) * 3.14159265f / 180.0f;
      PlanRequest r = test::request_from_offset_start(-0.4f * std::sin(a), 0.4f * std::cos(a),
                                                      static_cast<float>(g));
      r.options.seed = static_cast<std::uint64_t>(g * 1000 + b);
      r.options.variability = 0.7f;
      out.push_back(r);
    }
  }
  return out;
}

TEST(PlanDeterminism, SameRequestSameBytesAcrossRunsAndThreads) {
  const std::vector<PlanRequest> rs = requests();
  std::vector<std::string> first(rs.size());
  for (std::size_t i = 0; i < rs.size(); ++i) first[i] = plan_text(rs[i]);
  // Again in reverse order (no state carried from one plan to the next).
  for (std::size_t i = rs.size(); i-- > 0;) EXPECT_EQ(plan_text(rs[i]), first[i]) << i;
  // And on two threads at once.
  std::vector<std::string> a(rs.size()), b(rs.size());
  std::thread t1([&] {
    for (std::size_t i = 0; i < rs.size(); ++i) a[i] = plan_text(rs[i]);
  });
  std::thread t2([&] {
    for (std::size_t i = 0; i < rs.size(); ++i) b[i] = plan_text(rs[i]);
  });
  t1.join();
  t2.join();
  EXPECT_EQ(a, first);
  EXPECT_EQ(b, first);
}

}  // namespace
}  // namespace holostep::runtime
