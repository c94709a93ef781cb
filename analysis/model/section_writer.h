// The `limits`, `placement` and `timing` sections of holostep.model/1 (docs/model-format.md) from
// their fits (section_fits.h), for model_writer.cpp.
#pragma once

#include <nlohmann/json.hpp>

#include "analysis/model/section_fits.h"

namespace holostep::model {

nlohmann::ordered_json limits_json(const LimitsFit& l);
nlohmann::ordered_json placement_json(const PlacementFit& p);
nlohmann::ordered_json timing_json(const TimingFit& t);

}  // namespace holostep::model
