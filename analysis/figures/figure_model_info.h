// What the QDA figure says about its model (figures::ModelInfo): where it came from, how many
// episodes it was fitted on, and why a bin has no QDA, as the model file says (the runtime model
// keeps only the flag). Shared by `holostep figures` and `holostep demo`.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "analysis/figures/figures.h"
#include "runtime/model/stepping_model.h"

namespace holostep::figures {

// Per gamma bin, the file's `population.starting_foot.qda.bins[b].reason` ("" when fitted or
// absent); best effort: a file the loader accepted is valid JSON.
std::array<std::string, 8> qda_bin_reasons(std::string_view model_json);

// `model` must outlive the result (it points at the population's starting-foot model).
ModelInfo model_info(const runtime::SteppingModel& model, const std::string& source,
                     std::string_view model_json);

}  // namespace holostep::figures
