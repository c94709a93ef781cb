// JSON text for files and standard output that is valid UTF-8 whatever its strings hold: a label
// or parameter name from a damaged file, or a Latin-1 file name, may carry bytes that are not
// UTF-8, and nlohmann::json's plain dump() throws on them (which ended `inspect --json`). Such
// bytes become U+FFFD; valid text is written unchanged.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace holostep::io {

inline std::string json_text(const nlohmann::json& value, int indent) {
  return value.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace holostep::io
