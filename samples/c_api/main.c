/* A C program on the HoloStep C ABI (docs/c-api.md), and a test of it: it plans a repositioning
 * with the built-in model, animates the built-in mannequin along it, and prints both ankles'
 * model-space positions at eleven times of the plan as lines
 *
 *   pose T LX LY LZ RX RY RZ
 *
 * (CTest compares them with the runtime's own numbers, tests/plugin/runtime_feet_reference.cpp).
 * On the way it checks what any engine would rely on, and exits 1 naming what failed:
 * - the header and the library speak the same ABI;
 * - at the end of the plan each foot stands on its last footprint (1 mm);
 * - a batch of agents on two threads poses them as one-by-one calls do;
 * - holostep_plan_json gives the plan's own JSON for the same request;
 * - every handle is destroyed (the live count returns to where it started).
 *
 *   holostep_c_sample [DX_M DY_M GAMMA_DEG [auto|left|right]]    (default 0.3 0.2 90 auto) */
#include <holostep/holostep.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static int check(int status, const char* what) {
  if (status != HOLOSTEP_OK) {
    fprintf(stderr, "holostep_c_sample: %s: %s (%s)\n", what, holostep_status_name(status),
            holostep_last_error());
    exit(1);
  }
  return status;
}

static void require(int ok, const char* what) {
  if (!ok) {
    fprintf(stderr, "holostep_c_sample: check failed: %s\n", what);
    exit(1);
  }
}

/* The request as the JSON object holostep_plan_json takes. */
static void request_json(char* out, size_t size, double dx, double dy, double gamma_deg,
                         const char* foot) {
  snprintf(out, size, "{\"to\": [%.17g, %.17g, %.17g], \"foot\": \"%s\"}", dx, dy, gamma_deg, foot);
}

