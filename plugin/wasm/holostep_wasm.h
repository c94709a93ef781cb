// The WebAssembly module's C face (plugin/wasm, docs/viewer.md "The module"): what the web
// preview calls through emscripten's cwrap. One module instance holds one model (the built-in
// default until another is given), one character and one plan being shown; the page has one of
// each. Strings are NUL-terminated UTF-8; a returned pointer stays valid until the next call of
// the same family. Plain C++ underneath, so it also builds natively (tests/wasm).
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

// The plan (holostep.plan/1 text, as `holostep plan --request` prints it) of a plan request
// (docs/formats.md "Plan request JSON"), or NULL: then holostep_wasm_error() says why.
const char* holostep_wasm_plan(const char* request_json);
// Why the last call that failed failed ("" after a success).
const char* holostep_wasm_error(void);
// Replaces the model the plans use with a holostep.model/1 text. 1 done, 0 refused (error set).
int holostep_wasm_set_model(const char* model_json);

// The character the poses are for (holostep.skeleton/1, plugin/wasm/skeleton_json.h). 1 done,
// 0 refused (error set; the previous character and plan stay).
int holostep_wasm_set_character(const char* skeleton_json);
int holostep_wasm_joint_count(void);
// Starts showing a plan (holostep.plan/1 text) on the character, at time 0. 1 done, 0 refused.
int holostep_wasm_start_plan(const char* plan_json);
float holostep_wasm_duration(void);
// Poses the character at plan time t (clamped to the plan) and returns its joint locals, joint
// after joint in the character's order: translation x y z, rotation x y z w, scale x y z (10
// floats each, glTF node TRS). NULL without a character and a plan. No allocation.
const float* holostep_wasm_pose(float t);
// The model-space (glTF scene world, metres) transforms of the last pose: rotation x y z w,
// translation x y z, scale (8 floats per joint).
const float* holostep_wasm_models(void);

#ifdef __cplusplus
}
#endif
