#include "analysis/figures/figure_model_info.h"

#include <nlohmann/json.hpp>

namespace holostep::figures {

std::array<std::string, 8> qda_bin_reasons(std::string_view model_json) {
  std::array<std::string, 8> notes;
  const nlohmann::json j = nlohmann::json::parse(model_json, nullptr, false);
  if (j.is_discarded()) return notes;
  const nlohmann::json* bins = nullptr;
  if (j.contains("population") && j["population"].contains("starting_foot") &&
      j["population"]["starting_foot"].contains("qda") &&
      j["population"]["starting_foot"]["qda"].contains("bins")) {
    bins = &j["population"]["starting_foot"]["qda"]["bins"];
  }
  if (bins == nullptr || !bins->is_array()) return notes;
  for (std::size_t b = 0; b < notes.size() && b < bins->size(); ++b) {
    const nlohmann::json& bin = (*bins)[b];
    if (bin.is_object() && bin.contains("reason") && bin["reason"].is_string()) {
      notes[b] = bin["reason"].get<std::string>();
    }
  }
  return notes;
}

ModelInfo model_info(const runtime::SteppingModel& model, const std::string& source,
                     std::string_view model_json) {
  ModelInfo info;
  info.source = source;
  info.starting_foot = &model.sub_model(runtime::kPopulation).starting_foot;
  info.provenance = model.provenance().created_by + ", " +
                    std::to_string(model.provenance().episode_count) + " episodes fitted";
  info.bin_notes = qda_bin_reasons(model_json);
  return info;
}

}  // namespace holostep::figures
