// The P/Invoke declarations of <holostep/holostep.h>, one per C function, in the header's order
// (docs/c-api.md). HoloStep.cs wraps them; they are public so that a caller may reach the C ABI
// directly, with its rules: every function returns a status, Library.LastError() holds the
// message of this thread's last call.
//
// Type mapping (all blittable, so the marshaller copies nothing: arrays and `ref` arguments are
// pinned for the call and passed as pointers):
//   size_t -> UIntPtr, int32_t -> int, uint32_t -> uint, a handle -> IntPtr (the library's opaque
//   value, never an address), const char* -> byte[] (UTF-8 with its NUL, null for NULL),
//   char* / T* outputs -> `ref byte` / `ref T` on an array's or span's first element (a null
//   reference, MemoryMarshal.GetReference of an empty span, passes NULL).
// A struct pointer that may be NULL (options, settings) has two declarations: `ref T` and
// `IntPtr` (pass IntPtr.Zero).
using System;
using System.Runtime.InteropServices;

namespace HoloStep {

public static class NativeMethods {
  // "holostep" is libholostep.so on Linux (holostep.dll, libholostep.dylib elsewhere). Unity finds
  // it in Assets/Plugins; Mono through a <dllmap> in the assembly's .config or LD_LIBRARY_PATH.
  public const string Library = "holostep";

  // ---- status and version ----
  [DllImport(Library)]
  public static extern IntPtr holostep_last_error();
  [DllImport(Library)]
  public static extern IntPtr holostep_status_name(int status);
  [DllImport(Library)]
  public static extern int holostep_version(out uint abi_version, out uint major, out uint minor,
                                            out uint patch);
  [DllImport(Library)]
  public static extern int holostep_live_handle_count(out UIntPtr count);

  // ---- defaults ----
  [DllImport(Library)]
  public static extern int holostep_plan_request_init(out PlanRequest request);
  [DllImport(Library)]
  public static extern int holostep_character_options_init(out CharacterOptions options);
  [DllImport(Library)]
  public static extern int holostep_motion_settings_init(out MotionSettings settings);

  // ---- stepping model ----
  [DllImport(Library)]
  public static extern int holostep_model_load_file(byte[] path, out IntPtr model);
  [DllImport(Library)]
  public static extern int holostep_model_load_memory(ref byte data, UIntPtr size, byte[] name,
                                                      out IntPtr model);
  [DllImport(Library)]
  public static extern int holostep_model_load_default(out IntPtr model);
  [DllImport(Library)]
  public static extern int holostep_model_subject_count(IntPtr model, out int count);
  [DllImport(Library)]
  public static extern int holostep_model_find_subject(IntPtr model, byte[] id, out int index);
  [DllImport(Library)]
  public static extern int holostep_model_destroy(IntPtr model);

  // ---- character ----
  [DllImport(Library)]
  public static extern int holostep_character_load_file(byte[] path, ref CharacterOptions options,
                                                        out IntPtr character);
  [DllImport(Library, EntryPoint = "holostep_character_load_file")]
  public static extern int holostep_character_load_file(byte[] path, IntPtr options,
                                                        out IntPtr character);
  [DllImport(Library)]
  public static extern int holostep_character_load_memory(ref byte data, UIntPtr size, byte[] name,
                                                          ref CharacterOptions options,
                                                          out IntPtr character);
  [DllImport(Library, EntryPoint = "holostep_character_load_memory")]
  public static extern int holostep_character_load_memory(ref byte data, UIntPtr size, byte[] name,
                                                          IntPtr options, out IntPtr character);
  [DllImport(Library)]
  public static extern int holostep_character_load_mannequin(out IntPtr character);
  [DllImport(Library)]
  public static extern int holostep_character_info_get(IntPtr character, ref CharacterInfo info);
  [DllImport(Library)]
  public static extern int holostep_character_joint_count(IntPtr character, out int count);
  [DllImport(Library)]
  public static extern int holostep_character_joint_name(IntPtr character, int index,
                                                         ref byte output, UIntPtr output_size,
                                                         out UIntPtr written);
  [DllImport(Library)]
  public static extern int holostep_character_find_joint(IntPtr character, byte[] name,
                                                         out int index);
  [DllImport(Library)]
  public static extern int holostep_character_parents(IntPtr character, ref int output,
                                                      UIntPtr capacity, out UIntPtr written);
  [DllImport(Library)]
  public static extern int holostep_character_rest_pose(IntPtr character, ref JointTransform locals,
                                                        ref float models, UIntPtr joint_capacity);
  [DllImport(Library)]
  public static extern int holostep_character_destroy(IntPtr character);

