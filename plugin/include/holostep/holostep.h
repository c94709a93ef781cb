/* HoloStep C ABI (docs/c-api.md): stepping models, characters, footprint plans and the agents
 * that animate them, behind opaque handles, for engines and scripting languages (Unity P/Invoke,
 * Unreal modules, Godot GDExtension, Python ctypes).
 *
 * Rules every function follows:
 * - It returns a status (HOLOSTEP_OK = 0, else a HOLOSTEP_ERROR_* or HOLOSTEP_PLAN_* code) and
 *   writes its results through pointers the caller owns. holostep_last_error() then holds the
 *   message of this thread's last call ("" after a success).
 * - No C++ exception ever leaves it; it never aborts on bad input. A NULL pointer, a struct whose
 *   `size` field is not one this library knows, a NaN or infinite number, a handle that was
 *   destroyed, or a handle of another kind or not made by this library, each gives its status.
 * - Handles are opaque values issued by the library and never reused: a destroyed handle stays
 *   detectably destroyed. Objects are immutable once made, so one handle may be used from any
 *   number of threads at once; destroying it while another thread uses it is safe too (that call
 *   finishes on the object, which is freed after it).
 * - Frames and units (docs/c-api.md, "Frames"): the plan ground frame is metres with x to the
 *   character's right, y forward, headings in radians counter-clockwise from +y seen from above.
 *   Poses are in the character's model space: the glTF scene's world in metres, +Y up, +Z the
 *   character's rest facing, so a ground point (x, y) is (-x, 0, y).
 *
 * Pure C99; compiles as C++ too. */
#ifndef HOLOSTEP_HOLOSTEP_H_
#define HOLOSTEP_HOLOSTEP_H_

#include <stddef.h>
#include <stdint.h>

#include "holostep/holostep_version.h"

#if defined(_WIN32)
#if defined(HOLOSTEP_BUILDING_LIBRARY)
#define HOLOSTEP_API __declspec(dllexport)
#else
#define HOLOSTEP_API __declspec(dllimport)
#endif
#elif defined(__GNUC__)
#define HOLOSTEP_API __attribute__((visibility("default")))
#else
#define HOLOSTEP_API
#endif

