// Every entry point of holostep.h given a NULL pointer, a wrong size field, a destroyed, foreign
// or wrongly-typed handle, and a non-finite number: each returns its status with a message naming
// the argument, and never crashes. (HeaderCoverage checks that every declared function appears
// in this file.)
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/plugin/plugin_fixture.h"
#include "tests/support/shared_data.h"

namespace holostep::test {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kNull = HOLOSTEP_ERROR_NULL_POINTER;
constexpr int kHandle = HOLOSTEP_ERROR_INVALID_HANDLE;
constexpr int kSize = HOLOSTEP_ERROR_BAD_SIZE;
constexpr int kFinite = HOLOSTEP_ERROR_NON_FINITE;

using BadInput = PluginObjects;

TEST_F(BadInput, ErrorsAndVersion) {
  EXPECT_STREQ(holostep_status_name(HOLOSTEP_OK), "ok");
  EXPECT_STREQ(holostep_status_name(HOLOSTEP_PLAN_GOAL_TOO_FAR), "goal_too_far");
  EXPECT_STREQ(holostep_status_name(HOLOSTEP_PLAN_BAD_REQUEST_JSON), "bad_request_json");
  EXPECT_STREQ(holostep_status_name(-7), "unknown");
  EXPECT_STREQ(holostep_status_name(101), "unknown");  // the planner's no_output is internal

  uint32_t abi = 0, major = 0, minor = 0, patch = 0;
  EXPECT_STATUS(holostep_version(nullptr, &major, &minor, &patch), kNull, "abi_version: NULL");
  EXPECT_STATUS(holostep_version(&abi, nullptr, &minor, &patch), kNull, "major: NULL");
  EXPECT_STATUS(holostep_version(&abi, &major, nullptr, &patch), kNull, "minor: NULL");
  EXPECT_STATUS(holostep_version(&abi, &major, &minor, nullptr), kNull, "patch: NULL");
  // A message names the function; a success clears it.
  EXPECT_NE(std::string(holostep_last_error()).find("holostep_version"), std::string::npos);
  EXPECT_OK(holostep_version(&abi, &major, &minor, &patch));
  EXPECT_EQ(abi, static_cast<uint32_t>(HOLOSTEP_ABI_VERSION));
  EXPECT_EQ(major, static_cast<uint32_t>(HOLOSTEP_VERSION_MAJOR));

  EXPECT_STATUS(holostep_live_handle_count(nullptr), kNull, "count: NULL");
  EXPECT_STATUS(holostep_plan_request_init(nullptr), kNull, "request: NULL");
  EXPECT_STATUS(holostep_character_options_init(nullptr), kNull, "options: NULL");
  EXPECT_STATUS(holostep_motion_settings_init(nullptr), kNull, "settings: NULL");
}

TEST_F(BadInput, ModelFunctions) {
  holostep_model* m = nullptr;
  EXPECT_STATUS(holostep_model_load_file(nullptr, &m), kNull, "path: NULL");
  EXPECT_STATUS(holostep_model_load_file("x.json", nullptr), kNull, "out: NULL");
  EXPECT_STATUS(holostep_model_load_file("/nonexistent/model.json", &m), HOLOSTEP_ERROR_IO,
                "/nonexistent/model.json: cannot be opened");
  const std::string dir = temp_dir("plugin_bad_model");
  const std::string bad = dir + "/bad.model.json";
  std::ofstream(bad) << R"({"schema": "holostep.model/1", "population": 3})";
  EXPECT_STATUS(holostep_model_load_file(bad.c_str(), &m), HOLOSTEP_ERROR_BAD_DATA, bad);
  EXPECT_EQ(m, nullptr);

  const char junk[] = "{\"schema\": nan}";
  EXPECT_STATUS(holostep_model_load_memory(nullptr, 3, "buf", &m), kNull, "data: NULL");
  EXPECT_STATUS(holostep_model_load_memory(junk, sizeof junk - 1, "buf", nullptr), kNull,
                "out: NULL");
  EXPECT_STATUS(holostep_model_load_memory(junk, sizeof junk - 1, "my-buffer", &m),
                HOLOSTEP_ERROR_BAD_DATA, "my-buffer");
  EXPECT_STATUS(holostep_model_load_memory(junk, sizeof junk - 1, nullptr, &m),
                HOLOSTEP_ERROR_BAD_DATA, "<memory>");
  EXPECT_STATUS(holostep_model_load_default(nullptr), kNull, "out: NULL");

  int32_t n = 0;
  EXPECT_STATUS(holostep_model_subject_count(nullptr, &n), kNull, "model: NULL");
  EXPECT_STATUS(holostep_model_subject_count(dead_model, &n), kHandle, "destroyed");
  EXPECT_STATUS(holostep_model_subject_count(foreign<holostep_model>(), &n), kHandle,
                "not a handle of this library");
  EXPECT_STATUS(holostep_model_subject_count(plan_as_model(), &n), kHandle,
                "a holostep_plan handle, not a holostep_model");
  EXPECT_STATUS(holostep_model_subject_count(model, nullptr), kNull, "count: NULL");

  int32_t index = 0;
  EXPECT_STATUS(holostep_model_find_subject(nullptr, "s1", &index), kNull, "model: NULL");
  EXPECT_STATUS(holostep_model_find_subject(dead_model, "s1", &index), kHandle, "destroyed");
  EXPECT_STATUS(holostep_model_find_subject(model, nullptr, &index), kNull, "id: NULL");
  EXPECT_STATUS(holostep_model_find_subject(model, "s1", nullptr), kNull, "index: NULL");
  EXPECT_STATUS(holostep_model_find_subject(model, "no-such-subject", &index),
                HOLOSTEP_ERROR_NOT_FOUND, "no subject 'no-such-subject'");

  EXPECT_STATUS(holostep_model_destroy(nullptr), kNull, "model: NULL");
  EXPECT_STATUS(holostep_model_destroy(dead_model), kHandle, "destroyed");
  EXPECT_STATUS(holostep_model_destroy(foreign<holostep_model>()), kHandle, "not a handle");
  EXPECT_STATUS(holostep_model_destroy(plan_as_model()), kHandle, "holostep_plan");
}

TEST_F(BadInput, CharacterFunctions) {
  holostep_character* c = nullptr;
  holostep_character_options o;
  ASSERT_OK(holostep_character_options_init(&o));
  holostep_character_options wrong = o;
  wrong.size = 8;
  holostep_character_options nan_units = o;
  nan_units.metres_per_unit = kNaN;

  EXPECT_STATUS(holostep_character_load_file(nullptr, &o, &c), kNull, "path: NULL");
  EXPECT_STATUS(holostep_character_load_file("a.glb", &o, nullptr), kNull, "out: NULL");
  EXPECT_STATUS(holostep_character_load_file("a.glb", &wrong, &c), kSize, "options->size is 8");
  EXPECT_STATUS(holostep_character_load_file("a.glb", &nan_units, &c), kFinite,
                "options->metres_per_unit: not a finite number (nan)");
  EXPECT_STATUS(holostep_character_load_file("/nonexistent/a.glb", nullptr, &c), HOLOSTEP_ERROR_IO,
                "/nonexistent/a.glb: cannot be opened");
  holostep_character_options bad_map = o;
  bad_map.rig_map_json = "{not json";
  EXPECT_STATUS(holostep_character_load_file("a.glb", &bad_map, &c), HOLOSTEP_ERROR_BAD_DATA,
                "options->rig_map_json");

  const char junk[] = "glTF\x02\0\0\0garbage";
  EXPECT_STATUS(holostep_character_load_memory(nullptr, 4, "j", &o, &c), kNull, "data: NULL");
  EXPECT_STATUS(holostep_character_load_memory(junk, sizeof junk, "j", &o, nullptr), kNull,
                "out: NULL");
  EXPECT_STATUS(holostep_character_load_memory(junk, sizeof junk, "j", &wrong, &c), kSize,
                "options->size");
  EXPECT_STATUS(holostep_character_load_memory(junk, sizeof junk, "j", &nan_units, &c), kFinite,
                "metres_per_unit");
  EXPECT_STATUS(holostep_character_load_memory(junk, sizeof junk, "junk.glb", nullptr, &c),
                HOLOSTEP_ERROR_BAD_DATA, "junk.glb");
  EXPECT_EQ(c, nullptr);
  EXPECT_STATUS(holostep_character_load_mannequin(nullptr), kNull, "out: NULL");

  holostep_character_info info;
  info.size = sizeof info;
  EXPECT_STATUS(holostep_character_info_get(nullptr, &info), kNull, "character: NULL");
  EXPECT_STATUS(holostep_character_info_get(dead_character, &info), kHandle, "destroyed");
  EXPECT_STATUS(holostep_character_info_get(model_as_character(), &info), kHandle,
                "a holostep_model handle, not a holostep_character");
  EXPECT_STATUS(holostep_character_info_get(character, nullptr), kNull, "out: NULL");
  info.size = 0;
  EXPECT_STATUS(holostep_character_info_get(character, &info), kSize, "out->size is 0");

  int32_t n = 0;
  EXPECT_STATUS(holostep_character_joint_count(nullptr, &n), kNull, "character: NULL");
  EXPECT_STATUS(holostep_character_joint_count(dead_character, &n), kHandle, "destroyed");
  EXPECT_STATUS(holostep_character_joint_count(character, nullptr), kNull, "count: NULL");

  char name[64];
  size_t written = 0;
  EXPECT_STATUS(holostep_character_joint_name(nullptr, 0, name, sizeof name, &written), kNull,
                "character: NULL");
  EXPECT_STATUS(holostep_character_joint_name(dead_character, 0, name, sizeof name, &written),
                kHandle, "destroyed");
  EXPECT_STATUS(holostep_character_joint_name(character, joints, name, sizeof name, &written),
                HOLOSTEP_ERROR_INVALID_ARGUMENT, "index");
  EXPECT_STATUS(holostep_character_joint_name(character, -1, name, sizeof name, &written),
                HOLOSTEP_ERROR_INVALID_ARGUMENT, "index: -1");
  EXPECT_STATUS(holostep_character_joint_name(character, 0, name, sizeof name, nullptr), kNull,
                "written: NULL");
  EXPECT_STATUS(holostep_character_joint_name(character, 0, nullptr, 5, &written), kNull,
                "out: NULL");

  int32_t index = 0;
  EXPECT_STATUS(holostep_character_find_joint(nullptr, "pelvis", &index), kNull, "character");
  EXPECT_STATUS(holostep_character_find_joint(dead_character, "pelvis", &index), kHandle,
                "destroyed");
  EXPECT_STATUS(holostep_character_find_joint(character, nullptr, &index), kNull, "name: NULL");
  EXPECT_STATUS(holostep_character_find_joint(character, "pelvis", nullptr), kNull, "index: NULL");
  EXPECT_STATUS(holostep_character_find_joint(character, "tail_01", &index),
                HOLOSTEP_ERROR_NOT_FOUND, "mannequin has no joint named 'tail_01'");

  std::vector<int32_t> parents(static_cast<std::size_t>(joints), 99);
  EXPECT_STATUS(holostep_character_parents(nullptr, parents.data(), parents.size(), &written),
                kNull, "character: NULL");
  EXPECT_STATUS(
      holostep_character_parents(dead_character, parents.data(), parents.size(), &written), kHandle,
      "destroyed");
  EXPECT_STATUS(holostep_character_parents(character, parents.data(), parents.size(), nullptr),
                kNull, "written: NULL");
  EXPECT_STATUS(holostep_character_parents(character, nullptr, parents.size(), &written), kNull,
                "out: NULL");
  EXPECT_STATUS(holostep_character_parents(character, parents.data(), 3, &written),
                HOLOSTEP_ERROR_BUFFER_TOO_SMALL, "capacity 3");
  EXPECT_EQ(written, parents.size());
  EXPECT_EQ(parents[0], 99) << "nothing is written when the array is too small";

  std::vector<holostep_joint_transform> locals(static_cast<std::size_t>(joints));
  EXPECT_STATUS(holostep_character_rest_pose(nullptr, locals.data(), nullptr, locals.size()), kNull,
                "character: NULL");
  EXPECT_STATUS(holostep_character_rest_pose(dead_character, locals.data(), nullptr, locals.size()),
                kHandle, "destroyed");
  EXPECT_STATUS(holostep_character_rest_pose(character, nullptr, nullptr, locals.size()), kNull,
                "both NULL");
  EXPECT_STATUS(holostep_character_rest_pose(character, locals.data(), nullptr, 2),
                HOLOSTEP_ERROR_BUFFER_TOO_SMALL, "joint_capacity: 2");

  EXPECT_STATUS(holostep_character_destroy(nullptr), kNull, "character: NULL");
  EXPECT_STATUS(holostep_character_destroy(dead_character), kHandle, "destroyed");
  EXPECT_STATUS(holostep_character_destroy(model_as_character()), kHandle, "holostep_model");
}

TEST_F(BadInput, PlanFunctions) {
  holostep_plan* p = nullptr;
  const holostep_plan_request good = sample_request();
  EXPECT_STATUS(holostep_plan_create(dead_model, &good, &p), kHandle, "model: a destroyed");
  EXPECT_STATUS(holostep_plan_create(plan_as_model(), &good, &p), kHandle, "holostep_plan");
  EXPECT_STATUS(holostep_plan_create(model, nullptr, &p), kNull, "request: NULL");
  EXPECT_STATUS(holostep_plan_create(model, &good, nullptr), kNull, "out: NULL");
  holostep_plan_request r = good;
  r.size = sizeof r - 8;
  EXPECT_STATUS(holostep_plan_create(model, &r, &p), kSize, "request->size is 88");
  r = good;
  r.goal.x_m = kNaN;
  EXPECT_STATUS(holostep_plan_create(model, &r, &p), kFinite, "request->goal.x_m");
  r = good;
  r.goal.heading_rad = -kInf;
  EXPECT_STATUS(holostep_plan_create(model, &r, &p), kFinite, "request->goal.heading_rad");
  r = good;
  r.variability = kNaN;
  EXPECT_STATUS(holostep_plan_create(model, &r, &p), kFinite, "request->variability");
  r = good;
  r.body_height_m = kInf;
  EXPECT_STATUS(holostep_plan_create(model, &r, &p), kFinite, "request->body_height_m: not a");
  r = good;
  r.has_start = 1;
  r.start.left.y_m = kNaN;
  EXPECT_STATUS(holostep_plan_create(model, &r, &p), kFinite, "request->start.left.y_m");
  r = good;
  r.start.left.y_m = kNaN;  // not read without has_start
  EXPECT_OK(holostep_plan_create(model, &r, &p));
  EXPECT_OK(holostep_plan_destroy(p));
  r = good;
  r.strategy = 7;
  EXPECT_STATUS(holostep_plan_create(model, &r, &p), HOLOSTEP_ERROR_INVALID_ARGUMENT,
                "request->strategy: 7 is outside 0..2");
  r = good;
  r.step_count = 17;
  EXPECT_STATUS(holostep_plan_create(model, &r, &p), HOLOSTEP_ERROR_INVALID_ARGUMENT,
                "request->step_count");
  r = good;
  r.goal = {3.0f, 0.0f, 0.0f};
  EXPECT_STATUS(holostep_plan_create(model, &r, &p), HOLOSTEP_PLAN_GOAL_TOO_FAR, "goal_too_far");
  r = good;
  r.body_height_m = -1.0f;
  EXPECT_STATUS(holostep_plan_create(model, &r, &p), HOLOSTEP_PLAN_BODY_HEIGHT_NOT_POSITIVE,
                "body_height");
  r = good;
  r.subject = 1000;
  EXPECT_STATUS(holostep_plan_create(model, &r, &p), HOLOSTEP_PLAN_BAD_OPTION, "subject");

  // Among obstacles: the request as above, the obstacles (tests/plugin/obstacle_api_test.cpp
  // refuses each of their members by name).
  holostep_obstacle post{};
  post.shape = HOLOSTEP_OBSTACLE_CIRCLE;
  post.x_m = 1.0f;
  post.radius_m = kNaN;
  EXPECT_STATUS(holostep_plan_create_among_obstacles(dead_model, &good, &post, 1, &p), kHandle,
                "model: a destroyed");
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, nullptr, &post, 1, &p), kNull,
                "request: NULL");
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &good, nullptr, 1, &p), kNull,
                "obstacles: NULL");
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &good, &post, 1, nullptr), kNull,
                "out: NULL");
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &good, &post, 1, &p), kFinite,
                "obstacles[0].radius_m");

  EXPECT_STATUS(holostep_plan_from_json(nullptr, &p), kNull, "plan_json: NULL");
  EXPECT_STATUS(holostep_plan_from_json("{}", nullptr), kNull, "out: NULL");
  EXPECT_STATUS(holostep_plan_from_json("{\"schema\": \"holostep.plan/1\"}", &p),
                HOLOSTEP_ERROR_BAD_DATA, "plan_json: ");

  holostep_plan_info info;
  info.size = sizeof info;
  EXPECT_STATUS(holostep_plan_info_get(nullptr, &info), kNull, "plan: NULL");
  EXPECT_STATUS(holostep_plan_info_get(dead_plan, &info), kHandle, "destroyed");
  EXPECT_STATUS(holostep_plan_info_get(agent_as_plan(), &info), kHandle, "holostep_agent");
  EXPECT_STATUS(holostep_plan_info_get(plan, nullptr), kNull, "out: NULL");
  info.size = 1000;
  EXPECT_STATUS(holostep_plan_info_get(plan, &info), kSize, "out->size is 1000");

  holostep_footprint fp[HOLOSTEP_MAX_FOOTPRINTS];
  size_t written = 0;
  EXPECT_STATUS(holostep_plan_footprints(nullptr, fp, 16, &written), kNull, "plan: NULL");
  EXPECT_STATUS(holostep_plan_footprints(dead_plan, fp, 16, &written), kHandle, "destroyed");
  EXPECT_STATUS(holostep_plan_footprints(plan, fp, 16, nullptr), kNull, "written: NULL");
  EXPECT_STATUS(holostep_plan_footprints(plan, nullptr, 16, &written), kNull, "out: NULL");
  EXPECT_STATUS(holostep_plan_footprints(plan, fp, 1, &written), HOLOSTEP_ERROR_BUFFER_TOO_SMALL,
                "capacity 1");

  holostep_plan_override ov[HOLOSTEP_MAX_OVERRIDES];
  EXPECT_STATUS(holostep_plan_overrides(nullptr, ov, 4, &written), kNull, "plan: NULL");
  EXPECT_STATUS(holostep_plan_overrides(dead_plan, ov, 4, &written), kHandle, "destroyed");
  EXPECT_STATUS(holostep_plan_overrides(plan, ov, 4, nullptr), kNull, "written: NULL");
  EXPECT_STATUS(holostep_plan_overrides(plan, nullptr, 4, &written), kNull, "out: NULL");

  holostep_ground_pose pose;
  EXPECT_STATUS(holostep_plan_pelvis_at(nullptr, 0.5f, &pose), kNull, "plan: NULL");
  EXPECT_STATUS(holostep_plan_pelvis_at(dead_plan, 0.5f, &pose), kHandle, "destroyed");
  EXPECT_STATUS(holostep_plan_pelvis_at(plan, kNaN, &pose), kFinite, "t_s: not a finite");
  EXPECT_STATUS(holostep_plan_pelvis_at(plan, kInf, &pose), kFinite, "t_s: not a finite");
  EXPECT_STATUS(holostep_plan_pelvis_at(plan, 0.5f, nullptr), kNull, "out: NULL");

  char text[8];
  EXPECT_STATUS(holostep_plan_to_json(nullptr, text, sizeof text, &written), kNull, "plan");
  EXPECT_STATUS(holostep_plan_to_json(dead_plan, text, sizeof text, &written), kHandle,
                "destroyed");
  EXPECT_STATUS(holostep_plan_to_json(plan, text, sizeof text, nullptr), kNull, "written");
  EXPECT_STATUS(holostep_plan_to_json(plan, nullptr, 8, &written), kNull, "out: NULL");
  EXPECT_STATUS(holostep_plan_to_json(plan, text, sizeof text, &written),
                HOLOSTEP_ERROR_BUFFER_TOO_SMALL, "out_size is 8");

  EXPECT_STATUS(holostep_plan_destroy(nullptr), kNull, "plan: NULL");
  EXPECT_STATUS(holostep_plan_destroy(dead_plan), kHandle, "destroyed");
  EXPECT_STATUS(holostep_plan_destroy(agent_as_plan()), kHandle, "holostep_agent");
}

