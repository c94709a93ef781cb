// The plan request that replans a captured take (holostep.take/1, read by analysis/model's take
// reader): its first stance of each foot and its initial pelvis as the start, its final pelvis as
// the goal, at its body height. Shared by `holostep plan --like` and `holostep demo`, so a demo's
// replanned take is the plan `holostep plan --like` gives.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace holostep::cli {

// Fills `req` with "from", "to_world" and "body_height_m" (the caller adds the options); false
// with `error` naming the field (or "the take has no stance of each foot").
bool like_request(const std::string& take_path, nlohmann::json& req, std::string& error);

}  // namespace holostep::cli
