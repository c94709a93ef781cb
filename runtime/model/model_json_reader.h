// holostep.model/1 JSON -> RawSteppingModel. Every value is checked as it is read: its type, that
// it is finite, and its range; the first problem ends the read with the field's path and the
// reason (docs/model-format.md). The builder (stepping_model.h) checks what spans fields.
#pragma once

#include <string_view>

#include "runtime/model/model_error.h"
#include "runtime/model/stepping_model.h"

namespace holostep::runtime {

inline constexpr std::string_view kModelSchema = "holostep.model/1";

// `file` names the source in errors (a path, or e.g. "<default model>").
ModelResult<RawSteppingModel> read_model_json(std::string_view text, std::string_view file);

}  // namespace holostep::runtime
