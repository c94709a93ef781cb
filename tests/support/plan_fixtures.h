// Hand-made plans over a grid of goals (side, forward and back steps, turns up to 180 degrees,
// pivots), for the motion and glTF tests while they must not depend on the planner. Each is a
// plausible rest-to-rest plan: feet a stance width apart, the first swing on the side of the
// turn or the travel (stepping.md #7), swings of 0.42 s with 0.18 s of double support, a
// 0.45 s weight shift before the first lift, the pelvis curve through the feet's midpoints.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "runtime/planner/plan.h"

namespace holostep::test {

struct FixtureGoal {
  std::string name;
  float dx_bh = 0.0f;  // goal of the pelvis, in body heights (x right, y forward)
  float dy_bh = 0.0f;
  float turn_deg = 0.0f;  // counter-clockwise
  bool pivots = false;    // turning steps as heel / toe pivots
};

inline std::vector<FixtureGoal> fixture_goals() {
  return {
      {"stand", 0.0f, 0.0f, 0.0f, false},
      {"side_right", 0.25f, 0.0f, 0.0f, false},
      {"side_left", -0.25f, 0.0f, 0.0f, false},
      {"forward", 0.0f, 0.35f, 0.0f, false},
      {"back", 0.0f, -0.22f, 0.0f, false},
      {"diagonal", 0.2f, 0.2f, 0.0f, false},
      {"turn_left_90", 0.0f, 0.0f, 90.0f, false},
      {"turn_right_90", 0.0f, 0.0f, -90.0f, false},
      {"turn_180", 0.0f, 0.0f, 180.0f, false},
      {"forward_left_45", -0.1f, 0.25f, 45.0f, false},
      {"back_right_60", 0.15f, -0.18f, -60.0f, false},
      {"left_back_135", -0.2f, -0.1f, 135.0f, false},
      {"pivot_left_90", 0.0f, 0.0f, 90.0f, true},
      {"pivot_right_135", 0.0f, 0.0f, -135.0f, true},
      {"far_right_turn_180", 0.3f, 0.25f, -180.0f, false},
  };
}

inline runtime::Plan make_fixture_plan(const FixtureGoal& g, float body_height_m) {
  using runtime::Foot;
  using runtime::GroundPose;
  using runtime::Plan;
  constexpr float kPi = 3.14159265358979323846f;
  const float bh = body_height_m;
  const float half_width = 0.06f * bh;
  const float first_lift_s = 0.45f;
  const float swing_s = 0.42f;
  const float double_support_s = 0.18f;
  const float settle_s = 0.6f;

  Plan p;
  p.body_height_m = bh;
  const auto feet_of = [half_width](const GroundPose& pelvis, Foot f) {
    return runtime::compose(pelvis, {{f == Foot::kLeft ? -half_width : half_width, 0.0f}, 0.0f});
  };
  const GroundPose start{{0.0f, 0.0f}, 0.0f};
  const GroundPose goal{{g.dx_bh * bh, g.dy_bh * bh}, g.turn_deg * kPi / 180.0f};
  p.start = {start, feet_of(start, Foot::kLeft), feet_of(start, Foot::kRight)};
  p.final_pose = {goal, feet_of(goal, Foot::kLeft), feet_of(goal, Foot::kRight)};
  const float distance = std::hypot(goal.position.x, goal.position.y);
  const float turn = std::abs(goal.heading_rad);
  int pairs = 0;
  if (distance > 1e-4f || turn > 1e-4f) {
    pairs = std::max(1, static_cast<int>(std::ceil(
                            std::max(distance / (0.22f * bh), turn / (70.0f * kPi / 180.0f)))));
  }
  Foot first = Foot::kLeft;
  if (g.turn_deg > 5.0f) {
    first = Foot::kLeft;
  } else if (g.turn_deg < -5.0f) {
    first = Foot::kRight;
  } else if (g.dx_bh > 0.0f) {
    first = Foot::kRight;
  }
  p.starting_foot = first;
  GroundPose at[2] = {p.start.left, p.start.right};
  float t = first_lift_s;
  struct Knot {
    float t;
    GroundPose pose;
  };
  std::vector<Knot> knots = {{0.0f, start}, {first_lift_s, start}};
  for (int k = 1; k <= pairs; ++k) {
    const float s = static_cast<float>(k) / static_cast<float>(pairs);
    const GroundPose pelvis{start.position + s * (goal.position - start.position),
                            s * goal.heading_rad};
    for (const Foot f : {first, runtime::other(first)}) {
      runtime::Footprint& fp = p.footprints[static_cast<std::size_t>(p.footprint_count++)];
      fp.foot = f;
      fp.pose = feet_of(pelvis, f);
      fp.lift_s = t;
      fp.land_s = t + swing_s;
      const GroundPose& before = at[static_cast<int>(runtime::other(f))];
      const GroundPose move = runtime::relative(before, fp.pose);
      const GroundPose was = runtime::relative(before, at[static_cast<int>(f)]);
      const glm::vec2 d = move.position - was.position;
      const float yaw =
          std::abs(runtime::wrap_angle(fp.pose.heading_rad - at[static_cast<int>(f)].heading_rad));
      if (glm::length(d) < 0.05f * bh && yaw > 0.35f) {
        fp.kind = runtime::StepKind::kPivot;
      } else if (std::abs(d.x) > std::abs(d.y)) {
        fp.kind = runtime::StepKind::kSide;
      } else {
        fp.kind = d.y >= 0.0f ? runtime::StepKind::kForward : runtime::StepKind::kBack;
      }
      if (g.pivots) fp.pivot = f == first ? runtime::Pivot::kHeel : runtime::Pivot::kToe;
      at[static_cast<int>(f)] = fp.pose;
      t = fp.land_s;
      // The pelvis over the middle of the feet once this foot is down.
      const float h0 = at[0].heading_rad;
      const float h1 = h0 + runtime::wrap_angle(at[1].heading_rad - h0);
      float heading = 0.5f * (h0 + h1);
      // Unwrap against the previous knot so the curve turns the short way.
      heading = knots.back().pose.heading_rad +
                runtime::wrap_angle(heading - knots.back().pose.heading_rad);
      knots.push_back({t, {0.5f * (at[0].position + at[1].position), heading}});
      t += double_support_s;
    }
  }
  p.step_count = p.footprint_count;
  p.duration_s = (pairs > 0 ? t - double_support_s : 0.0f) + settle_s;
  knots.push_back(
      {p.duration_s,
       {goal.position, knots.back().pose.heading_rad +
                           runtime::wrap_angle(goal.heading_rad - knots.back().pose.heading_rad)}});
  if (pairs > 0) {
    // The last two knots (last land and the settled end) coincide in place: keep the end only.
    knots.erase(knots.end() - 2);
  } else {
    knots.erase(knots.begin() + 1);
  }
  p.pelvis.key_count = static_cast<int>(knots.size());
  for (std::size_t k = 0; k < knots.size(); ++k) {
    runtime::PelvisKey& key = p.pelvis.keys[k];
    key.t_s = knots[k].t;
    key.pose = knots[k].pose;
    if (k > 0 && k + 1 < knots.size()) {  // Catmull-Rom slopes inside, rest at the ends
      const float dt = knots[k + 1].t - knots[k - 1].t;
      key.velocity_mps = (knots[k + 1].pose.position - knots[k - 1].pose.position) / dt;
      key.yaw_rate_radps = (knots[k + 1].pose.heading_rad - knots[k - 1].pose.heading_rad) / dt;
    }
  }
  // The knot at the first lift holds the start (the pelvis waits for the weight shift).
  if (pairs > 0) {
    p.pelvis.keys[1].velocity_mps = {0.0f, 0.0f};
    p.pelvis.keys[1].yaw_rate_radps = 0.0f;
  }
  return p;
}

}  // namespace holostep::test
