#include "samples/cli/demo_goals.h"

namespace holostep::cli {

const std::vector<DemoGoal>& demo_goals() {
  // At a body height of 1.75 m: 0.15 bh = 0.26 m, 0.3 bh = 0.53 m, 0.42 bh = 0.74 m (0.3 bh
  // along each axis), 0.46 bh = 0.80 m.
  static const std::vector<DemoGoal> goals = {
      {"01-left-turn135", -0.3, 0.0, 135.0},  // the product's story: 0.5 m left, turned 135
      {"02-forward", 0.0, 0.3, 0.0},
      {"03-back", 0.0, -0.15, 0.0},
      {"04-side-right-right-foot", 0.15, 0.0, 0.0, "right"},
      {"05-side-right-left-foot", 0.15, 0.0, 0.0, "left"},
      {"06-turn90-in-place", 0.0, 0.0, 90.0},
      {"07-turn180-left-foot", 0.0, 0.0, 180.0, "left"},
      {"08-turn180-right-foot", 0.0, 0.0, 180.0, "right"},
      {"09-front-right-turn-90-line-of-sight", 0.3, 0.3, -90.0, "auto", "line_of_sight"},
      {"10-front-right-turn-90-shortest-path", 0.3, 0.3, -90.0, "auto", "shortest_path"},
      {"11-far-left-turn45", -0.46, 0.0, 45.0},
      {"12-far-behind-turn180-shortest-path", 0.0, -0.46, 180.0, "auto", "shortest_path"},
      {"13-far-behind-turn180-line-of-sight", 0.0, -0.46, 180.0, "auto", "line_of_sight"},
  };
  return goals;
}

nlohmann::json demo_request(const DemoGoal& goal, double body_height_m) {
  nlohmann::json req = nlohmann::json::object();
  req["to"] = {goal.dx_bh * body_height_m, goal.dy_bh * body_height_m, goal.gamma_deg};
  req["body_height_m"] = body_height_m;
  req["foot"] = goal.foot;
  req["steps"] = "auto";
  req["strategy"] = goal.strategy;
  req["seed"] = 0;
  req["variability"] = 0.0;
  return req;
}

}  // namespace holostep::cli
