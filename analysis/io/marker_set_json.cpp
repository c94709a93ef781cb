// Loading a user's marker set from JSON (schema holostep.markerset/1; see docs/formats.md).
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/io/marker_set.h"

namespace holostep::io {
namespace {

constexpr const char* kSchema = "holostep.markerset/1";

std::string line_and_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Reads one segment: an array whose items are labels, or arrays of alternative labels.
std::optional<ReadError> read_segment(const nlohmann::json& doc, const char* key, bool required,
                                      const std::string& source, std::vector<MarkerSlot>& out) {
  if (!doc.contains(key)) {
    if (!required) {
      return std::nullopt;
    }
    return ReadError{source, std::string("key \"") + key + "\"", "missing (an array of labels)"};
  }
  const auto& arr = doc.at(key);
  if (!arr.is_array()) {
    return ReadError{source, std::string("key \"") + key + "\"", "must be an array of labels"};
  }
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
    MarkerSlot slot;
    if (arr[i].is_string()) {
      slot.labels.push_back(arr[i].get<std::string>());
    } else if (arr[i].is_array() && !arr[i].empty()) {
      for (const auto& alt : arr[i]) {
        if (!alt.is_string()) {
          return ReadError{source, where, "alternatives must all be label strings"};
        }
        slot.labels.push_back(alt.get<std::string>());
      }
    } else {
      return ReadError{source, where,
                       "must be a label string or a non-empty array of alternative labels"};
    }
    for (const auto& l : slot.labels) {
      if (l.empty()) {
        return ReadError{source, where, "empty label"};
      }
    }
    out.push_back(std::move(slot));
  }
  return std::nullopt;
}

std::optional<ReadError> read_back(const nlohmann::json& doc, const char* key,
                                   const std::vector<MarkerSlot>& foot, const char* foot_key,
                                   const std::string& source, std::vector<std::string>& out) {
  if (!doc.contains(key) || doc.at(key).is_null()) {
    return std::nullopt;
  }
  const auto& v = doc.at(key);
  if (!v.is_string()) {
    return ReadError{source, std::string("key \"") + key + "\"", "must be a label string"};
  }
  const std::string label = v.get<std::string>();
  for (const auto& slot : foot) {
    for (const auto& l : slot.labels) {
      if (l == label) {
        out.push_back(label);
        return std::nullopt;
      }
    }
  }
  return ReadError{source, std::string("key \"") + key + "\"",
                   "'" + label + "' is not one of the " + foot_key + " labels"};
}

}  // namespace

Result<MarkerSet> parse_marker_set_json(const std::string& text, const std::string& source_name) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    const std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    const auto colon = what.rfind(": ");
    if (colon != std::string::npos) {
      what = what.substr(colon + 2);
    }
    return ReadError{source_name, line_and_column(text, byte), "invalid JSON: " + what};
  }
  if (!doc.is_object()) {
    return ReadError{source_name, "", "top level must be a JSON object"};
  }

  static const std::vector<std::string> known{"schema",    "name",       "description",
                                              "left_foot", "right_foot", "pelvis",
                                              "head",      "left_back",  "right_back"};
  for (const auto& item : doc.items()) {
    if (std::find(known.begin(), known.end(), item.key()) == known.end()) {
      return ReadError{source_name, "key \"" + item.key() + "\"",
                       "unknown key (expected schema, name, description, left_foot, right_foot, "
                       "pelvis, head, left_back, right_back)"};
    }
  }
  if (!doc.contains("schema") || !doc.at("schema").is_string() ||
      doc.at("schema").get<std::string>() != kSchema) {
    return ReadError{source_name, "key \"schema\"", std::string("must be \"") + kSchema + "\""};
  }

  MarkerSet set;
  set.source = source_name;
  set.require_all = true;
  if (doc.contains("name")) {
    if (!doc.at("name").is_string()) {
      return ReadError{source_name, "key \"name\"", "must be a string"};
    }
    set.name = doc.at("name").get<std::string>();
  }
  if (set.name.empty()) {
    set.name = std::filesystem::path(source_name).stem().string();
  }

  if (auto e = read_segment(doc, "left_foot", true, source_name, set.left_foot)) {
    return *e;
  }
  if (auto e = read_segment(doc, "right_foot", true, source_name, set.right_foot)) {
    return *e;
  }
  if (auto e = read_segment(doc, "pelvis", true, source_name, set.pelvis)) {
    return *e;
  }
  if (auto e = read_segment(doc, "head", false, source_name, set.head)) {
    return *e;
  }
  const auto too_few = [&](const char* key, std::size_t have, std::size_t need) {
    return ReadError{source_name, std::string("key \"") + key + "\"",
                     "lists " + std::to_string(have) + " marker(s); at least " +
                         std::to_string(need) + " are needed"};
  };
  if (set.left_foot.size() < kMinFootMarkers) {
    return too_few("left_foot", set.left_foot.size(), kMinFootMarkers);
  }
  if (set.right_foot.size() < kMinFootMarkers) {
    return too_few("right_foot", set.right_foot.size(), kMinFootMarkers);
  }
  if (set.pelvis.size() < kMinPelvisMarkers) {
    return too_few("pelvis", set.pelvis.size(), kMinPelvisMarkers);
  }
  if (auto e =
          read_back(doc, "left_back", set.left_foot, "left_foot", source_name, set.left_back)) {
    return *e;
  }
  if (auto e =
          read_back(doc, "right_back", set.right_foot, "right_foot", source_name, set.right_back)) {
    return *e;
  }
  return set;
}

Result<MarkerSet> load_marker_set_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return ReadError{path, "", std::string("cannot open: ") + std::strerror(errno)};
  }
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) {
    return ReadError{path, "", "read failed"};
  }
  return parse_marker_set_json(buf.str(), path);
}

}  // namespace holostep::io
