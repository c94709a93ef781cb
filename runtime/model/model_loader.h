// Loading a holostep.model/1 file into the immutable runtime model: from a path, from a buffer
// the engine already holds, or the default model built into the library. Errors are values
// naming the file, the JSON field and the reason; no exception leaves these functions.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "runtime/model/model_error.h"
#include "runtime/model/stepping_model.h"

namespace holostep::runtime {

using ModelPtr = std::shared_ptr<const SteppingModel>;

ModelResult<ModelPtr> load_model_file(const std::string& path);
// `name` stands for the buffer in error messages.
ModelResult<ModelPtr> load_model_buffer(std::string_view json, std::string_view name = "<buffer>");
// runtime/model/default_model.json as built into the library (loaded once, then shared).
ModelResult<ModelPtr> load_default_model();
// The built-in default model's JSON text (what load_default_model reads).
std::string_view default_model_json();

}  // namespace holostep::runtime
