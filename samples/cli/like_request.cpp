#include "samples/cli/like_request.h"

#include "analysis/model/take_reader.h"

namespace holostep::cli {
namespace {

nlohmann::json triple_of(const stance::GroundPose& p) {
  return nlohmann::json::array({p.x_m, p.y_m, p.heading_rad * (180.0 / 3.14159265358979323846)});
}

}  // namespace

bool like_request(const std::string& take_path, nlohmann::json& req, std::string& error) {
  const auto record = model::read_take_json(take_path);
  if (!record) {
    error = record.error().message();
    return false;
  }
  const stance::Take& take = record->take;
  const stance::Stance* first[2] = {nullptr, nullptr};
  for (const stance::Stance& s : take.stances) {
    const int f = s.foot == stance::Foot::kLeft ? 0 : 1;
    if (first[f] == nullptr || s.start_s < first[f]->start_s) first[f] = &s;
  }
  if (first[0] == nullptr || first[1] == nullptr) {
    error = "the take has no stance of each foot";
    return false;
  }
  req = nlohmann::json::object();
  req["from"] = {{"pelvis", triple_of(take.initial_pelvis)},
                 {"left", triple_of(first[0]->pose)},
                 {"right", triple_of(first[1]->pose)}};
  req["to_world"] = triple_of(take.final_pelvis);
  req["body_height_m"] = take.body_height_m;
  return true;
}

}  // namespace holostep::cli
