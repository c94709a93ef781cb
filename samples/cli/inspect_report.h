// The per-file report of `holostep inspect`: built once as JSON (the --json schema in
// docs/formats.md), and rendered as text from that same JSON so both views always agree.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "analysis/io/capture.h"
#include "analysis/io/marker_set.h"
#include "analysis/io/read_error.h"

namespace holostep::cli {

// What --markers asked for: the automatic choice, or one set (a preset or a JSON file's).
struct MarkerChoice {
  bool automatic = true;
  io::MarkerSet set;
  std::string rule;  // "labels" or "position": one rule of the automatic choice alone
};
// "auto", a preset name, "labels", "position", or a path ending in .json (loaded once here, not
// once per file).
io::Result<MarkerChoice> parse_marker_choice(const std::string& arg);

// An automatic choice that finds no preset is a warning (the file is still described); a set the
// user named that does not fit is an error of that file.
nlohmann::json inspect_report(const io::Capture& capture, const MarkerChoice& choice);
nlohmann::json inspect_error(const std::string& file, const std::string& message);
// Reads `path` (any format read_capture knows) and reports it, or returns inspect_error.
nlohmann::json inspect_file(const std::string& path, const MarkerChoice& choice);

// True when the report carries an "error" (the file counts as failed: exit status 1).
bool report_failed(const nlohmann::json& report);
// Multi-line, human-readable form of one successful report (ends with a newline).
std::string inspect_text(const nlohmann::json& report);

}  // namespace holostep::cli