TEST_F(BadInput, PlanJsonFunctions) {
  char out[16384];
  size_t written = 0;
  const char* good = R"({"to": [0.3, 0.2, 90]})";
  EXPECT_STATUS(holostep_plan_json(nullptr, out, sizeof out, &written), kNull,
                "request_json: NULL");
  EXPECT_STATUS(holostep_plan_json(good, out, sizeof out, nullptr), kNull, "written: NULL");
  EXPECT_STATUS(holostep_plan_json(good, nullptr, 10, &written), kNull, "out: NULL");
  // Non-finite numbers: JSON has no NaN literal, and an overflowing one is refused by name.
  EXPECT_STATUS(holostep_plan_json(R"({"to": [NaN, 0, 0]})", out, sizeof out, &written),
                HOLOSTEP_PLAN_BAD_REQUEST_JSON, "not JSON");
  EXPECT_STATUS(holostep_plan_json(R"({"to": [1e999, 0, 0]})", out, sizeof out, &written),
                HOLOSTEP_PLAN_BAD_REQUEST_JSON, "number overflow");
  // Finite as a double, infinite as the planner's float.
  EXPECT_STATUS(holostep_plan_json(R"({"to": [0, 4e38, 0]})", out, sizeof out, &written),
                HOLOSTEP_PLAN_BAD_REQUEST_JSON, "to[1]: not a finite number");
  EXPECT_STREQ(out, "") << "a failure leaves an empty string";
  EXPECT_EQ(written, 0u);
  EXPECT_STATUS(
      holostep_plan_json(R"({"to": [0.3, 0.2, 90], "colour": 1})", out, sizeof out, &written),
      HOLOSTEP_PLAN_BAD_REQUEST_JSON, "colour: unknown key");
  EXPECT_STATUS(holostep_plan_json(R"({"to": [9, 0, 0]})", out, sizeof out, &written),
                HOLOSTEP_PLAN_GOAL_TOO_FAR, "goal_too_far");

  EXPECT_STATUS(holostep_model_plan_json(dead_model, good, out, sizeof out, &written), kHandle,
                "model: a destroyed");
  EXPECT_STATUS(
      holostep_model_plan_json(foreign<holostep_model>(), good, out, sizeof out, &written), kHandle,
      "not a handle");
  EXPECT_STATUS(holostep_model_plan_json(model, nullptr, out, sizeof out, &written), kNull,
                "request_json: NULL");
  EXPECT_STATUS(holostep_model_plan_json(model, good, out, sizeof out, nullptr), kNull,
                "written: NULL");
  EXPECT_STATUS(holostep_model_plan_json(nullptr, R"({"to": [0, 0, 0], "variability": 2})", out,
                                         sizeof out, &written),
                HOLOSTEP_PLAN_BAD_REQUEST_JSON, "variability");
}