#if defined(__cplusplus)
#define HOLOSTEP_NOEXCEPT noexcept
extern "C" {
#else
#define HOLOSTEP_NOEXCEPT
#endif

/* ---- status ------------------------------------------------------------------------------- */

enum {
  HOLOSTEP_OK = 0,
  HOLOSTEP_ERROR_NULL_POINTER = 1,     /* a required pointer is NULL */
  HOLOSTEP_ERROR_INVALID_HANDLE = 2,   /* destroyed, of another kind, or not from this library */
  HOLOSTEP_ERROR_BAD_SIZE = 3,         /* a struct's `size` field is not a known version */
  HOLOSTEP_ERROR_NON_FINITE = 4,       /* a NaN or infinite number */
  HOLOSTEP_ERROR_INVALID_ARGUMENT = 5, /* a value out of its range (enum, index, count) */
  HOLOSTEP_ERROR_BUFFER_TOO_SMALL = 6, /* the caller's array or string is too small */
  HOLOSTEP_ERROR_IO = 7,               /* a file cannot be opened or read */
  HOLOSTEP_ERROR_BAD_DATA = 8,         /* a file or buffer that is not valid content */
  HOLOSTEP_ERROR_NOT_FOUND = 9,        /* no such name (joint, subject) */
  HOLOSTEP_ERROR_CANNOT_ANIMATE = 10,  /* the plan cannot drive this character */
  HOLOSTEP_ERROR_OUT_OF_MEMORY = 11,
  HOLOSTEP_ERROR_INTERNAL = 12, /* a bug: please report the message */

  /* The planner refused the request: 100 + the planner's status (runtime/planner/plan_status.h).
   * The message names the request field at fault. */
  HOLOSTEP_PLAN_NON_FINITE_INPUT = 102,
  HOLOSTEP_PLAN_BODY_HEIGHT_NOT_POSITIVE = 103,
  HOLOSTEP_PLAN_BODY_HEIGHT_IMPLAUSIBLE = 104,
  HOLOSTEP_PLAN_COORDINATE_OUT_OF_RANGE = 105,
  HOLOSTEP_PLAN_FEET_CROSSED = 106,
  HOLOSTEP_PLAN_FEET_OVERLAPPING = 107,
  HOLOSTEP_PLAN_START_OUTSIDE_LIMITS = 108,
  HOLOSTEP_PLAN_GOAL_TOO_FAR = 109, /* farther than a repositioning: use locomotion */
  HOLOSTEP_PLAN_BAD_OPTION = 110,
  HOLOSTEP_PLAN_BAD_LIMITS = 111,
  HOLOSTEP_PLAN_NO_FEASIBLE_PLAN = 112,
  HOLOSTEP_PLAN_NO_CLEAR_PLAN = 113,     /* no plan tried keeps clear of the obstacles */
  HOLOSTEP_PLAN_BAD_OBSTACLE = 114,      /* an obstacle that is not valid (the message names it) */
  HOLOSTEP_PLAN_START_IN_OBSTACLE = 115, /* the start pelvis or a foot stands in an obstacle */
  /* The request JSON of holostep_plan_json() does not parse or has a bad field. */
  HOLOSTEP_PLAN_BAD_REQUEST_JSON = 120
};

/* The message of this thread's last call: "" after a success, else what went wrong and where
 * ("holostep_agent_evaluate: t_s: not a finite number (nan)"). Valid until this thread's next
 * call into the library. Never NULL. Thread safety: per thread. */
HOLOSTEP_API const char* holostep_last_error(void) HOLOSTEP_NOEXCEPT;

/* A stable identifier of a status ("ok", "null_pointer", "goal_too_far", ...; "unknown" for any
 * other value). The string is static. Thread safety: any thread. */
HOLOSTEP_API const char* holostep_status_name(int status) HOLOSTEP_NOEXCEPT;

/* ---- version ------------------------------------------------------------------------------ */

/* The ABI version this library implements (compare with HOLOSTEP_ABI_VERSION of the header the
 * caller was compiled with) and the library's release version. Thread safety: any thread. */
HOLOSTEP_API int holostep_version(uint32_t* abi_version, uint32_t* major, uint32_t* minor,
                                  uint32_t* patch) HOLOSTEP_NOEXCEPT;

/* Handles alive now, of every kind (for leak checks: a program that destroys what it makes
 * returns to its starting count). Thread safety: any thread. */
HOLOSTEP_API int holostep_live_handle_count(size_t* count) HOLOSTEP_NOEXCEPT;

/* ---- vocabulary --------------------------------------------------------------------------- */

enum { HOLOSTEP_FOOT_LEFT = 0, HOLOSTEP_FOOT_RIGHT = 1 };
enum {
  HOLOSTEP_STRATEGY_LINE_OF_SIGHT = 0,
  HOLOSTEP_STRATEGY_SHORTEST_PATH = 1,
  HOLOSTEP_STRATEGY_OTHER = 2
};
enum {
  HOLOSTEP_STEP_FORWARD = 0,
  HOLOSTEP_STEP_SIDE = 1,
  HOLOSTEP_STEP_BACK = 2,
  HOLOSTEP_STEP_PIVOT = 3
};
enum { HOLOSTEP_PIVOT_NONE = 0, HOLOSTEP_PIVOT_HEEL = 1, HOLOSTEP_PIVOT_TOE = 2 };
enum {
  HOLOSTEP_PLACEMENT_NONE = 0,
  HOLOSTEP_PLACEMENT_EXEMPLAR = 1,
  HOLOSTEP_PLACEMENT_RULE = 2,
  HOLOSTEP_PLACEMENT_AGGREGATE = 3
};
enum {
  HOLOSTEP_OVERRIDE_STEP_COUNT_RAISED = 0,
  HOLOSTEP_OVERRIDE_STARTING_FOOT_CHANGED = 1,
  HOLOSTEP_OVERRIDE_STRATEGY_CHANGED = 2,
  /* footprints moved to keep clear of an obstacle: `used` = the largest move in millimetres */
  HOLOSTEP_OVERRIDE_OBSTACLE_DETOUR = 3
};
enum { HOLOSTEP_OBSTACLE_CIRCLE = 0, HOLOSTEP_OBSTACLE_POLYGON = 1 };

/* Request options. */
enum {
  HOLOSTEP_FOOT_OPTION_AUTO = 0,
  HOLOSTEP_FOOT_OPTION_LEFT = 1,
  HOLOSTEP_FOOT_OPTION_RIGHT = 2
};
enum {
  HOLOSTEP_STRATEGY_OPTION_AUTO = 0,
  HOLOSTEP_STRATEGY_OPTION_LINE_OF_SIGHT = 1,
  HOLOSTEP_STRATEGY_OPTION_SHORTEST_PATH = 2
};
/* AUTO: the model's captured exemplars where one is near the request, the rules elsewhere. */
enum { HOLOSTEP_PLACEMENT_OPTION_AUTO = 0, HOLOSTEP_PLACEMENT_OPTION_RULE = 1 };
enum { HOLOSTEP_GOAL_IN_START_PELVIS_FRAME = 0, HOLOSTEP_GOAL_IN_WORLD_FRAME = 1 };

#define HOLOSTEP_AUTO_STEP_COUNT (-1)
#define HOLOSTEP_POPULATION (-1)
#define HOLOSTEP_MAX_FOOTPRINTS 16
#define HOLOSTEP_MAX_OVERRIDES 4
#define HOLOSTEP_STRATEGY_COUNT 3
#define HOLOSTEP_MAX_OBSTACLES 16
#define HOLOSTEP_MAX_POLYGON_VERTICES 8

/* ---- plain structs ------------------------------------------------------------------------ */
/* Layouts are fixed (no implicit padding; offsets in docs/c-api.md). A struct with a `size` field
 * is versioned: set `size = sizeof(the struct)` (the *_init functions do) and a newer library
 * still reads and writes exactly the fields of that size. */

/* A pose on the ground plane (plan ground frame). */
typedef struct holostep_ground_pose {
  float x_m;
  float y_m;
  float heading_rad;
} holostep_ground_pose;

/* The pelvis and both feet at rest. A foot's pose is its reference point: the ground projection of
 * the midpoint between ankle and ball, heading the yaw of ankle -> ball. */
typedef struct holostep_rest_pose {
  holostep_ground_pose pelvis;
  holostep_ground_pose left;
  holostep_ground_pose right;
} holostep_rest_pose;

/* What a plan is asked for (the options of `holostep plan`). 96 bytes. */
typedef struct holostep_plan_request {
  uint32_t size;         /* sizeof(holostep_plan_request) */
  int32_t starting_foot; /* HOLOSTEP_FOOT_OPTION_* */
  int32_t step_count;    /* foot moves: HOLOSTEP_AUTO_STEP_COUNT or 0..HOLOSTEP_MAX_FOOTPRINTS */
  int32_t strategy;      /* HOLOSTEP_STRATEGY_OPTION_* */
  int32_t placement;     /* HOLOSTEP_PLACEMENT_OPTION_* */
  int32_t subject;       /* HOLOSTEP_POPULATION or a subject index of the model */
  int32_t goal_frame;    /* HOLOSTEP_GOAL_IN_* */
  int32_t has_start;     /* 0: pelvis at the origin facing +y, feet side by side at the model's
                          * median rest gap (the prior's 0.136 body heights without a model);
                          * 1: `start` */
  uint64_t seed;         /* of the variability draws */
  float variability;     /* 0: the most likely choices; 1: drawn from the model (0..1) */
  float body_height_m;   /* the character's standing height */
  holostep_ground_pose goal; /* the pelvis at the end, in `goal_frame` */
  holostep_rest_pose start;  /* world frame; read when has_start */
} holostep_plan_request;

/* An obstacle on the ground, in the frame of the request's `start` (the plan ground frame).
 * A circle (radius_m >= 0; 0: a thin pole) or a simple polygon of vertex_count vertices in
 * either winding, with some area; the members the shape does not use are not read. 84 bytes. */
typedef struct holostep_obstacle {
  int32_t shape;        /* HOLOSTEP_OBSTACLE_* */
  int32_t vertex_count; /* polygon: 3 .. HOLOSTEP_MAX_POLYGON_VERTICES */
  float x_m;            /* circle: centre */
  float y_m;
  float radius_m;
  float vertices_m[HOLOSTEP_MAX_POLYGON_VERTICES][2]; /* polygon: [i][0] = x_m, [i][1] = y_m */
} holostep_obstacle;

/* A plan's choices and the model's probabilities behind them. 216 bytes. */
typedef struct holostep_plan_info {
  uint32_t size;                  /* sizeof(holostep_plan_info) */
  int32_t starting_foot;          /* HOLOSTEP_FOOT_* */
  int32_t step_count;             /* foot moves (= footprint_count) */
  int32_t strategy;               /* HOLOSTEP_STRATEGY_* */
  int32_t strategy_from_exemplar; /* 1: OTHER because the plan follows such an exemplar */
  int32_t extrapolated;           /* 1: the goal lies outside the data the model was fitted on */
  int32_t model_used;             /* 0: planned with the rules alone (probabilities are 0/1) */
  int32_t placement;              /* HOLOSTEP_PLACEMENT_* */
  int32_t footprint_count;
  int32_t override_count; /* choices the planner changed (holostep_plan_overrides) */
  float p_left;           /* P(starting foot = left) */
  float p_step_count[HOLOSTEP_MAX_FOOTPRINTS + 1]; /* index = count */
  float p_strategy[HOLOSTEP_STRATEGY_COUNT];       /* index = HOLOSTEP_STRATEGY_* */
  float duration_s;                                /* last landing plus the settling time */
  float body_height_m;
  float variability;
  uint64_t seed;
  holostep_rest_pose start;
  holostep_rest_pose final_pose;
} holostep_plan_info;

/* One foot move: the foot lifts at lift_s and lands at `pose` at land_s. 32 bytes. */
typedef struct holostep_footprint {
  int32_t foot;  /* HOLOSTEP_FOOT_* */
  int32_t kind;  /* HOLOSTEP_STEP_* */
  int32_t pivot; /* HOLOSTEP_PIVOT_*: turned on the ground about the heel or the toe */
  holostep_ground_pose pose;
  float lift_s;
  float land_s;
} holostep_footprint;

/* A choice or limit the planner had to change. */
typedef struct holostep_plan_override {
  int32_t what;      /* HOLOSTEP_OVERRIDE_* */
  int32_t requested; /* a count, or a HOLOSTEP_FOOT_* / HOLOSTEP_STRATEGY_* value */
  int32_t used;
  const char* limit; /* static string naming the limit, e.g. "max_step_length_bh" */
} holostep_plan_override;

/* A joint's transform relative to its parent joint (glTF node TRS). 40 bytes. */
typedef struct holostep_joint_transform {
  float translation[3];
  float rotation[4]; /* unit quaternion x, y, z, w (glTF order) */
  float scale[3];
} holostep_joint_transform;
/* Model-space transforms are written as 4x4 matrices of 16 floats, column-major (glTF, OpenGL):
 * m[12], m[13], m[14] is the joint's position; p_model = M * (p_joint, 1). */
#define HOLOSTEP_MATRIX_FLOATS 16

/* Loading options of a glTF character. */
typedef struct holostep_character_options {
  uint32_t size;            /* sizeof(holostep_character_options) */
  float metres_per_unit;    /* 0: guessed from the rest height (m, cm or mm); else as given */
  const char* skin;         /* NULL or "": the skin with legs; else a skin index or name */
  const char* rig_map_json; /* NULL: legs found by joint names; else holostep.rig-map/1 JSON */
  const char* layer_clip;   /* NULL: none; else the file's animation to layer on the upper body */
  const char* base_dir;     /* memory loads: where a .gltf's external files are; NULL: none */
} holostep_character_options;

/* What the motion knows about a character. Joint indices follow the file (skin.joints). */
typedef struct holostep_character_info {
  uint32_t size; /* sizeof(holostep_character_info) */
  int32_t joint_count;
  int32_t pelvis;
  int32_t root_motion;   /* joint carrying the ground trajectory, or -1 */
  int32_t legs[2][4];    /* [HOLOSTEP_FOOT_*][hip, knee, ankle, toe]; toe may be -1 */
  float rest_height_m;   /* standing height above the ground */
  float ground_height_m; /* model-space height of the ground under the rest pose */
} holostep_character_info;

/* The motion's tunables (runtime/motion/motion_settings.h; docs/motion.md). Lengths in body
 * heights (_bh) scale with the character. holostep_motion_settings_init() gives the defaults. */
typedef struct holostep_motion_settings {
  uint32_t size; /* sizeof(holostep_motion_settings) */
  float swing_height_bh;
  float pivot_pitch_deg;
  float weight_shift_s;
  float sway_fraction;
  float sway_max_bh;
  float bob_height_bh;
  float stepping_crouch_bh;
  float stance_reach_fraction;
  float reach_blend_bh;
  float min_pelvis_height_fraction;
  float soften_start_fraction;
  float max_reach_fraction;
} holostep_motion_settings;

typedef struct holostep_foot_state {
  int32_t in_stance;         /* 1: pinned at a planned pose */
  int32_t moves_done;        /* footprints of this foot that have landed */
  holostep_ground_pose pose; /* the foot's reference point (plan ground frame) */
  float ankle_m[3];          /* the ankle joint's position, model space */
} holostep_foot_state;

/* Where an agent is in its plan at a time. */
typedef struct holostep_agent_state {
  uint32_t size;              /* sizeof(holostep_agent_state) */
  int32_t footprints_landed;  /* footprints with land_s <= t */
  int32_t swinging_footprint; /* index of the footprint in the air at t, or -1 */
  int32_t finished;           /* 1: t >= duration_s (at rest at the goal) */
  float time_s;               /* t clamped to [0, duration_s] */
  float duration_s;
  holostep_ground_pose pelvis; /* the plan's pelvis ground trajectory at t */
  holostep_foot_state feet[2]; /* [HOLOSTEP_FOOT_*] */
} holostep_agent_state;

/* ---- handles ------------------------------------------------------------------------------ */

typedef struct holostep_model holostep_model;         /* a stepping model (holostep.model/1) */
typedef struct holostep_character holostep_character; /* a rigged character */
typedef struct holostep_plan holostep_plan;           /* a footprint plan (holostep.plan/1) */
typedef struct holostep_agent holostep_agent;         /* a character following a plan */

/* Fill a struct with the defaults and its size. Thread safety: any thread. */
HOLOSTEP_API int holostep_plan_request_init(holostep_plan_request* request) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_character_options_init(holostep_character_options* options)
    HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_motion_settings_init(holostep_motion_settings* settings)
    HOLOSTEP_NOEXCEPT;

/* ---- stepping model ----------------------------------------------------------------------- */
/* Loading reads and checks the whole model (docs/model-format.md); errors name the file, the JSON
 * field and the reason. Thread safety: any thread; a model is read-only once loaded. */

HOLOSTEP_API int holostep_model_load_file(const char* path, holostep_model** out) HOLOSTEP_NOEXCEPT;
/* `name` (may be NULL) stands for the buffer in messages. The bytes are copied. */
HOLOSTEP_API int holostep_model_load_memory(const void* data, size_t size, const char* name,
                                            holostep_model** out) HOLOSTEP_NOEXCEPT;
/* The model built into the library (the one `holostep plan` uses by default). */
HOLOSTEP_API int holostep_model_load_default(holostep_model** out) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_model_subject_count(const holostep_model* model,
                                              int32_t* count) HOLOSTEP_NOEXCEPT;
/* The index of subject `id`, or HOLOSTEP_ERROR_NOT_FOUND. */
HOLOSTEP_API int holostep_model_find_subject(const holostep_model* model, const char* id,
                                             int32_t* index) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_model_destroy(holostep_model* model) HOLOSTEP_NOEXCEPT;

/* ---- character ---------------------------------------------------------------------------- */
/* A skinned glTF 2.0 (.gltf or .glb) character: its skin's joints in file order, the pelvis and
 * both legs found by names or by a rig map. `options` may be NULL (the defaults). Thread safety:
 * any thread; a character is read-only once loaded. */

HOLOSTEP_API int holostep_character_load_file(const char* path,
                                              const holostep_character_options* options,
                                              holostep_character** out) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_character_load_memory(const void* data, size_t size, const char* name,
                                                const holostep_character_options* options,
                                                holostep_character** out) HOLOSTEP_NOEXCEPT;
/* HoloStep's own 23-joint, 1.75 m mannequin (joint names after Unreal's: pelvis, thigh_l, ...). */
HOLOSTEP_API int holostep_character_load_mannequin(holostep_character** out) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_character_info_get(const holostep_character* character,
                                             holostep_character_info* out) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_character_joint_count(const holostep_character* character,
                                                int32_t* count) HOLOSTEP_NOEXCEPT;
/* Joint `index`'s name into `out` (UTF-8). *written = its length without the NUL; the NUL follows
 * when out_size > length; HOLOSTEP_ERROR_BUFFER_TOO_SMALL when out_size < length (out may then be
 * NULL with out_size 0, to ask for the length). */
HOLOSTEP_API int holostep_character_joint_name(const holostep_character* character, int32_t index,
                                               char* out, size_t out_size,
                                               size_t* written) HOLOSTEP_NOEXCEPT;
/* The index of the joint named exactly `name`, or HOLOSTEP_ERROR_NOT_FOUND. */
HOLOSTEP_API int holostep_character_find_joint(const holostep_character* character,
                                               const char* name, int32_t* index) HOLOSTEP_NOEXCEPT;
/* Each joint's parent index (-1 for a root) into out[0 .. joint_count). *written = joint_count;
 * HOLOSTEP_ERROR_BUFFER_TOO_SMALL (nothing written) when capacity < joint_count. */
HOLOSTEP_API int holostep_character_parents(const holostep_character* character, int32_t* out,
                                            size_t capacity, size_t* written) HOLOSTEP_NOEXCEPT;
/* The rest pose, as holostep_agent_evaluate writes a pose (either array may be NULL, not both). */
HOLOSTEP_API int holostep_character_rest_pose(const holostep_character* character,
                                              holostep_joint_transform* locals, float* models,
                                              size_t joint_capacity) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_character_destroy(holostep_character* character) HOLOSTEP_NOEXCEPT;

/* ---- plan --------------------------------------------------------------------------------- */
/* Planning allocates nothing in the planner and is deterministic for a request and seed. `model`
 * may be NULL: the rules alone choose and place (what `holostep plan --no-model` does). A refused
 * request gives a HOLOSTEP_PLAN_* status, the message naming the field. Thread safety: any
 * thread; a plan is read-only once made. */

HOLOSTEP_API int holostep_plan_create(const holostep_model* model,
                                      const holostep_plan_request* request,
                                      holostep_plan** out) HOLOSTEP_NOEXCEPT;
/* The same among obstacles (docs/planner.md, "Obstacles"): every footprint keeps 0.075 body
 * heights (at least half a foot length) from each, every swing path 0.03, the pelvis path 0.10
 * (an obstacle the start stands nearer keeps the start's distance). The starting foot, strategy
 * and step count are the nearest to the model's choice that keep clear, the footprints moved
 * round an obstacle if need be (HOLOSTEP_OVERRIDE_OBSTACLE_DETOUR); none:
 * HOLOSTEP_PLAN_NO_CLEAR_PLAN, the message naming the obstacle ("obstacles[2].pelvis").
 * `obstacles` may be NULL when obstacle_count is 0; at most HOLOSTEP_MAX_OBSTACLES. */
HOLOSTEP_API int holostep_plan_create_among_obstacles(const holostep_model* model,
                                                      const holostep_plan_request* request,
                                                      const holostep_obstacle* obstacles,
                                                      size_t obstacle_count,
                                                      holostep_plan** out) HOLOSTEP_NOEXCEPT;
/* A holostep.plan/1 JSON document (what `holostep plan` writes) as a plan. */
HOLOSTEP_API int holostep_plan_from_json(const char* plan_json,
                                         holostep_plan** out) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_plan_info_get(const holostep_plan* plan,
                                        holostep_plan_info* out) HOLOSTEP_NOEXCEPT;
/* The footprints in order into out[0 .. footprint_count). *written = footprint_count;
 * HOLOSTEP_ERROR_BUFFER_TOO_SMALL (nothing written) when capacity < footprint_count. */
HOLOSTEP_API int holostep_plan_footprints(const holostep_plan* plan, holostep_footprint* out,
                                          size_t capacity, size_t* written) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_plan_overrides(const holostep_plan* plan, holostep_plan_override* out,
                                         size_t capacity, size_t* written) HOLOSTEP_NOEXCEPT;
/* The plan's pelvis ground trajectory at t_s (held before the start and after the end). */
HOLOSTEP_API int holostep_plan_pelvis_at(const holostep_plan* plan, float t_s,
                                         holostep_ground_pose* out) HOLOSTEP_NOEXCEPT;
/* The plan as holostep.plan/1 JSON (one line and a final newline). *written, the NUL and the
 * too-small case as in holostep_plan_json. */
HOLOSTEP_API int holostep_plan_to_json(const holostep_plan* plan, char* out, size_t out_size,
                                       size_t* written) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_plan_destroy(holostep_plan* plan) HOLOSTEP_NOEXCEPT;

/* ---- plan JSON, for scripting languages --------------------------------------------------- */

/* The holostep.plan/1 JSON that `holostep plan` prints for the same request, byte for byte with
 * its final newline, planned with the built-in model. `request_json` is a JSON object (docs/
 * c-api.md): {"to": [dx_m, dy_m, gamma_deg]} or {"to_world": [x_m, y_m, heading_deg]}, and
 * optionally "from": {"pelvis": [x_m, y_m, heading_deg], "left": [...], "right": [...]},
 * "body_height_m", "foot" ("auto" | "left" | "right"), "steps" ("auto" | 0..16), "strategy"
 * ("auto" | "line_of_sight" | "shortest_path"), "placement" ("auto" | "rule"), "subject", "seed",
 * "variability" (0..1). *written = the answer's length without a NUL; the NUL follows when
 * out_size > *written. Returns 0, or non-zero when the request is bad (a HOLOSTEP_PLAN_* status)
 * or out is too small (HOLOSTEP_ERROR_BUFFER_TOO_SMALL, *written = the length needed; out may be
 * NULL with out_size 0 to ask). On failure nothing is written but out[0] = NUL when out_size > 0.
 * Thread safety: any thread. */
HOLOSTEP_API int holostep_plan_json(const char* request_json, char* out, size_t out_size,
                                    size_t* written) HOLOSTEP_NOEXCEPT;
/* The same with a given model; NULL plans with the rules alone (`holostep plan --no-model`). */
HOLOSTEP_API int holostep_model_plan_json(const holostep_model* model, const char* request_json,
                                          char* out, size_t out_size,
                                          size_t* written) HOLOSTEP_NOEXCEPT;

/* ---- agent -------------------------------------------------------------------------------- */
/* An agent is a character following a plan (the plan is copied: the plan handle may be destroyed
 * afterwards; the character stays alive as long as its agents). `settings` may be NULL (the
 * defaults). Evaluation takes the time as an argument and changes nothing: any number of
 * threads may evaluate one agent at once. */

HOLOSTEP_API int holostep_agent_create(const holostep_character* character,
                                       const holostep_plan* plan,
                                       const holostep_motion_settings* settings,
                                       holostep_agent** out) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_agent_duration(const holostep_agent* agent,
                                         float* duration_s) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_agent_joint_count(const holostep_agent* agent,
                                            int32_t* count) HOLOSTEP_NOEXCEPT;
/* The pose at plan time t_s (clamped to [0, duration]) in the character's joint order: local TRS
 * into `locals` and/or model matrices (HOLOSTEP_MATRIX_FLOATS floats per joint) into `models`;
 * either may be NULL, not both. joint_capacity = transforms each array holds (>= joint count).
 * No allocation after a thread's first call. */
HOLOSTEP_API int holostep_agent_evaluate(const holostep_agent* agent, float t_s,
                                         holostep_joint_transform* locals, float* models,
                                         size_t joint_capacity) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_agent_state_get(const holostep_agent* agent, float t_s,
                                          holostep_agent_state* out) HOLOSTEP_NOEXCEPT;
/* The agent's plan's footprints, as holostep_plan_footprints. */
HOLOSTEP_API int holostep_agent_footprints(const holostep_agent* agent, holostep_footprint* out,
                                           size_t capacity, size_t* written) HOLOSTEP_NOEXCEPT;
HOLOSTEP_API int holostep_agent_destroy(holostep_agent* agent) HOLOSTEP_NOEXCEPT;

/* Re-targeting and chaining (docs/c-api.md, docs/planner.md "Re-targeting and chaining"): a new
 * agent following `agent`'s plan up to the switch and then a new part to `goal` (the pelvis at
 * the end, in the plan's ground frame). The switch is at now_s, or, when a foot is in the air at
 * now_s, when it lands at its planned footprint (or a later touch-down of the plan when that
 * stance cannot start a plan); the new part starts from that support state with the pelvis's
 * velocity. The new agent has the same character and settings and the same clock: evaluate it
 * at the times the old one would have been (up to the switch they give the same pose). `request`
 * gives the options, body height and subject (its start, goal and goal_frame are ignored); NULL:
 * the defaults at the plan's body height. `model` may be NULL (the rules alone). A goal the
 * planner refuses gives its HOLOSTEP_PLAN_* status, the message naming the field;
 * HOLOSTEP_PLAN_NO_FEASIBLE_PLAN naming "goal_queue" when the chain would exceed a plan's
 * HOLOSTEP_MAX_FOOTPRINTS moves. `agent` is unchanged (destroy it when done). Thread safety: any
 * thread. */
HOLOSTEP_API int holostep_agent_retarget(const holostep_agent* agent, const holostep_model* model,
                                         const holostep_plan_request* request,
                                         holostep_ground_pose goal, float now_s,
                                         holostep_agent** out) HOLOSTEP_NOEXCEPT;
/* The same for the next goal of a queue: its part starts at the plan's last touch-down (no
 * settling, no rest in between). */
HOLOSTEP_API int holostep_agent_queue_goal(const holostep_agent* agent, const holostep_model* model,
                                           const holostep_plan_request* request,
                                           holostep_ground_pose goal,
                                           holostep_agent** out) HOLOSTEP_NOEXCEPT;
/* The plan an agent follows (a copy: its JSON has the "segments" of a chained plan). */
HOLOSTEP_API int holostep_agent_plan(const holostep_agent* agent,
                                     holostep_plan** out) HOLOSTEP_NOEXCEPT;

/* Many agents of one character at once: agent i at times_s[i] writes joints
 * [i * joint_count, (i + 1) * joint_count) of `locals` and/or `models` (either may be NULL, not
 * both; joint_capacity = transforms each array holds, >= agent_count * joint_count).
 * thread_count: 1 evaluates on the calling thread, N > 1 on N threads started for the call (at
 * most one per agent), 0 one per hardware thread. Every agent is checked before any pose is
 * written. Thread safety: any thread; concurrent calls must write disjoint arrays. */
HOLOSTEP_API int holostep_agents_evaluate(const holostep_agent* const* agents, size_t agent_count,
                                          const float* times_s, holostep_joint_transform* locals,
                                          float* models, size_t joint_capacity,
                                          int32_t thread_count) HOLOSTEP_NOEXCEPT;

#if defined(__cplusplus)
} /* extern "C" */
#endif

#endif /* HOLOSTEP_HOLOSTEP_H_ */
