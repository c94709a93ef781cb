// holostep.plan/1: the writer's bytes are a function of the plan, the parser reads them back to
// the same plan (and the same bytes), and every malformed field is refused by name.
#include "runtime/planner/plan_json.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "runtime/planner/plan_footsteps_job.h"
#include "tests/planner/plan_request_fixtures.h"

namespace holostep::runtime {
namespace {

Plan plan_for(float dx, float dy, float gamma_deg) {
  Plan plan;
  PlanFootstepsJob job;
  job.request = test::request_to(dx, dy, gamma_deg);
  job.output = &plan;
  EXPECT_TRUE(job.Run().ok());
  return plan;
}

TEST(PlanJson, HoldsTheIssuesFieldsInDegreesWithAFinalNewline) {
  const Plan plan = plan_for(0.3f, 0.2f, 90.0f);
  const std::string text = plan_to_json(plan);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find('\n'), text.size() - 1) << "one line";
  const auto j = nlohmann::json::parse(text);
  for (const char* k :
       {"schema", "starting_foot", "step_count", "strategy", "probabilities", "start", "final",
        "footprints", "duration_s", "overrides", "extrapolated", "pelvis_curve"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_EQ(j["schema"], "holostep.plan/1");
  EXPECT_EQ(j["step_count"].get<int>(), plan.step_count);
  EXPECT_EQ(j["footprints"].size(), static_cast<std::size_t>(plan.step_count));
  EXPECT_NEAR(j["final"]["pelvis"]["heading_deg"].get<double>(), 90.0, 1e-4);
  EXPECT_NEAR(j["final"]["pelvis"]["x_m"].get<double>(), 0.3, 1e-6);
  const auto& f0 = j["footprints"][0];
  for (const char* k : {"foot", "x_m", "y_m", "heading_deg", "lift_s", "land_s"}) {
    EXPECT_TRUE(f0.contains(k)) << k;
  }
  EXPECT_NEAR(f0["heading_deg"].get<double>(), plan.footprints[0].pose.heading_rad * 57.29578,
              1e-3);
}

TEST(PlanJson, RoundTripGivesTheSamePlanAndTheSameBytes) {
  for (const float gamma : {-180.0f, -95.0f, 0.0f, 45.0f, 179.0f}) {
    const Plan plan = plan_for(-0.25f, 0.4f, gamma);
    const std::string text = plan_to_json(plan);
    Plan back;
    const PlanParseResult r = parse_plan_json(text, back);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(plan_to_json(back), text);
    ASSERT_EQ(back.footprint_count, plan.footprint_count);
    for (int j = 0; j < plan.footprint_count; ++j) {
      EXPECT_EQ(back.footprints[j].pose.position.x, plan.footprints[j].pose.position.x);
      EXPECT_EQ(back.footprints[j].lift_s, plan.footprints[j].lift_s);
      EXPECT_NEAR(back.footprints[j].pose.heading_rad, plan.footprints[j].pose.heading_rad, 1e-5);
      EXPECT_EQ(back.footprints[j].foot, plan.footprints[j].foot);
      EXPECT_EQ(back.footprints[j].kind, plan.footprints[j].kind);
    }
    EXPECT_EQ(back.pelvis.key_count, plan.pelvis.key_count);
    EXPECT_EQ(back.override_count, plan.override_count);
    for (int i = 0; i < plan.override_count; ++i) {
      EXPECT_STREQ(back.overrides[i].limit, plan.overrides[i].limit);
    }
  }
}

TEST(PlanJson, NegativeZeroIsWrittenAsZero) {
  Plan plan = plan_for(0.0f, 0.3f, 0.0f);
  plan.start.pelvis.position.x = -0.0f;
  const std::string text = plan_to_json(plan);
  EXPECT_EQ(text.find("-0,"), std::string::npos);
  EXPECT_EQ(text.find(":-0}"), std::string::npos);
}

// Each mutation of a valid plan's JSON must be refused with an error naming the field.
TEST(PlanJson, EveryBadFieldIsRefusedByName) {
  const Plan plan = plan_for(0.2f, 0.3f, 60.0f);
  const auto good = nlohmann::json::parse(plan_to_json(plan));
  struct Case {
    const char* name;
    void (*mutate)(nlohmann::json&);
    const char* field;
  };
  const Case cases[] = {
      {"schema", [](nlohmann::json& j) { j["schema"] = "holostep.plan/2"; }, "schema"},
      {"missing foot", [](nlohmann::json& j) { j.erase("starting_foot"); }, "starting_foot"},
      {"bad foot", [](nlohmann::json& j) { j["starting_foot"] = "middle"; }, "starting_foot"},
      {"count", [](nlohmann::json& j) { j["step_count"] = 99; }, "step_count"},
      {"count mismatch", [](nlohmann::json& j) { j["step_count"] = 1; }, "footprints"},
      {"x", [](nlohmann::json& j) { j["footprints"][1]["x_m"] = "far"; }, "footprints[1].x_m"},
      {"kind", [](nlohmann::json& j) { j["footprints"][0]["kind"] = "hop"; }, "footprints[0].kind"},
      {"land", [](nlohmann::json& j) { j["footprints"][0]["land_s"] = -5.0; },
       "footprints[0].land_s"},
      {"probs", [](nlohmann::json& j) { j["probabilities"]["step_count"] = {0.5}; },
       "probabilities.step_count"},
      {"start", [](nlohmann::json& j) { j["start"]["left"].erase("heading_deg"); },
       "start.left.heading_deg"},
      {"curve order", [](nlohmann::json& j) { j["pelvis_curve"][1]["t_s"] = -1.0; },
       "pelvis_curve[1].t_s"},
      {"limit",
       [](nlohmann::json& j) {
         j["overrides"] = nlohmann::json::array(
             {{{"what", "step_count_raised"}, {"requested", 2}, {"used", 3}, {"limit", "x"}}});
       },
       "overrides[0].limit"},
      {"seed", [](nlohmann::json& j) { j["seed"] = -1; }, "seed"},
      {"huge", [](nlohmann::json& j) { j["duration_s"] = 1e300; }, "duration_s"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = good;
    c.mutate(j);
    Plan out;
    const PlanParseResult r = parse_plan_json(j.dump(), out);
    EXPECT_FALSE(r.ok) << c.name;
    EXPECT_EQ(r.error.rfind(c.field, 0), 0u) << c.name << ": " << r.error;
  }
  Plan out;
  EXPECT_FALSE(parse_plan_json("{\"schema\": ", out).ok);
  EXPECT_FALSE(parse_plan_json("[]", out).ok);
  EXPECT_FALSE(parse_plan_json("", out).ok);
  const std::string deep(100000, '[');
  EXPECT_FALSE(parse_plan_json(deep, out).ok);
}

}  // namespace
}  // namespace holostep::runtime