TEST_F(BadInput, AgentFunctions) {
  holostep_agent* a = nullptr;
  holostep_motion_settings s;
  ASSERT_OK(holostep_motion_settings_init(&s));
  EXPECT_STATUS(holostep_agent_create(nullptr, plan, &s, &a), kNull, "character: NULL");
  EXPECT_STATUS(holostep_agent_create(dead_character, plan, &s, &a), kHandle, "character: a");
  EXPECT_STATUS(holostep_agent_create(character, nullptr, &s, &a), kNull, "plan: NULL");
  EXPECT_STATUS(holostep_agent_create(character, dead_plan, &s, &a), kHandle, "plan: a destroyed");
  EXPECT_STATUS(holostep_agent_create(character, agent_as_plan(), &s, &a), kHandle,
                "holostep_agent handle");
  EXPECT_STATUS(holostep_agent_create(character, plan, &s, nullptr), kNull, "out: NULL");
  holostep_motion_settings bad = s;
  bad.size = 4;
  EXPECT_STATUS(holostep_agent_create(character, plan, &bad, &a), kSize, "settings->size is 4");
  bad = s;
  bad.swing_height_bh = kNaN;
  EXPECT_STATUS(holostep_agent_create(character, plan, &bad, &a), kFinite,
                "settings->swing_height_bh");
  bad = s;
  bad.max_reach_fraction = kInf;
  EXPECT_STATUS(holostep_agent_create(character, plan, &bad, &a), kFinite,
                "settings->max_reach_fraction");

  float d = 0.0f;
  EXPECT_STATUS(holostep_agent_duration(nullptr, &d), kNull, "agent: NULL");
  EXPECT_STATUS(holostep_agent_duration(dead_agent, &d), kHandle, "destroyed");
  EXPECT_STATUS(holostep_agent_duration(character_as_agent(), &d), kHandle,
                "a holostep_character handle, not a holostep_agent");
  EXPECT_STATUS(holostep_agent_duration(agent, nullptr), kNull, "duration_s: NULL");

  int32_t n = 0;
  EXPECT_STATUS(holostep_agent_joint_count(nullptr, &n), kNull, "agent: NULL");
  EXPECT_STATUS(holostep_agent_joint_count(dead_agent, &n), kHandle, "destroyed");
  EXPECT_STATUS(holostep_agent_joint_count(agent, nullptr), kNull, "count: NULL");

  std::vector<holostep_joint_transform> locals(static_cast<std::size_t>(joints));
  std::vector<float> models(static_cast<std::size_t>(joints) * HOLOSTEP_MATRIX_FLOATS);
  const size_t cap = locals.size();
  EXPECT_STATUS(holostep_agent_evaluate(nullptr, 0.5f, locals.data(), models.data(), cap), kNull,
                "agent: NULL");
  EXPECT_STATUS(holostep_agent_evaluate(dead_agent, 0.5f, locals.data(), models.data(), cap),
                kHandle, "destroyed");
  EXPECT_STATUS(holostep_agent_evaluate(agent, kNaN, locals.data(), models.data(), cap), kFinite,
                "t_s: not a finite number (nan)");
  EXPECT_STATUS(holostep_agent_evaluate(agent, -kInf, locals.data(), models.data(), cap), kFinite,
                "(-inf)");
  EXPECT_STATUS(holostep_agent_evaluate(agent, 0.5f, nullptr, nullptr, cap), kNull, "both NULL");
  EXPECT_STATUS(holostep_agent_evaluate(agent, 0.5f, locals.data(), models.data(), cap - 1),
                HOLOSTEP_ERROR_BUFFER_TOO_SMALL, "joint_capacity");

  holostep_agent_state st;
  st.size = sizeof st;
  EXPECT_STATUS(holostep_agent_state_get(nullptr, 0.5f, &st), kNull, "agent: NULL");
  EXPECT_STATUS(holostep_agent_state_get(dead_agent, 0.5f, &st), kHandle, "destroyed");
  EXPECT_STATUS(holostep_agent_state_get(agent, kNaN, &st), kFinite, "t_s");
  EXPECT_STATUS(holostep_agent_state_get(agent, 0.5f, nullptr), kNull, "out: NULL");
  st.size = sizeof st + 4;
  EXPECT_STATUS(holostep_agent_state_get(agent, 0.5f, &st), kSize, "out->size");

  holostep_footprint fp[HOLOSTEP_MAX_FOOTPRINTS];
  size_t written = 0;
  EXPECT_STATUS(holostep_agent_footprints(nullptr, fp, 16, &written), kNull, "agent: NULL");
  EXPECT_STATUS(holostep_agent_footprints(dead_agent, fp, 16, &written), kHandle, "destroyed");
  EXPECT_STATUS(holostep_agent_footprints(agent, fp, 16, nullptr), kNull, "written: NULL");
  EXPECT_STATUS(holostep_agent_footprints(agent, nullptr, 16, &written), kNull, "out: NULL");
  EXPECT_STATUS(holostep_agent_footprints(agent, fp, 0, &written), HOLOSTEP_ERROR_BUFFER_TOO_SMALL,
                "capacity 0");

  // Re-targeting and chaining: a new agent, or a named refusal.
  holostep_agent* next = nullptr;
  const holostep_ground_pose goal{0.0f, 0.3f, 0.0f};
  EXPECT_STATUS(holostep_agent_retarget(nullptr, nullptr, nullptr, goal, 0.5f, &next), kNull,
                "agent: NULL");
  EXPECT_STATUS(holostep_agent_retarget(dead_agent, nullptr, nullptr, goal, 0.5f, &next), kHandle,
                "destroyed");
  EXPECT_STATUS(holostep_agent_retarget(agent, nullptr, nullptr, goal, kNaN, &next), kFinite,
                "now_s");
  EXPECT_STATUS(holostep_agent_retarget(agent, nullptr, nullptr, {0.0f, kInf, 0.0f}, 0.5f, &next),
                kFinite, "goal.y_m");
  EXPECT_STATUS(holostep_agent_retarget(agent, nullptr, nullptr, goal, 0.5f, nullptr), kNull,
                "out: NULL");
  EXPECT_STATUS(holostep_agent_queue_goal(agent, plan_as_model(), nullptr, goal, &next), kHandle,
                "holostep_plan");
  EXPECT_STATUS(holostep_agent_queue_goal(agent, nullptr, nullptr, goal, nullptr), kNull,
                "out: NULL");
  EXPECT_EQ(next, nullptr);
  holostep_plan* agent_plan = nullptr;
  EXPECT_STATUS(holostep_agent_plan(dead_agent, &agent_plan), kHandle, "destroyed");
  EXPECT_STATUS(holostep_agent_plan(agent, nullptr), kNull, "out: NULL");

  EXPECT_STATUS(holostep_agent_destroy(nullptr), kNull, "agent: NULL");
  EXPECT_STATUS(holostep_agent_destroy(dead_agent), kHandle, "destroyed");
  EXPECT_STATUS(holostep_agent_destroy(character_as_agent()), kHandle, "holostep_character");
}

