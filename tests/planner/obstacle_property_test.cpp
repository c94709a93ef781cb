// Property tests of planning among obstacles (docs/planner.md, "Obstacles") over random scenes:
// circles and simple polygons (convex and star-shaped), starts away from the origin and turned,
// forced and automatic options, variability. Every plan keeps every clearance (checked by
// obstacle_invariants.h, its own geometry) and every human limit; a refusal is one of the
// obstacle statuses; the same request gives the same bytes; and the plan's variant is the first
// clear one in the documented order.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "runtime/model/model_loader.h"
#include "runtime/planner/obstacle_clearance.h"
#include "runtime/planner/plan_json.h"
#include "tests/planner/model_fixtures.h"
#include "tests/planner/obstacle_invariants.h"
#include "tests/planner/obstacle_scenes.h"
#include "tests/planner/plan_invariants.h"
#include "tests/planner/plan_request_fixtures.h"

namespace holostep::test {
namespace {

using namespace holostep::runtime;

constexpr float kPiF = 3.14159265f;

// A random obstacle near the segment from a to b (start pelvis frame offsets added by caller).
Obstacle random_obstacle(SceneRandom& rng, glm::vec2 lo, glm::vec2 hi, float bh) {
  Obstacle o;
  const glm::vec2 c{static_cast<float>(rng.uniform(lo.x, hi.x)),
                    static_cast<float>(rng.uniform(lo.y, hi.y))};
  if (rng.integer(0, 2) == 0) {
    o.shape = ObstacleShape::kCircle;
    o.centre_m = c;
    o.radius_m = rng.integer(0, 9) == 0 ? 0.0f : static_cast<float>(rng.uniform(0.005, 0.15)) * bh;
    return o;
  }
  // A star-shaped polygon: vertices at increasing angles round c (a simple polygon; convex
  // when the radii are equal).
  o.shape = ObstacleShape::kPolygon;
  o.vertex_count = rng.integer(3, kMaxPolygonVertices);
  const double r = rng.uniform(0.02, 0.2) * bh;
  const bool convex = rng.integer(0, 1) == 0;
  const double turn = rng.uniform(0.0, 2.0 * 3.14159265358979);
  for (int k = 0; k < o.vertex_count; ++k) {
    const double a = turn + 2.0 * 3.14159265358979 * (k + rng.uniform(0.1, 0.9)) / o.vertex_count;
    const double rk = convex ? r : r * rng.uniform(0.35, 1.0);
    o.vertices_m[k] =
        c + glm::vec2{static_cast<float>(-rk * std::sin(a)), static_cast<float>(rk * std::cos(a))};
  }
  return o;
}

PlanRequest random_request(std::uint64_t seed) {
  SceneRandom rng(seed * 7919 + 17);
  const float bh = static_cast<float>(rng.uniform(1.5, 1.95));
  const float dist = static_cast<float>(rng.uniform(0.0, 0.55)) * bh;
  const float bearing = static_cast<float>(rng.uniform(-kPiF, kPiF));
  const float gamma = static_cast<float>(rng.uniform(-180.0, 180.0));
  PlanRequest q = rng.integer(0, 2) == 0
                      ? request_from_offset_start(-dist * std::sin(bearing),
                                                  dist * std::cos(bearing), gamma, bh)
                      : request_to(-dist * std::sin(bearing), dist * std::cos(bearing), gamma, bh);
  if (rng.integer(0, 3) == 0)
    q.options.starting_foot = rng.integer(0, 1) ? FootOption::kLeft : FootOption::kRight;
  if (rng.integer(0, 3) == 0) {
    q.options.strategy =
        rng.integer(0, 1) ? StrategyOption::kLineOfSight : StrategyOption::kShortestPath;
  }
  if (rng.integer(0, 5) == 0) q.options.step_count = rng.integer(2, 8);
  if (rng.integer(0, 2) == 0) q.options.variability = static_cast<float>(rng.uniform(0.0, 1.0));
  q.options.seed = rng.next();
  if (rng.integer(0, 5) == 0) q.options.placement = PlacementOption::kRule;
  // Obstacles round the start and the goal, in the request's frame.
  const GroundPose goal = compose(q.start.pelvis, q.goal);
  const glm::vec2 lo = glm::min(q.start.pelvis.position, goal.position) - 0.6f * bh;
  const glm::vec2 hi = glm::max(q.start.pelvis.position, goal.position) + 0.6f * bh;
  q.obstacles.count = rng.integer(1, kMaxObstacles);
  for (int i = 0; i < q.obstacles.count; ++i) {
    q.obstacles.items[i] = random_obstacle(rng, lo, hi, bh);
  }
  return q;
}

bool obstacle_refusal(PlanStatus s) {
  return s == PlanStatus::kNoClearPlan || s == PlanStatus::kStartInObstacle;
}

TEST(ObstacleProperty, NoClearanceOrLimitIsEverBroken) {
  const ModelPtr builtin = load_default_model().value();
  const SteppingModel* models[2] = {nullptr, builtin.get()};
  int planned = 0;
  int refused = 0;
  for (int m = 0; m < 2; ++m) {
    PlanFootstepsJob job;
    job.model = models[m];
    job.limits = default_limits(job.model, kPopulationSubject);
    Plan plan;
    job.output = &plan;
    for (std::uint64_t seed = 0; seed < 600; ++seed) {
      job.request = random_request(seed + 1000 * static_cast<std::uint64_t>(m));
      const PlanResult r = job.Run();
      if (!r.ok()) {
        ++refused;
        EXPECT_TRUE(obstacle_refusal(r.status) || r.status == PlanStatus::kNoFeasiblePlan)
            << "seed " << seed << ": " << to_string(r.status) << " " << r.field;
        EXPECT_NE(std::string(r.field), "") << "seed " << seed;
        continue;
      }
      ++planned;
      const std::string clear = check_clearances(plan, job.request, job.limits.foot_length_bh);
      ASSERT_EQ(clear, "") << "model " << m << " seed " << seed;
      ASSERT_EQ(check_limits(plan, job.limits), "") << "model " << m << " seed " << seed;
      // The built-in model varies the final stance of a plan drawn at variability > 0.
      const bool varied = m == 1 && job.request.options.variability > 0.0f;
      ASSERT_EQ(check_goal(plan, compose(job.request.start.pelvis, job.request.goal), !varied), "")
          << "model " << m << " seed " << seed;
      // The planner's own check agrees.
      EXPECT_TRUE(
          plan_clearance(plan, job.request.obstacles, job.request.clearances, job.limits).clear())
          << "seed " << seed;
    }
  }
  // The scenes are not all trivial nor all hopeless.
  EXPECT_GT(planned, 400);
  EXPECT_GT(refused, 100);
}

TEST(ObstacleProperty, ScenesOfTheAimsKeepEveryClearance) {
  const ModelPtr builtin = load_default_model().value();
  PlanFootstepsJob job;
  job.model = builtin.get();
  job.limits = default_limits(job.model, kPopulationSubject);
  Plan plan;
  job.output = &plan;
  for (const SceneKind kind : {SceneKind::kPost, SceneKind::kSixteenCircles}) {
    for (int i = 0; i < 300; ++i) {
      job.request = obstacle_scene(kind, 7, i).request;
      if (!job.Run().ok()) continue;
      ASSERT_EQ(check_clearances(plan, job.request), "") << static_cast<int>(kind) << " " << i;
      ASSERT_EQ(check_limits(plan, job.limits), "") << static_cast<int>(kind) << " " << i;
    }
  }
}

TEST(ObstacleProperty, TheSameRequestGivesTheSameBytes) {
  const ModelPtr builtin = load_default_model().value();
  std::vector<PlanRequest> requests;
  for (std::uint64_t seed = 0; seed < 200; ++seed) requests.push_back(random_request(seed + 5000));
  const auto run_all = [&](std::vector<std::string>& out) {
    PlanFootstepsJob job;
    job.model = builtin.get();
    job.limits = default_limits(job.model, kPopulationSubject);
    Plan plan;
    job.output = &plan;
    out.clear();
    for (const PlanRequest& q : requests) {
      job.request = q;
      const PlanResult r = job.Run();
      out.push_back(r.ok() ? plan_to_json(plan) : std::string(to_string(r.status)) + r.field);
    }
  };
  std::vector<std::string> first, second, third;
  run_all(first);
  std::thread other([&] { run_all(third); });
  run_all(second);
  other.join();
  for (std::size_t i = 0; i < requests.size(); ++i) {
    EXPECT_EQ(first[i], second[i]) << i;
    EXPECT_EQ(first[i], third[i]) << i;
  }
}

// The documented order (obstacle_choice.h), written again here: the chosen variant first, then
// by P(foot) P(strategy) P(count), then fewer changed choices, fewer moves added, left before
// right, line of sight before shortest path.
struct TestVariant {
  Foot foot;
  Strategy strategy;
  int count;
};

std::vector<TestVariant> documented_order(const TestVariant& c, double p_left,
                                          const std::array<double, 17>& pc,
                                          const std::array<double, 3>& ps) {
  struct Keyed {
    TestVariant v;
    std::array<double, 6> key;
  };
  std::vector<Keyed> all;
  for (int f = 0; f < 2; ++f) {
    for (int s = 0; s < 2; ++s) {
      for (int n = c.count; n <= std::min(c.count + 8, 16); ++n) {  // kMaxAddedMoves
        const TestVariant v{f == 0 ? Foot::kLeft : Foot::kRight, static_cast<Strategy>(s), n};
        const int changed = (v.foot != c.foot) + (v.strategy != c.strategy) + (n != c.count);
        const double p = (f == 0 ? p_left : 1.0 - p_left) * ps[s] * pc[n];
        all.push_back(
            {v,
             {changed > 0 ? 1.0 : 0.0, -p, static_cast<double>(changed),
              static_cast<double>(n - c.count), static_cast<double>(f), static_cast<double>(s)}});
      }
    }
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const Keyed& a, const Keyed& b) { return a.key < b.key; });
  std::vector<TestVariant> out;
  out.reserve(all.size());
  for (const Keyed& k : all) out.push_back(k.v);
  return out;
}

TEST(ObstacleProperty, ThePlanIsTheFirstClearVariantInTheOrder) {
  const double p_left = 0.7;
  std::array<double, 17> pc{};
  pc[2] = 0.5;
  pc[3] = 0.3;
  pc[4] = 0.15;
  pc[5] = 0.05;
  const std::array<double, 3> ps = {0.6, 0.4, 0.0};
  const ModelPtr model = probability_model(p_left, pc, ps);
  ASSERT_NE(model, nullptr);
  PlanFootstepsJob job;
  job.model = model.get();
  job.limits = default_limits(job.model, kPopulationSubject);
  Plan plan;
  Plan forced_plan;
  int checked = 0;
  int beyond_first = 0;
  for (int i = 0; i < 400; ++i) {
    const ObstacleScene scene = obstacle_scene(SceneKind::kCircles, 11, i);
    PlanRequest q = scene.request;
    q.options.placement = PlacementOption::kRule;  // each variant's placement is then its own
    job.request = q;
    job.output = &plan;
    if (!job.Run().ok()) continue;
    bool moved = false;
    for (int k = 0; k < plan.override_count; ++k) {
      moved = moved || plan.overrides[k].what == Override::kObstacleDetour;
    }
    // The straight way is clear (else only the chosen variant is tried as placed).
    const GroundPose goal = compose(q.start.pelvis, q.goal);
    bool way_clear = true;
    for (int k = 0; k < q.obstacles.count; ++k) {
      const Margins m = margins_for(q, q.obstacles.items[k], job.limits.foot_length_bh);
      way_clear = way_clear && segment_distance(q.obstacles.items[k], d2(q.start.pelvis.position),
                                                d2(goal.position)) >= m.pelvis;
    }
    if (!way_clear) continue;
    const std::vector<TestVariant> order =
        documented_order({Foot::kLeft, Strategy::kLineOfSight, 2}, p_left, pc, ps);
    int placeable = 0;
    for (const TestVariant& u : order) {
      const bool is_plan = !moved && u.foot == plan.starting_foot && u.strategy == plan.strategy &&
                           u.count == plan.step_count;
      if (is_plan) break;
      // Planned alone on the empty floor with its choices forced: placed as is, or not at all.
      PlanRequest alone = q;
      alone.obstacles = ObstacleSet{};
      alone.options.starting_foot = u.foot == Foot::kLeft ? FootOption::kLeft : FootOption::kRight;
      alone.options.strategy = u.strategy == Strategy::kLineOfSight ? StrategyOption::kLineOfSight
                                                                    : StrategyOption::kShortestPath;
      alone.options.step_count = u.count;
      job.request = alone;
      job.output = &forced_plan;
      if (!job.Run().ok() || forced_plan.override_count > 0) continue;
      if (++placeable > 8) break;  // kAsPlacedVariants: the variants tried as placed
      // Clear with room to spare (0.2 mm beyond each margin, the planner keeps 0.1 mm) it would
      // have been the plan.
      EXPECT_NE(check_clearances(forced_plan, q, job.limits.foot_length_bh, -2e-4), "")
          << "scene " << i << ": variant " << static_cast<int>(u.foot) << "/"
          << static_cast<int>(u.strategy) << "/" << u.count << " is clear before the plan's "
          << static_cast<int>(plan.starting_foot) << "/" << static_cast<int>(plan.strategy) << "/"
          << plan.step_count;
      ++checked;
    }
    beyond_first += plan.override_count > 0;
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(beyond_first, 20);
}

}  // namespace
}  // namespace holostep::test
