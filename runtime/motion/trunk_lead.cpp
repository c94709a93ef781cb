#include "runtime/motion/trunk_lead.h"

#include <algorithm>
#include <cmath>

#include "runtime/motion/pelvis_motion.h"
#include "runtime/planner/pelvis_curve.h"

namespace holostep::runtime {
namespace {

constexpr float kDegToRad = 3.14159265358979323846f / 180.0f;

float lead_of(const Plan& plan, float t_s, float heading_now, float lead_s, float limit_rad) {
  if (!(lead_s > 0.0f)) return 0.0f;
  // Eased in over one lead from the plan's start (at rest nothing is turned yet); people turn
  // the head before the first lift-off, so the ease is over by then.
  const float advance = lead_s * smooth_ramp(t_s, 0.0f, lead_s);
  const float ahead = evaluate_pelvis(plan.pelvis, t_s + advance).pose.heading_rad - heading_now;
  if (!(limit_rad > 0.0f)) return ahead;
  // x / (1 + (x / c)^4)^(1/4): the identity within a few percent up to half the limit, never
  // past it, smooth.
  const float r = ahead / limit_rad;
  return ahead / std::sqrt(std::sqrt(1.0f + r * r * r * r));
}

}  // namespace

YawLead sample_yaw_lead(const Plan& plan, float t_s, const MotionSettings& s) {
  return sample_yaw_lead(plan, t_s, evaluate_pelvis(plan.pelvis, t_s).pose.heading_rad, s);
}

YawLead sample_yaw_lead(const Plan& plan, float t_s, float now, const MotionSettings& s) {
  const float limit = s.max_head_yaw_lead_deg * kDegToRad;
  YawLead lead;
  lead.trunk_rad = lead_of(plan, t_s, now, s.trunk_yaw_lead_s, limit);
  lead.head_rad = lead_of(plan, t_s, now, s.head_yaw_lead_s, limit);
  return lead;
}

void yaw_lead_shares(const BodyJoints& body, int joint_count, std::vector<float>* trunk,
                     std::vector<float>* head) {
  trunk->assign(static_cast<std::size_t>(std::max(joint_count, 0)), 0.0f);
  head->assign(static_cast<std::size_t>(std::max(joint_count, 0)), 0.0f);
  const auto ok = [joint_count](int j) { return j >= 0 && j < joint_count; };
  int spine = 0;
  for (const int j : body.spine) spine += ok(j) ? 1 : 0;
  for (const int j : body.spine) {
    if (ok(j)) (*trunk)[static_cast<std::size_t>(j)] = 1.0f / static_cast<float>(spine);
  }
  const bool neck = ok(body.neck);
  const bool skull = ok(body.head) && body.head != body.neck;
  const float share = neck && skull ? 0.5f : 1.0f;
  // Without a spine the neck and head carry the trunk's lead too, so the head still ends at
  // the head's lead.
  const float trunk_share = spine == 0 ? share : 0.0f;
  for (const int j : {neck ? body.neck : -1, skull ? body.head : -1}) {
    if (j < 0) continue;
    (*head)[static_cast<std::size_t>(j)] = share;
    (*trunk)[static_cast<std::size_t>(j)] = trunk_share;
  }
}

}  // namespace holostep::runtime
