// holostep.take/1: the JSON form of a Take (docs/formats.md). The runtime and the model fitting
// read takes only through this file format.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "analysis/io/read_error.h"
#include "analysis/stance/take.h"

namespace holostep::stance {

inline constexpr const char* kTakeSchema = "holostep.take/1";

nlohmann::json take_to_json(const Take& take);
// Atomic write of take_to_json (temp file + rename).
io::Result<bool> write_take_json(const Take& take, const std::string& path);

}  // namespace holostep::stance