TEST_F(BadInput, BatchFunction) {
  holostep_character* other = nullptr;
  ASSERT_OK(holostep_character_load_mannequin(&other));
  holostep_agent* other_agent = nullptr;
  ASSERT_OK(holostep_agent_create(other, plan, nullptr, &other_agent));

  const std::size_t n = static_cast<std::size_t>(joints);
  std::vector<holostep_joint_transform> locals(2 * n);
  std::vector<float> models(2 * n * HOLOSTEP_MATRIX_FLOATS, 7.0f);
  const holostep_agent* agents[2] = {agent, agent};
  float times[2] = {0.1f, 0.2f};
  EXPECT_STATUS(holostep_agents_evaluate(nullptr, 2, times, locals.data(), models.data(), 2 * n, 1),
                kNull, "agents: NULL");
  EXPECT_STATUS(
      holostep_agents_evaluate(agents, 2, nullptr, locals.data(), models.data(), 2 * n, 1), kNull,
      "times_s: NULL");
  EXPECT_STATUS(holostep_agents_evaluate(agents, 2, times, nullptr, nullptr, 2 * n, 1), kNull,
                "both NULL");
  EXPECT_STATUS(
      holostep_agents_evaluate(agents, 2, times, locals.data(), models.data(), 2 * n - 1, 1),
      HOLOSTEP_ERROR_BUFFER_TOO_SMALL, "joint_capacity");
  EXPECT_STATUS(holostep_agents_evaluate(agents, 2, times, locals.data(), models.data(), 2 * n, -1),
                HOLOSTEP_ERROR_INVALID_ARGUMENT, "thread_count: -1");
  times[1] = kNaN;
  EXPECT_STATUS(holostep_agents_evaluate(agents, 2, times, locals.data(), models.data(), 2 * n, 2),
                kFinite, "times_s[1]: not a finite number");
  times[1] = 0.2f;
  agents[1] = dead_agent;
  EXPECT_STATUS(holostep_agents_evaluate(agents, 2, times, locals.data(), models.data(), 2 * n, 2),
                kHandle, "agents[1]: a destroyed handle");
  agents[1] = nullptr;
  EXPECT_STATUS(holostep_agents_evaluate(agents, 2, times, locals.data(), models.data(), 2 * n, 2),
                kNull, "agents[1]: NULL");
  agents[1] = other_agent;
  EXPECT_STATUS(holostep_agents_evaluate(agents, 2, times, locals.data(), models.data(), 2 * n, 2),
                HOLOSTEP_ERROR_INVALID_ARGUMENT, "agents[1]: follows another character");
  for (const float v : models) ASSERT_EQ(v, 7.0f) << "a refused batch writes nothing";

  EXPECT_OK(holostep_agent_destroy(other_agent));
  EXPECT_OK(holostep_character_destroy(other));
}

// Every function the header declares is called above.
TEST(HeaderCoverage, EveryDeclaredFunctionIsCalledByTheBadInputTests) {
  std::ifstream header(source_path("plugin/include/holostep/holostep.h"));
  std::ifstream self(source_path("tests/plugin/bad_input_test.cpp"));
  ASSERT_TRUE(header && self);
  std::stringstream h, t;
  h << header.rdbuf();
  t << self.rdbuf();
  const std::string header_text = h.str();
  const std::string test_text = t.str();
  const std::regex declared(R"(HOLOSTEP_API\s+[^;(]*?\b(holostep_\w+)\s*\()");
  std::set<std::string> names;
  for (auto it = std::sregex_iterator(header_text.begin(), header_text.end(), declared);
       it != std::sregex_iterator(); ++it) {
    names.insert((*it)[1]);
  }
  EXPECT_GE(names.size(), 40u);
  for (const std::string& name : names) {
    EXPECT_NE(test_text.find(name + "("), std::string::npos) << name << " is never called here";
  }
}

}  // namespace
}  // namespace holostep::test
