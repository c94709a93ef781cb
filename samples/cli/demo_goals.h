// The repositionings `holostep demo` plans around the character: a fixed set chosen to show the
// planner's range (docs/demo.md): several distances up to 0.46 body heights (the default model
// reaches 0.6), turns up to 180 degrees both ways, each starting foot forced on the same goal,
// and each strategy forced on the same goal, beside goals left to the model (auto).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace holostep::cli {

struct DemoGoal {
  std::string name;  // file stem and preview name: "<nn>-<what>"
  // Goal pelvis in the start pelvis frame, in body heights (x right, y forward) and degrees
  // (counter-clockwise), so a small or tall character gets the same repositioning.
  double dx_bh = 0.0;
  double dy_bh = 0.0;
  double gamma_deg = 0.0;
  std::string foot = "auto";      // auto, left, right
  std::string strategy = "auto";  // auto, line_of_sight, shortest_path
};

const std::vector<DemoGoal>& demo_goals();

// The goal as a plan request (docs/formats.md, "plan request") for a body of `body_height_m`.
nlohmann::json demo_request(const DemoGoal& goal, double body_height_m);

}  // namespace holostep::cli
