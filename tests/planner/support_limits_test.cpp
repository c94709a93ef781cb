// The human limits come from people (issue 18): no support pose of the EPFL development trials
// (every double support of all 195: the rest stance and the stance after each move, and every
// move) breaks the limits the model fitted on them, checked by the planner's own limit check;
// each fitted limit is attained by some captured pose (it is the data's extreme, not a loose
// bound); and the built-in default model, fitted on the same trials, carries such limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "analysis/model/take_reader.h"
#include "runtime/core/support_pose.h"
#include "runtime/model/model_loader.h"
#include "runtime/model/support_limits.h"
#include "runtime/planner/limit_check.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "tests/planner/model_fixtures.h"

namespace holostep::runtime {
namespace {

constexpr float kRadToDeg = 57.29577951308232f;

struct Trial {
  std::string name;
  float body_height_m = 1.0f;
  std::array<GroundPose, 2> start{};               // first stance of each foot
  std::vector<std::pair<Foot, GroundPose>> moves;  // in the order their stances start
};

std::vector<Trial> epfl_trials(const std::string& folder) {
  std::vector<Trial> out;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    if (e.path().string().find(".take.json") == std::string::npos) continue;
    const auto r = model::read_take_json(e.path().string());
    if (!r) {
      ADD_FAILURE() << r.error().message();
      continue;
    }
    std::vector<stance::Stance> st = r->take.stances;
    std::sort(st.begin(), st.end(), [](const stance::Stance& a, const stance::Stance& b) {
      return a.start_s < b.start_s;
    });
    Trial t;
    t.name = r->take.name;
    t.body_height_m = static_cast<float>(r->take.body_height_m);
    std::array<bool, 2> seen = {false, false};
    for (const stance::Stance& s : st) {
      const int f = s.foot == stance::Foot::kLeft ? 0 : 1;
      const GroundPose p{{static_cast<float>(s.pose.x_m), static_cast<float>(s.pose.y_m)},
                         static_cast<float>(s.pose.heading_rad)};
      if (!seen[f]) {
        seen[f] = true;
        t.start[f] = p;
      } else {
        t.moves.emplace_back(f == 0 ? Foot::kLeft : Foot::kRight, p);
      }
    }
    if (seen[0] && seen[1]) out.push_back(std::move(t));
  }
  std::sort(out.begin(), out.end(), [](const Trial& a, const Trial& b) { return a.name < b.name; });
  return out;
}

// Every limit the captured support poses break, with the trials that break it.
std::map<std::string, std::vector<std::string>> broken_by_people(const std::vector<Trial>& trials,
                                                                 const HumanLimits& limits,
                                                                 int& supports) {
  std::map<std::string, std::vector<std::string>> broken;
  supports = 0;
  for (const Trial& t : trials) {
    const detail::StepLimits lim =
        detail::step_limits(limits, t.body_height_m, t.start[0], t.start[1]);
    std::array<GroundPose, 2> feet = t.start;
    ++supports;
    for (const auto& [foot, pose] : t.moves) {
      const int i = foot == Foot::kLeft ? 0 : 1;
      const char* b = detail::check_move(lim, foot, feet[i], pose, feet[1 - i]);
      if (b != nullptr) broken[b].push_back(t.name);
      feet[i] = pose;
      ++supports;
    }
  }
  return broken;
}

// The data's extremes, measured with the same definitions (runtime/core/support_pose.h).
struct Extremes {
  float step = 0, forward = 0, back = 0, across = 0, turn = 0;
  float gap = 1e9f, distance = 0, yaw = -1e9f, toe_in = -1e9f, crossing = -1e9f;
};
Extremes extremes(const std::vector<Trial>& trials, const SupportLimits& l) {
  Extremes x;
  for (const Trial& t : trials) {
    const float bh = t.body_height_m;
    std::array<GroundPose, 2> feet = t.start;
    const auto stance = [&] {
      x.gap = std::min(
          x.gap, feet_gap(feet[0], feet[1], l.foot_length_bh * bh, l.foot_width_bh * bh) / bh);
      x.distance = std::max(x.distance, std::hypot(feet[1].position.x - feet[0].position.x,
                                                   feet[1].position.y - feet[0].position.y) /
                                            bh);
      const float y = feet_yaw_rad(feet[0], feet[1]) * kRadToDeg;
      x.yaw = std::max(x.yaw, y);
      x.toe_in = std::max(x.toe_in, -y);
      x.crossing = std::max(x.crossing, -feet_lateral(feet[0], feet[1]) / bh);
    };
    stance();
    for (const auto& [foot, pose] : t.moves) {
      const int i = foot == Foot::kLeft ? 0 : 1;
      const MoveMeasures m = measure_move(feet[i], pose, feet[1 - i]);
      x.step = std::max(x.step, m.displacement / bh);
      x.forward = std::max(x.forward, m.along / bh);
      x.back = std::max(x.back, -m.along / bh);
      x.across = std::max(x.across, std::abs(m.across) / bh);
      x.turn = std::max(x.turn, std::abs(m.turn_rad) * kRadToDeg);
      feet[i] = pose;
      stance();
    }
  }
  return x;
}

void expect_no_support_pose_breaks(const SteppingModel& model, const std::vector<Trial>& trials,
                                   const char* which) {
  const SupportLimits& fitted = support_limits(model, kPopulation);
  ASSERT_TRUE(fitted.fitted) << which << " has no limits section";
  int supports = 0;
  const auto broken =
      broken_by_people(trials, default_limits(&model, kPopulationSubject), supports);
  EXPECT_GE(supports, 760) << "every double support of the 195 trials";
  for (const auto& [limit, who] : broken) {
    ADD_FAILURE() << which << ": " << who.size() << " trials break " << limit << " (first "
                  << who.front() << ")";
  }
  // The priors, for contrast: people break them (the complaint).
  int prior_supports = 0;
  const auto prior = broken_by_people(trials, HumanLimits{}, prior_supports);
  EXPECT_FALSE(prior.empty()) << "the priors are looser than every captured pose";
}

TEST(SupportLimits, NoCapturedSupportPoseBreaksTheLimitsFittedOnThem) {
  HOLOSTEP_EPFL_MODEL(model);
  const std::vector<Trial> trials = epfl_trials(test::epfl_dir() + "/takes");
  ASSERT_EQ(trials.size(), 195u);
  expect_no_support_pose_breaks(*model, trials, "the model fitted on the EPFL trials");
  auto builtin = load_default_model();
  ASSERT_TRUE(builtin.ok()) << builtin.error().message();
  expect_no_support_pose_breaks(*builtin.value(), trials, "the built-in default model");
}

TEST(SupportLimits, EachFittedLimitIsTheDataExtremeWidenedByItsMargin) {
  HOLOSTEP_EPFL_MODEL(model);
  const std::vector<Trial> trials = epfl_trials(test::epfl_dir() + "/takes");
  const SupportLimits& l = support_limits(*model, kPopulation);
  ASSERT_TRUE(l.fitted);
  const Extremes x = extremes(trials, l);
  // The fit widens by 0.0005 bh / 0.05 degree and rounds outward to 6 digits; float rounding of
  // the poses adds a few 1e-6.
  const float bh = 0.0005f, deg = 0.05f, tol = 2e-5f;
  EXPECT_NEAR(l.max_step_bh, x.step + bh, tol);
  EXPECT_NEAR(l.max_step_length_bh, x.forward + bh, tol);
  EXPECT_NEAR(l.max_back_step_length_bh, x.back + bh, tol);
  EXPECT_NEAR(l.max_step_width_bh, x.across + bh, tol);
  EXPECT_NEAR(l.max_step_turn_deg, x.turn + deg, 2e-3f);
  EXPECT_NEAR(l.min_feet_gap_bh, x.gap - bh, tol);
  EXPECT_NEAR(l.max_feet_distance_bh, x.distance + bh, tol);
  EXPECT_NEAR(l.max_feet_yaw_deg, x.yaw + deg, 2e-3f);
  EXPECT_NEAR(l.max_feet_toe_in_deg, x.toe_in + deg, 2e-3f);
  EXPECT_NEAR(l.max_feet_crossing_bh, x.crossing + bh, tol);
  // What the issue measured: steps to 0.556 bh, feet 148 degrees apart, and people cross.
  EXPECT_NEAR(x.step, 0.556f, 0.001f);
  EXPECT_NEAR(x.yaw, 148.2f, 0.1f);
  EXPECT_GT(x.crossing, 0.0f);
}

}  // namespace
}  // namespace holostep::runtime
