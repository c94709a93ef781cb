// Plans through the C ABI are the runtime's plans: the same JSON bytes, choices, probabilities
// and footprints as runtime::plan_from_spec for the same request; the request's defaults, start
// and frames; JSON round trips; the pelvis trajectory's ends.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "runtime/model/model_loader.h"
#include "runtime/planner/pelvis_curve.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "runtime/planner/plan_json.h"
#include "runtime/planner/plan_service.h"
#include "tests/plugin/plugin_fixture.h"
#include "tests/plugin/runtime_plan.h"

namespace holostep::test {
namespace {

namespace rt = holostep::runtime;
constexpr double kPi = 3.14159265358979323846;

std::string plan_json_of(const holostep_plan* plan) {
  size_t n = 0;
  EXPECT_EQ(holostep_plan_to_json(plan, nullptr, 0, &n), HOLOSTEP_ERROR_BUFFER_TOO_SMALL);
  std::string text(n, '\0');
  EXPECT_EQ(holostep_plan_to_json(plan, text.data(), text.size(), &n), HOLOSTEP_OK)
      << holostep_last_error();
  return text;
}

// Goals around the character (several distances, turns to 180 degrees), both feet, both
// strategies, and seeded variability.
std::vector<holostep_plan_request> request_grid() {
  std::vector<holostep_plan_request> out;
  const float goals[][3] = {{0.0f, 0.0f, 90.0f},    {0.3f, 0.0f, 0.0f},   {-0.25f, 0.3f, 45.0f},
                            {0.2f, -0.3f, -120.0f}, {0.0f, 0.5f, 180.0f}, {-0.4f, -0.2f, 170.0f}};
  int k = 0;
  for (const auto& g : goals) {
    for (int foot = 0; foot <= 2; ++foot) {
      holostep_plan_request r;
      holostep_plan_request_init(&r);
      r.goal = {g[0], g[1], static_cast<float>(g[2] * kPi / 180.0)};
      r.starting_foot = foot;
      r.strategy = k % 3;
      r.seed = static_cast<uint64_t>(17 * k + 1);
      r.variability = (k % 2) * 0.7f;
      r.body_height_m = 1.6f + 0.05f * static_cast<float>(k % 5);
      out.push_back(r);
      ++k;
    }
  }
  return out;
}

holostep_ground_pose to_c_pose(const rt::GroundPose& p) {
  return {p.position.x, p.position.y, p.heading_rad};
}
holostep_rest_pose rt_to_c_rest(const rt::RestPose& r) {
  return {to_c_pose(r.pelvis), to_c_pose(r.left), to_c_pose(r.right)};
}

class PlanApi : public PluginObjects {};

TEST_F(PlanApi, PlansAreTheRuntimesPlans) {
  const rt::ModelPtr runtime_model = rt::load_default_model().value();
  for (const bool with_model : {true, false}) {
    for (const holostep_plan_request& r : request_grid()) {
      holostep_plan* p = nullptr;
      ASSERT_OK(holostep_plan_create(with_model ? model : nullptr, &r, &p));
      const rt::Plan expected = runtime_plan(with_model ? runtime_model.get() : nullptr, r);
      EXPECT_EQ(plan_json_of(p), rt::plan_to_json(expected));

      holostep_plan_info info;
      info.size = sizeof info;
      ASSERT_OK(holostep_plan_info_get(p, &info));
      EXPECT_EQ(info.starting_foot, static_cast<int32_t>(expected.starting_foot));
      EXPECT_EQ(info.step_count, expected.step_count);
      EXPECT_EQ(info.strategy, static_cast<int32_t>(expected.strategy));
      EXPECT_EQ(info.model_used, expected.model_used ? 1 : 0);
      if (!with_model) {
        EXPECT_EQ(info.model_used, 0);
      }
      EXPECT_EQ(info.footprint_count, expected.footprint_count);
      EXPECT_EQ(info.p_left, expected.p_left);
      EXPECT_EQ(info.duration_s, expected.duration_s);
      EXPECT_EQ(info.seed, r.seed);
      EXPECT_EQ(info.variability, r.variability);
      float total = 0.0f;
      for (int c = 0; c <= HOLOSTEP_MAX_FOOTPRINTS; ++c) {
        EXPECT_EQ(info.p_step_count[c], expected.p_step_count[static_cast<std::size_t>(c)]);
        total += info.p_step_count[c];
      }
      EXPECT_NEAR(total, 1.0f, 1e-4f);
      EXPECT_EQ(info.final_pose.pelvis.x_m, expected.final_pose.pelvis.position.x);

      std::vector<holostep_footprint> fp(HOLOSTEP_MAX_FOOTPRINTS);
      size_t n = 0;
      ASSERT_OK(holostep_plan_footprints(p, fp.data(), fp.size(), &n));
      ASSERT_EQ(n, static_cast<size_t>(expected.footprint_count));
      for (size_t i = 0; i < n; ++i) {
        const rt::Footprint& e = expected.footprints[i];
        EXPECT_EQ(fp[i].foot, static_cast<int32_t>(e.foot));
        EXPECT_EQ(fp[i].kind, static_cast<int32_t>(e.kind));
        EXPECT_EQ(fp[i].pivot, static_cast<int32_t>(e.pivot));
        EXPECT_EQ(fp[i].pose.x_m, e.pose.position.x);
        EXPECT_EQ(fp[i].pose.y_m, e.pose.position.y);
        EXPECT_EQ(fp[i].pose.heading_rad, e.pose.heading_rad);
        EXPECT_EQ(fp[i].lift_s, e.lift_s);
        EXPECT_EQ(fp[i].land_s, e.land_s);
        EXPECT_LT(fp[i].lift_s, fp[i].land_s);
      }
      std::vector<holostep_plan_override> ov(HOLOSTEP_MAX_OVERRIDES);
      ASSERT_OK(holostep_plan_overrides(p, ov.data(), ov.size(), &n));
      ASSERT_EQ(n, static_cast<size_t>(expected.override_count));
      for (size_t i = 0; i < n; ++i) {
        EXPECT_EQ(ov[i].what, static_cast<int32_t>(expected.overrides[i].what));
        EXPECT_STREQ(ov[i].limit, expected.overrides[i].limit);
      }
      ASSERT_OK(holostep_plan_destroy(p));
    }
  }
}

// has_start = 0 plans from the feet side by side at the model's median rest gap (the prior's
// gap without a model); holostep_plan_request_init(), which knows no model, writes the prior's
// start, so setting has_start alone plans the same as no model would.
TEST_F(PlanApi, NoStartIsSideBySideAtTheModelsRestGap) {
  const rt::ModelPtr runtime_model = rt::load_default_model().value();
  const rt::PlannerSettings settings;
  holostep_plan_request a = sample_request();
  for (const bool with_model : {true, false}) {
    const rt::SteppingModel* m = with_model ? runtime_model.get() : nullptr;
    holostep_plan_request b = a;
    b.has_start = 1;
    b.start = rt_to_c_rest(rt::side_by_side_start(
        rt::GroundPose{},
        rt::default_rest_gap_m(m, rt::kPopulationSubject, a.body_height_m, settings)));
    holostep_plan *pa = nullptr, *pb = nullptr;
    ASSERT_OK(holostep_plan_create(with_model ? model : nullptr, &a, &pa));
    ASSERT_OK(holostep_plan_create(with_model ? model : nullptr, &b, &pb));
    EXPECT_EQ(plan_json_of(pa), plan_json_of(pb)) << "with model: " << with_model;
    holostep_plan_destroy(pa);
    holostep_plan_destroy(pb);
  }
  // The start init writes is the prior's gap, right foot on +x.
  EXPECT_LT(a.start.left.x_m, a.start.right.x_m) << "x is the character's right";
  EXPECT_NEAR(a.start.right.x_m - a.start.left.x_m, settings.prior_rest_gap_bh * a.body_height_m,
              1e-6);
}

// The same repositioning from a start elsewhere in the world: a goal given in the start pelvis
// frame moves and turns with the start; the footprints are the same ones moved rigidly.
TEST_F(PlanApi, StartAndGoalFrames) {
  holostep_plan_request here = sample_request();
  here.has_start = 1;
  // Away from the planner's thresholds (90 degrees is rule_step_turn_deg): a rotated frame
  // changes the last bits of every coordinate.
  here.goal = {0.25f, 0.15f, 1.2f};
  holostep_plan_request there = here;
  const float yaw = 0.6f, dx = 2.0f, dy = -1.0f;
  const auto move = [&](holostep_ground_pose p) {
    const float c = std::cos(yaw), s = std::sin(yaw);
    // Heading counter-clockwise from +y: a forward vector (0, 1) turns to (-sin, cos).
    return holostep_ground_pose{c * p.x_m - s * p.y_m + dx, s * p.x_m + c * p.y_m + dy,
                                p.heading_rad + yaw};
  };
  there.start = {move(here.start.pelvis), move(here.start.left), move(here.start.right)};
  holostep_plan *a = nullptr, *b = nullptr;
  ASSERT_OK(holostep_plan_create(model, &here, &a));
  ASSERT_OK(holostep_plan_create(model, &there, &b));
  holostep_footprint fa[HOLOSTEP_MAX_FOOTPRINTS], fb[HOLOSTEP_MAX_FOOTPRINTS];
  size_t na = 0, nb = 0;
  ASSERT_OK(holostep_plan_footprints(a, fa, HOLOSTEP_MAX_FOOTPRINTS, &na));
  ASSERT_OK(holostep_plan_footprints(b, fb, HOLOSTEP_MAX_FOOTPRINTS, &nb));
  ASSERT_EQ(na, nb);
  ASSERT_GT(na, 0u);
  for (size_t i = 0; i < na; ++i) {
    const holostep_ground_pose m = move(fa[i].pose);
    EXPECT_NEAR(fb[i].pose.x_m, m.x_m, 1e-4f) << i;
    EXPECT_NEAR(fb[i].pose.y_m, m.y_m, 1e-4f) << i;
    EXPECT_NEAR(std::remainder(fb[i].pose.heading_rad - m.heading_rad, 2 * kPi), 0.0, 1e-4) << i;
  }
  // The same goal given in the world frame plans the same.
  holostep_plan_request world = there;
  world.goal_frame = HOLOSTEP_GOAL_IN_WORLD_FRAME;
  world.goal = move(here.goal);  // the start pelvis of `here` is the origin
  holostep_plan* c = nullptr;
  ASSERT_OK(holostep_plan_create(model, &world, &c));
  holostep_footprint fc[HOLOSTEP_MAX_FOOTPRINTS];
  size_t nc = 0;
  ASSERT_OK(holostep_plan_footprints(c, fc, HOLOSTEP_MAX_FOOTPRINTS, &nc));
  ASSERT_EQ(nc, nb);
  for (size_t i = 0; i < nc; ++i) {
    EXPECT_NEAR(fc[i].pose.x_m, fb[i].pose.x_m, 1e-4f);
    EXPECT_NEAR(fc[i].pose.y_m, fb[i].pose.y_m, 1e-4f);
  }
  holostep_plan_destroy(a);
  holostep_plan_destroy(b);
  holostep_plan_destroy(c);
}

TEST_F(PlanApi, JsonRoundTripsAndPelvisEnds) {
  const std::string text = plan_json_of(plan);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  holostep_plan* back = nullptr;
  ASSERT_OK(holostep_plan_from_json(text.c_str(), &back));
  EXPECT_EQ(plan_json_of(back), text);

  holostep_plan_info info;
  info.size = sizeof info;
  ASSERT_OK(holostep_plan_info_get(plan, &info));
  holostep_ground_pose p0, p1, late;
  ASSERT_OK(holostep_plan_pelvis_at(plan, 0.0f, &p0));
  ASSERT_OK(holostep_plan_pelvis_at(plan, info.duration_s, &p1));
  ASSERT_OK(holostep_plan_pelvis_at(plan, info.duration_s + 100.0f, &late));
  EXPECT_NEAR(p0.x_m, info.start.pelvis.x_m, 1e-5f);
  EXPECT_NEAR(p0.y_m, info.start.pelvis.y_m, 1e-5f);
  EXPECT_NEAR(p1.x_m, info.final_pose.pelvis.x_m, 1e-4f);
  EXPECT_NEAR(p1.y_m, info.final_pose.pelvis.y_m, 1e-4f);
  EXPECT_NEAR(std::remainder(p1.heading_rad - info.final_pose.pelvis.heading_rad, 2 * kPi), 0.0,
              1e-4);
  EXPECT_EQ(late.x_m, p1.x_m) << "the pose holds after the end";
  holostep_plan_destroy(back);
}

}  // namespace
}  // namespace holostep::test
