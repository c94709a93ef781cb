// Every tunable of the motion, named once with its unit. Lengths in body heights (_bh) scale with
// the character's own rest height. docs/motion.md says what each does and why its default.
#pragma once

namespace holostep::runtime {

struct MotionSettings {
  // Swing foot.
  float swing_height_bh = 0.035f;  // peak lift of the sole (6 cm at 1.75 m: short steps)
  float pivot_pitch_deg = 8.0f;    // peak pitch of a pivoting foot about its heel or toe

  // Pelvis: the weight shift toward the stance foot, its bob and the knee bend while stepping.
  float weight_shift_s = 0.35f;  // longest ramp of the sway before a lift and after a land
  // While a foot swings the pelvis is brought this share of the way from the feet's midpoint
  // to the stance foot (what the plan's curve already does counts).
  float sway_fraction = 0.4f;
  float sway_max_bh = 0.02f;          // cap on the sway (3.5 cm at 1.75 m)
  float bob_height_bh = 0.005f;       // rise of the pelvis in single support
  float stepping_crouch_bh = 0.008f;  // extra lowering while stepping (softer knees)
  // The pelvis is lowered so that no leg needs more than this share of its length...
  float stance_reach_fraction = 0.988f;
  // ...through a smooth minimum this wide (no kink when a leg's limit takes over).
  float reach_blend_bh = 0.008f;
  float min_pelvis_height_fraction = 0.5f;  // of its rest height: lowest the limit may take it
  // The pelvis lowers this long before a leg's reach needs it and rises as long after (the
  // window of the plan's height schedule, pelvis_height.h): a person sinks into a wide stance
  // and rises out of it, where the exact limit would lift the pelvis by centimetres within a
  // tenth of a second when a rear foot leaves the ground.
  float height_window_s = 0.25f;
  // A re-targeted character's switch (motion_handover.h): the old agent's sway, height and yaw
  // leads at the swap ease into the new plan's over this long (C1; 0.5 s keeps the 14 mm largest
  // difference's acceleration under 0.4 m/s^2).
  float handover_blend_s = 0.5f;

  // Arms (arm_pose.h): from any rest pose each upper arm hangs straight down turned out by
  // arm_abduction_deg and forward by arm_forward_deg, the elbow bent by elbow_flexion_deg (a
  // relaxed standing arm); it swings forward arm_swing_deg_per_bh per body height that the other
  // foot is ahead of its own (against the stepping leg), smoothly limited to arm_swing_max_deg;
  // and it turns out further where the hand would come nearer the thigh's axis than
  // thigh_radius_bh + hand_radius_bh.
  float arm_forward_deg = 8.0f;
  float arm_abduction_deg = 6.0f;
  float elbow_flexion_deg = 15.0f;
  float arm_swing_deg_per_bh = 40.0f;  // 0.3 bh ahead: 10 degrees before the limit
  float arm_swing_max_deg = 10.0f;
  // The thighs of the corpus meshes reach 0.067 (Mixamo Xbot) to 0.086 (Ready Player Me) body
  // heights from the hip -> knee axis at their widest, a human thigh's girth of 55 to 60 cm.
  float thigh_radius_bh = 0.07f;
  float hand_radius_bh = 0.015f;  // half a hand's thickness
  // Whatever the swing, the clearance or a layered clip do, an upper arm stays this close to
  // hanging straight down (a smooth limit).
  float arm_max_from_hanging_deg = 24.0f;
  // Trunk and head (trunk_lead.h): each takes the pelvis heading the plan reaches this much
  // later, each lead limited smoothly to max_head_yaw_lead_deg (the neck's range). The trunk's
  // is the seed trials' median (captured_body_figures.py); the head's is set so that the written
  // head's fitted lead, which the ease-in from rest and the smooth limit shorten, is the people's
  // (median 0.51 s, IQR 0.45..0.63 s; the demo's heads lead by 0.44..0.55 s).
  float trunk_yaw_lead_s = 0.01f;
  float head_yaw_lead_s = 0.58f;
  float max_head_yaw_lead_deg = 80.0f;

  // Legs: the IK's soft reach limit. Beyond `soften_start_fraction` of the leg's length the
  // reach approaches `max_reach_fraction` asymptotically (never reaches it, never beyond).
  float soften_start_fraction = 0.992f;
  float max_reach_fraction = 0.995f;
};

}  // namespace holostep::runtime
