// holostep_plan_json answers what `holostep plan` prints for the same request, byte for byte with
// its final newline, and keeps its buffer contract (length without the NUL, the NUL when there is
// room, the needed length when out is too small).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/cli/cli_run.h"
#include "tests/plugin/plugin_fixture.h"

namespace holostep::test {
namespace {

std::string plan_json(const char* request, int* status = nullptr) {
  size_t n = 0;
  const int first = holostep_plan_json(request, nullptr, 0, &n);
  if (first != HOLOSTEP_ERROR_BUFFER_TOO_SMALL) {
    if (status != nullptr) *status = first;
    return "";
  }
  std::string out(n, '\0');
  const int s = holostep_plan_json(request, out.data(), out.size(), &n);
  if (status != nullptr) *status = s;
  EXPECT_EQ(n, out.size());
  return out;
}

std::string model_plan_json(const holostep_model* model, const char* request) {
  size_t n = 0;
  EXPECT_EQ(holostep_model_plan_json(model, request, nullptr, 0, &n),
            HOLOSTEP_ERROR_BUFFER_TOO_SMALL);
  std::string out(n, '\0');
  EXPECT_EQ(holostep_model_plan_json(model, request, out.data(), out.size(), &n), HOLOSTEP_OK)
      << holostep_last_error();
  return out;
}

TEST(PlanJson, BufferContract) {
  const char* request = R"({"to": [0.3, 0.2, 90], "foot": "left"})";
  size_t needed = 0;
  EXPECT_STATUS(holostep_plan_json(request, nullptr, 0, &needed), HOLOSTEP_ERROR_BUFFER_TOO_SMALL,
                "out_size is 0");
  ASSERT_GT(needed, 100u);

  std::vector<char> buf(needed + 8, '#');
  size_t written = 0;
  // One byte short: refused, *written = the need, out[0] = NUL, nothing else touched.
  EXPECT_STATUS(holostep_plan_json(request, buf.data(), needed - 1, &written),
                HOLOSTEP_ERROR_BUFFER_TOO_SMALL, "needs");
  EXPECT_EQ(written, needed);
  EXPECT_EQ(buf[0], '\0');
  EXPECT_EQ(buf[1], '#');
  // Exactly the length: the text without a NUL.
  EXPECT_OK(holostep_plan_json(request, buf.data(), needed, &written));
  EXPECT_EQ(written, needed);
  EXPECT_EQ(buf[needed - 1], '\n');
  EXPECT_EQ(buf[needed], '#');
  // Room for the NUL: it follows.
  EXPECT_OK(holostep_plan_json(request, buf.data(), needed + 1, &written));
  EXPECT_EQ(buf[needed], '\0');
  EXPECT_EQ(std::string(buf.data()).size(), needed);
  EXPECT_EQ(std::string(buf.data()).rfind("{\"schema\":\"holostep.plan/1\"", 0), 0u) << buf.data();
}

// Requests as `holostep plan` options and as the JSON object the C call takes.
struct CliCase {
  std::vector<std::string> args;
  const char* json;
};

TEST(PlanJson, SameBytesAsHolostepPlan) {
  const std::string dir = temp_dir("plugin_plan_json");
  const std::vector<CliCase> cases = {
      {{"--to", "0.3,0.2,90"}, R"({"to": [0.3, 0.2, 90]})"},
      {{"--to", "-0.25,0.1,-135", "--foot", "right", "--strategy", "line_of_sight", "--body-height",
        "1.62"},
       R"({"to": [-0.25, 0.1, -135], "foot": "right", "strategy": "line_of_sight",
           "body_height_m": 1.62})"},
      {{"--to", "0,0.4,180", "--steps", "5", "--seed", "42", "--variability", "0.8"},
       R"({"to": [0, 0.4, 180], "steps": 5, "seed": 42, "variability": 0.8})"},
      {{"--to-world", "1.2,3.1,30", "--from", "1,3,0,0.88,3,0,1.12,3,0"},
       R"({"to_world": [1.2, 3.1, 30], "from": {"pelvis": [1, 3, 0], "left": [0.88, 3, 0],
           "right": [1.12, 3, 0]}})"},
      {{"--to", "0.1,-0.3,45", "--placement", "rule", "--strategy", "shortest_path"},
       R"({"to": [0.1, -0.3, 45], "placement": "rule", "strategy": "shortest_path"})"},
  };
  for (const CliCase& c : cases) {
    std::vector<std::string> args = {"plan"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const CliRun cli = run_holostep(args, dir);
    ASSERT_EQ(cli.status, 0) << cli.err;
    int status = -1;
    EXPECT_EQ(plan_json(c.json, &status), cli.out) << c.json;
    EXPECT_EQ(status, HOLOSTEP_OK) << holostep_last_error();

    // --no-model is holostep_model_plan_json without a model.
    args.push_back("--no-model");
    const CliRun rules = run_holostep(args, dir);
    ASSERT_EQ(rules.status, 0) << rules.err;
    EXPECT_EQ(model_plan_json(nullptr, c.json), rules.out) << c.json;
  }
}

// The JSON call and the struct call make the same plan (degrees in JSON, radians in the struct).
TEST(PlanJson, SameAsPlanCreate) {
  holostep_model* model = nullptr;
  ASSERT_OK(holostep_model_load_default(&model));
  holostep_plan_request r;
  holostep_plan_request_init(&r);
  r.goal = {-0.2f, 0.25f, static_cast<float>(120.0 * (3.14159265358979323846 / 180.0))};
  r.starting_foot = HOLOSTEP_FOOT_OPTION_LEFT;
  r.seed = 9;
  r.variability = 0.5f;
  holostep_plan* plan = nullptr;
  ASSERT_OK(holostep_plan_create(model, &r, &plan));
  size_t n = 0;
  holostep_plan_to_json(plan, nullptr, 0, &n);
  std::string from_struct(n, '\0');
  ASSERT_OK(holostep_plan_to_json(plan, from_struct.data(), n, &n));
  EXPECT_EQ(
      model_plan_json(
          model, R"({"to": [-0.2, 0.25, 120], "foot": "left", "seed": 9, "variability": 0.5})"),
      from_struct);
  holostep_plan_destroy(plan);
  holostep_model_destroy(model);
}

}  // namespace
}  // namespace holostep::test