int main(int argc, char** argv) {
  double dx = 0.3, dy = 0.2, gamma_deg = 90.0;
  const char* foot = "auto";
  uint32_t abi, major, minor, patch;
  size_t live_at_start, live;
  holostep_model* model = NULL;
  holostep_character* character = NULL;
  holostep_plan* plan = NULL;
  holostep_agent* agent = NULL;
  holostep_character_info info;
  holostep_plan_request request;
  holostep_plan_info plan_info;
  holostep_agent_state state;
  holostep_footprint footprints[HOLOSTEP_MAX_FOOTPRINTS];
  size_t footprint_count = 0;
  float duration = 0.0f;
  float* models;
  int k, f;

  if (argc != 1 && argc != 4 && argc != 5) {
    fprintf(stderr, "usage: holostep_c_sample [DX_M DY_M GAMMA_DEG [auto|left|right]]\n");
    return 2;
  }
  if (argc >= 4) {
    dx = atof(argv[1]);
    dy = atof(argv[2]);
    gamma_deg = atof(argv[3]);
  }
  if (argc == 5) foot = argv[4];

  check(holostep_version(&abi, &major, &minor, &patch), "holostep_version");
  require(abi == HOLOSTEP_ABI_VERSION, "the library's ABI is the header's");
  printf("holostep %u.%u.%u, ABI %u\n", major, minor, patch, abi);
  check(holostep_live_handle_count(&live_at_start), "holostep_live_handle_count");

  check(holostep_model_load_default(&model), "holostep_model_load_default");
  check(holostep_character_load_mannequin(&character), "holostep_character_load_mannequin");
  info.size = sizeof info;
  check(holostep_character_info_get(character, &info), "holostep_character_info_get");

  check(holostep_plan_request_init(&request), "holostep_plan_request_init");
  request.goal.x_m = (float)dx;
  request.goal.y_m = (float)dy;
  request.goal.heading_rad = (float)(gamma_deg * (PI / 180.0));
  request.starting_foot = strcmp(foot, "left") == 0    ? HOLOSTEP_FOOT_OPTION_LEFT
                          : strcmp(foot, "right") == 0 ? HOLOSTEP_FOOT_OPTION_RIGHT
                                                       : HOLOSTEP_FOOT_OPTION_AUTO;
  check(holostep_plan_create(model, &request, &plan), "holostep_plan_create");
  plan_info.size = sizeof plan_info;
  check(holostep_plan_info_get(plan, &plan_info), "holostep_plan_info_get");
  printf("plan: starting foot %s (P(left) %.3f), %d steps, strategy %d, %.2f s\n",
         plan_info.starting_foot == HOLOSTEP_FOOT_LEFT ? "left" : "right", plan_info.p_left,
         plan_info.step_count, plan_info.strategy, plan_info.duration_s);
  check(holostep_plan_footprints(plan, footprints, HOLOSTEP_MAX_FOOTPRINTS, &footprint_count),
        "holostep_plan_footprints");

  check(holostep_agent_create(character, plan, NULL, &agent), "holostep_agent_create");
  check(holostep_agent_duration(agent, &duration), "holostep_agent_duration");
  models = (float*)malloc(sizeof(float) * HOLOSTEP_MATRIX_FLOATS * (size_t)info.joint_count);
  require(models != NULL, "memory");
  for (k = 0; k <= 10; ++k) {
    const float t = duration * (float)k / 10.0f;
    const float* l = models + HOLOSTEP_MATRIX_FLOATS * info.legs[HOLOSTEP_FOOT_LEFT][2];
    const float* r = models + HOLOSTEP_MATRIX_FLOATS * info.legs[HOLOSTEP_FOOT_RIGHT][2];
    check(holostep_agent_evaluate(agent, t, NULL, models, (size_t)info.joint_count),
          "holostep_agent_evaluate");
    printf("pose %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", t, l[12], l[13], l[14], r[12], r[13],
           r[14]);
  }

  /* At the end each foot stands on its last footprint. */
  state.size = sizeof state;
  check(holostep_agent_state_get(agent, duration, &state), "holostep_agent_state_get");
  require(state.finished == 1, "the agent has finished at the plan's duration");
  for (f = 0; f < 2; ++f) {
    holostep_ground_pose last = f == 0 ? plan_info.start.left : plan_info.start.right;
    size_t i;
    for (i = 0; i < footprint_count; ++i) {
      if (footprints[i].foot == f) last = footprints[i].pose;
    }
    require(state.feet[f].in_stance == 1, "both feet in stance at the end");
    require(fabs(state.feet[f].pose.x_m - last.x_m) < 1e-3 &&
                fabs(state.feet[f].pose.y_m - last.y_m) < 1e-3,
            "each foot ends on its last footprint (1 mm)");
  }
  printf("check: feet on their last footprints\n");

  /* A batch of four agents (one plan, four times) on two threads poses as one-by-one calls. */
  {
    const holostep_agent* batch[4] = {agent, agent, agent, agent};
    const float times[4] = {0.0f, duration / 3.0f, duration / 2.0f, duration};
    const size_t joints = (size_t)info.joint_count;
    float* all = (float*)malloc(sizeof(float) * HOLOSTEP_MATRIX_FLOATS * joints * 4);
    require(all != NULL, "memory");
    check(holostep_agents_evaluate(batch, 4, times, NULL, all, 4 * joints, 2),
          "holostep_agents_evaluate");
    for (k = 0; k < 4; ++k) {
      check(holostep_agent_evaluate(agent, times[k], NULL, models, joints),
            "holostep_agent_evaluate");
      require(memcmp(models, all + (size_t)k * joints * HOLOSTEP_MATRIX_FLOATS,
                     sizeof(float) * HOLOSTEP_MATRIX_FLOATS * joints) == 0,
              "a batch on two threads poses as one-by-one calls");
    }
    free(all);
    printf("check: batch on 2 threads\n");
  }

  /* The scripting entry point answers the plan's own JSON. */
  {
    char json_request[256];
    char* a;
    char* b;
    size_t na = 0, nb = 0;
    request_json(json_request, sizeof json_request, dx, dy, gamma_deg, foot);
    require(holostep_plan_json(json_request, NULL, 0, &na) == HOLOSTEP_ERROR_BUFFER_TOO_SMALL,
            "holostep_plan_json asks for a buffer");
    require(holostep_plan_to_json(plan, NULL, 0, &nb) == HOLOSTEP_ERROR_BUFFER_TOO_SMALL,
            "holostep_plan_to_json asks for a buffer");
    a = (char*)malloc(na + 1);
    b = (char*)malloc(nb + 1);
    require(a != NULL && b != NULL, "memory");
    check(holostep_plan_json(json_request, a, na + 1, &na), "holostep_plan_json");
    check(holostep_plan_to_json(plan, b, nb + 1, &nb), "holostep_plan_to_json");
    require(na == nb && strcmp(a, b) == 0, "holostep_plan_json is the plan's JSON");
    require(a[na - 1] == '\n', "the JSON ends with its newline");
    free(a);
    free(b);
    printf("check: holostep_plan_json\n");
  }

  /* Bad input is a status and a message, not a crash. */
  require(holostep_agent_evaluate(agent, NAN, NULL, models, (size_t)info.joint_count) ==
              HOLOSTEP_ERROR_NON_FINITE,
          "a NaN time is refused");
  require(strstr(holostep_last_error(), "t_s") != NULL, "the message names the argument");

  check(holostep_agent_destroy(agent), "holostep_agent_destroy");
  check(holostep_plan_destroy(plan), "holostep_plan_destroy");
  check(holostep_character_destroy(character), "holostep_character_destroy");
  check(holostep_model_destroy(model), "holostep_model_destroy");
  require(holostep_agent_evaluate(agent, 0.0f, NULL, models, 1) == HOLOSTEP_ERROR_INVALID_HANDLE,
          "a destroyed agent is refused");
  free(models);
  check(holostep_live_handle_count(&live), "holostep_live_handle_count");
  require(live == live_at_start, "every handle is destroyed");
  printf("check: all handles destroyed\n");
  return 0;
}
