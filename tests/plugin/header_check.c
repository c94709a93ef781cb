/* <holostep/holostep.h> is plain C: this file compiles as C99 and, included by
 * header_check_cxx.cpp, as C++, both with -Wall -Wextra -Werror -pedantic. Run, it checks that
 * the library it is linked with speaks the header's ABI and that the struct layouts are the ones
 * docs/c-api.md gives (P/Invoke and ctypes declarations repeat them). */
#include <holostep/holostep.h>
#include <stddef.h>
#include <stdio.h>

#define LAYOUT(expr)                                       \
  do {                                                     \
    if (!(expr)) {                                         \
      fprintf(stderr, "layout check failed: %s\n", #expr); \
      return 1;                                            \
    }                                                      \
  } while (0)

int main(void) {
  uint32_t abi = 0, major = 0, minor = 0, patch = 0;
  holostep_plan_request request;
  holostep_model* model = NULL;
  size_t live = 0;
  if (holostep_version(&abi, &major, &minor, &patch) != HOLOSTEP_OK) return 1;
  if (abi != HOLOSTEP_ABI_VERSION) {
    fprintf(stderr, "library ABI %u, header ABI %d\n", abi, HOLOSTEP_ABI_VERSION);
    return 1;
  }
  LAYOUT(sizeof(holostep_ground_pose) == 12);
  LAYOUT(sizeof(holostep_rest_pose) == 36);
  LAYOUT(sizeof(holostep_plan_request) == 96);
  LAYOUT(offsetof(holostep_plan_request, seed) == 32);
  LAYOUT(offsetof(holostep_plan_request, goal) == 48);
  LAYOUT(offsetof(holostep_plan_request, start) == 60);
  LAYOUT(sizeof(holostep_plan_info) == 216);
  LAYOUT(offsetof(holostep_plan_info, p_step_count) == 44);
  LAYOUT(offsetof(holostep_plan_info, duration_s) == 124);
  LAYOUT(offsetof(holostep_plan_info, seed) == 136);
  LAYOUT(offsetof(holostep_plan_info, start) == 144);
  LAYOUT(sizeof(holostep_footprint) == 32);
  LAYOUT(sizeof(holostep_joint_transform) == 40);
  LAYOUT(offsetof(holostep_joint_transform, rotation) == 12);
  LAYOUT(sizeof(holostep_character_info) == 56);
  LAYOUT(offsetof(holostep_character_info, legs) == 16);
  LAYOUT(sizeof(holostep_motion_settings) == 52);
  LAYOUT(sizeof(holostep_foot_state) == 32);
  LAYOUT(sizeof(holostep_agent_state) == 100);
  LAYOUT(offsetof(holostep_agent_state, feet) == 36);
  LAYOUT(sizeof(holostep_obstacle) == 84);
  LAYOUT(offsetof(holostep_obstacle, radius_m) == 16);
  LAYOUT(offsetof(holostep_obstacle, vertices_m) == 20);
  LAYOUT(offsetof(holostep_character_options, skin) == sizeof(void*));
  LAYOUT(offsetof(holostep_plan_override, limit) ==
         sizeof(void*) * ((12 + sizeof(void*) - 1) / sizeof(void*)));

  if (holostep_plan_request_init(&request) != HOLOSTEP_OK) return 1;
  LAYOUT(request.size == sizeof request);
  if (holostep_model_load_default(&model) != HOLOSTEP_OK) return 1;
  if (holostep_live_handle_count(&live) != HOLOSTEP_OK || live != 1) return 1;
  if (holostep_model_destroy(model) != HOLOSTEP_OK) return 1;
  if (holostep_model_destroy(model) != HOLOSTEP_ERROR_INVALID_HANDLE) return 1;
  printf("holostep.h: ABI %u, library %u.%u.%u, layouts as documented\n", abi, major, minor, patch);
  return 0;
}
