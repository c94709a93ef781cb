/* The C compiler's layout of every struct of holostep.h, for CSharp.LayoutsMatchTheHeader
 * (LayoutTest.cs compares it with Marshal.SizeOf / Marshal.OffsetOf of the C# binding):
 *
 *   struct NAME SIZEOF
 *   field NAME.FIELD OFFSETOF SIZEOF
 *
 * Fields are listed by hand in the header's order; LayoutTest.cs checks that every struct the
 * header declares is here, and the sizes catch a field this list would miss. */
#include <holostep/holostep.h>
#include <stddef.h>
#include <stdio.h>

#define S(T) printf("struct %s %zu\n", #T, sizeof(T))
#define F(T, f) printf("field %s.%s %zu %zu\n", #T, #f, offsetof(T, f), sizeof(((T*)0)->f))

int main(void) {
  S(holostep_ground_pose);
  F(holostep_ground_pose, x_m);
  F(holostep_ground_pose, y_m);
  F(holostep_ground_pose, heading_rad);

  S(holostep_rest_pose);
  F(holostep_rest_pose, pelvis);
  F(holostep_rest_pose, left);
  F(holostep_rest_pose, right);

  S(holostep_plan_request);
  F(holostep_plan_request, size);
  F(holostep_plan_request, starting_foot);
  F(holostep_plan_request, step_count);
  F(holostep_plan_request, strategy);
  F(holostep_plan_request, placement);
  F(holostep_plan_request, subject);
  F(holostep_plan_request, goal_frame);
  F(holostep_plan_request, has_start);
  F(holostep_plan_request, seed);
  F(holostep_plan_request, variability);
  F(holostep_plan_request, body_height_m);
  F(holostep_plan_request, goal);
  F(holostep_plan_request, start);

  S(holostep_plan_info);
  F(holostep_plan_info, size);
  F(holostep_plan_info, starting_foot);
  F(holostep_plan_info, step_count);
  F(holostep_plan_info, strategy);
  F(holostep_plan_info, strategy_from_exemplar);
  F(holostep_plan_info, extrapolated);
  F(holostep_plan_info, model_used);
  F(holostep_plan_info, placement);
  F(holostep_plan_info, footprint_count);
  F(holostep_plan_info, override_count);
  F(holostep_plan_info, p_left);
  F(holostep_plan_info, p_step_count);
  F(holostep_plan_info, p_strategy);
  F(holostep_plan_info, duration_s);
  F(holostep_plan_info, body_height_m);
  F(holostep_plan_info, variability);
  F(holostep_plan_info, seed);
  F(holostep_plan_info, start);
  F(holostep_plan_info, final_pose);

  S(holostep_footprint);
  F(holostep_footprint, foot);
  F(holostep_footprint, kind);
  F(holostep_footprint, pivot);
  F(holostep_footprint, pose);
  F(holostep_footprint, lift_s);
  F(holostep_footprint, land_s);

  S(holostep_plan_override);
  F(holostep_plan_override, what);
  F(holostep_plan_override, requested);
  F(holostep_plan_override, used);
  F(holostep_plan_override, limit);

  S(holostep_joint_transform);
  F(holostep_joint_transform, translation);
  F(holostep_joint_transform, rotation);
  F(holostep_joint_transform, scale);

  S(holostep_character_options);
  F(holostep_character_options, size);
  F(holostep_character_options, metres_per_unit);
  F(holostep_character_options, skin);
  F(holostep_character_options, rig_map_json);
  F(holostep_character_options, layer_clip);
  F(holostep_character_options, base_dir);

  S(holostep_character_info);
  F(holostep_character_info, size);
  F(holostep_character_info, joint_count);
  F(holostep_character_info, pelvis);
  F(holostep_character_info, root_motion);
  F(holostep_character_info, legs);
  F(holostep_character_info, rest_height_m);
  F(holostep_character_info, ground_height_m);

  S(holostep_motion_settings);
  F(holostep_motion_settings, size);
  F(holostep_motion_settings, swing_height_bh);
  F(holostep_motion_settings, pivot_pitch_deg);
  F(holostep_motion_settings, weight_shift_s);
  F(holostep_motion_settings, sway_fraction);
  F(holostep_motion_settings, sway_max_bh);
  F(holostep_motion_settings, bob_height_bh);
  F(holostep_motion_settings, stepping_crouch_bh);
  F(holostep_motion_settings, stance_reach_fraction);
  F(holostep_motion_settings, reach_blend_bh);
  F(holostep_motion_settings, min_pelvis_height_fraction);
  F(holostep_motion_settings, soften_start_fraction);
  F(holostep_motion_settings, max_reach_fraction);

  S(holostep_foot_state);
  F(holostep_foot_state, in_stance);
  F(holostep_foot_state, moves_done);
  F(holostep_foot_state, pose);
  F(holostep_foot_state, ankle_m);

  S(holostep_agent_state);
  F(holostep_agent_state, size);
  F(holostep_agent_state, footprints_landed);
  F(holostep_agent_state, swinging_footprint);
  F(holostep_agent_state, finished);
  F(holostep_agent_state, time_s);
  F(holostep_agent_state, duration_s);
  F(holostep_agent_state, pelvis);
  F(holostep_agent_state, feet);

  S(holostep_obstacle);
  F(holostep_obstacle, shape);
  F(holostep_obstacle, vertex_count);
  F(holostep_obstacle, x_m);
  F(holostep_obstacle, y_m);
  F(holostep_obstacle, radius_m);
  F(holostep_obstacle, vertices_m);
  return 0;
}