  // ---- plan ----
  [DllImport(Library)]
  public static extern int holostep_plan_create(IntPtr model, ref PlanRequest request,
                                                out IntPtr plan);
  [DllImport(Library)]
  public static extern int holostep_plan_create_among_obstacles(IntPtr model,
                                                                ref PlanRequest request,
                                                                ref Obstacle obstacles,
                                                                UIntPtr obstacle_count,
                                                                out IntPtr plan);
  [DllImport(Library)]
  public static extern int holostep_plan_from_json(byte[] plan_json, out IntPtr plan);
  [DllImport(Library)]
  public static extern int holostep_plan_info_get(IntPtr plan, ref PlanInfo info);
  [DllImport(Library)]
  public static extern int holostep_plan_footprints(IntPtr plan, ref Footprint output,
                                                    UIntPtr capacity, out UIntPtr written);
  [DllImport(Library)]
  public static extern int holostep_plan_overrides(IntPtr plan, ref PlanOverride output,
                                                   UIntPtr capacity, out UIntPtr written);
  [DllImport(Library)]
  public static extern int holostep_plan_pelvis_at(IntPtr plan, float t_s, out GroundPose pose);
  [DllImport(Library)]
  public static extern int holostep_plan_to_json(IntPtr plan, ref byte output, UIntPtr output_size,
                                                 out UIntPtr written);
  [DllImport(Library)]
  public static extern int holostep_plan_destroy(IntPtr plan);

  // ---- plan JSON ----
  [DllImport(Library)]
  public static extern int holostep_plan_json(byte[] request_json, ref byte output,
                                              UIntPtr output_size, out UIntPtr written);
  [DllImport(Library)]
  public static extern int holostep_model_plan_json(IntPtr model, byte[] request_json,
                                                    ref byte output, UIntPtr output_size,
                                                    out UIntPtr written);

  // ---- agent ----
  [DllImport(Library)]
  public static extern int holostep_agent_create(IntPtr character, IntPtr plan,
                                                 ref MotionSettings settings, out IntPtr agent);
  [DllImport(Library, EntryPoint = "holostep_agent_create")]
  public static extern int holostep_agent_create(IntPtr character, IntPtr plan, IntPtr settings,
                                                 out IntPtr agent);
  [DllImport(Library)]
  public static extern int holostep_agent_duration(IntPtr agent, out float duration_s);
  [DllImport(Library)]
  public static extern int holostep_agent_joint_count(IntPtr agent, out int count);
  [DllImport(Library)]
  public static extern int holostep_agent_evaluate(IntPtr agent, float t_s,
                                                   ref JointTransform locals, ref float models,
                                                   UIntPtr joint_capacity);
  [DllImport(Library)]
  public static extern int holostep_agent_state_get(IntPtr agent, float t_s, ref AgentState state);
  [DllImport(Library)]
  public static extern int holostep_agent_footprints(IntPtr agent, ref Footprint output,
                                                     UIntPtr capacity, out UIntPtr written);
  [DllImport(Library)]
  public static extern int holostep_agent_destroy(IntPtr agent);
  // Re-targeting and chaining (docs/c-api.md): `request` may be IntPtr.Zero (the defaults).
  [DllImport(Library)]
  public static extern int holostep_agent_retarget(IntPtr agent, IntPtr model, IntPtr request,
                                                   GroundPose goal, float now_s,
                                                   out IntPtr output);
  [DllImport(Library)]
  public static extern int holostep_agent_retarget(IntPtr agent, IntPtr model,
                                                   ref PlanRequest request, GroundPose goal,
                                                   float now_s, out IntPtr output);
  [DllImport(Library)]
  public static extern int holostep_agent_queue_goal(IntPtr agent, IntPtr model, IntPtr request,
                                                     GroundPose goal, out IntPtr output);
  [DllImport(Library)]
  public static extern int holostep_agent_queue_goal(IntPtr agent, IntPtr model,
                                                     ref PlanRequest request, GroundPose goal,
                                                     out IntPtr output);
  [DllImport(Library)]
  public static extern int holostep_agent_plan(IntPtr agent, out IntPtr plan);
  [DllImport(Library)]
  public static extern int holostep_agents_evaluate(IntPtr[] agents, UIntPtr agent_count,
                                                    ref float times_s, ref JointTransform locals,
                                                    ref float models, UIntPtr joint_capacity,
                                                    int thread_count);
}

}  // namespace HoloStep
