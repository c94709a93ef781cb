// OpenSim .mot / .sto tables: a free-form header closed by "endheader", a row of column labels,
// then one numeric row per time sample. Every column but time becomes an analog channel; force
// triples (*_vx, *_vy, *_vz) also become force plates so GRF files feed the contact code.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/io/ascii_case.h"
#include "analysis/io/readers.h"
#include "analysis/io/text_scan.h"

namespace holostep::io {
namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

struct HeaderValue {
  std::string text;
  std::size_t line = 0;
};

// "key=value" header lines; other lines (the table name, comments) are kept out of the map.
// Pre-OpenSim-2 SIMM files say "datarows 1501" / "datacolumns 19" instead of nRows / nColumns.
void read_header_pair(const text::Line& line, std::map<std::string, HeaderValue>& out) {
  const std::string_view t = text::trim(line.text);
  const std::size_t eq = t.find('=');
  if (eq == std::string_view::npos) {
    const auto words = text::split_whitespace(t);
    if (words.size() != 2) return;
    if (words[0].text == "datarows") out["nRows"] = {std::string(words[1].text), line.number};
    if (words[0].text == "datacolumns") {
      out["nColumns"] = {std::string(words[1].text), line.number};
    }
    return;
  }
  out[std::string(text::trim(t.substr(0, eq)))] = {std::string(text::trim(t.substr(eq + 1))),
                                                   line.number};
}

Result<std::optional<long>> header_count(const std::string& path,
                                         const std::map<std::string, HeaderValue>& header,
                                         const char* key) {
  const auto it = header.find(key);
  if (it == header.end()) return std::optional<long>{};
  const auto n = text::parse_integer(it->second.text);
  if (!n || *n < 0) {
    return ReadError{path, text::at_line(it->second.line),
                     std::string(key) + " must be a non-negative integer, found " +
                         text::quote(it->second.text)};
  }
  return std::optional<long>(*n);
}

std::string unit_for(const std::string& label) {
  const std::string l = ascii_lower(label);
  if (l.find("torque") != std::string::npos || l.find("moment") != std::string::npos) return "N.m";
  if (l.find("force_v") != std::string::npos) return "N";
  if (l.find("force_p") != std::string::npos) return "m";
  return "";
}

// One plate per "<prefix>_vx/_vy/_vz" triple; COP "<prefix>_px.." and torque
// "<prefix with force->torque>_x.." follow when present, in that order (vx vy vz px py pz tx ty
// tz).
std::vector<ForcePlate> force_plates(const std::vector<AnalogChannel>& channels) {
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < channels.size(); ++i) index[channels[i].label] = static_cast<int>(i);
  const auto find = [&](const std::string& label) {
    const auto it = index.find(label);
    return it == index.end() ? -1 : it->second;
  };
  std::vector<ForcePlate> plates;
  for (const AnalogChannel& ch : channels) {
    if (!ends_with(ch.label, "_vx")) continue;
    const std::string prefix = ch.label.substr(0, ch.label.size() - 3);
    const int vx = find(prefix + "_vx"), vy = find(prefix + "_vy"), vz = find(prefix + "_vz");
    if (vy < 0 || vz < 0) continue;
    ForcePlate plate;
    plate.channels = {vx, vy, vz};
    plate.vertical_channel = vy;  // OpenSim is Y up
    const int px = find(prefix + "_px"), py = find(prefix + "_py"), pz = find(prefix + "_pz");
    if (px >= 0 && py >= 0 && pz >= 0) {
      plate.channels.insert(plate.channels.end(), {px, py, pz});
      std::string torque = prefix;
      const std::size_t at = torque.rfind("force");
      if (at != std::string::npos) torque.replace(at, 5, "torque");
      const int tx = find(torque + "_x"), ty = find(torque + "_y"), tz = find(torque + "_z");
      if (torque != prefix && tx >= 0 && ty >= 0 && tz >= 0) {
        plate.channels.insert(plate.channels.end(), {tx, ty, tz});
      }
    }
    plates.push_back(std::move(plate));
  }
  return plates;
}

}  // namespace

Result<Capture> read_mot(const std::string& path) {
  auto bytes = text::load_file(path);
  if (!bytes) return bytes.error();
  text::LineCursor cursor(*bytes);
  std::map<std::string, HeaderValue> header;
  text::Line line;
  bool found_end = false;
  while (cursor.next(line)) {
    if (text::trim(line.text) == "endheader") {
      found_end = true;
      break;
    }
    read_header_pair(line, header);
  }
  if (!found_end) {
    return ReadError{path, text::at_line(cursor.last_number()),
                     "missing 'endheader': the header never ends (file has " +
                         std::to_string(cursor.last_number()) + " lines)"};
  }
  const std::size_t endheader_line = line.number;
  auto n_rows = header_count(path, header, "nRows");
  if (!n_rows) return n_rows.error();
  auto n_columns = header_count(path, header, "nColumns");
  if (!n_columns) return n_columns.error();

  bool have_labels = false;
  while (cursor.next(line)) {
    if (!text::is_blank(line.text)) {
      have_labels = true;
      break;
    }
  }
  if (!have_labels) {
    return ReadError{
        path, text::at_line(cursor.last_number()),
        "no column label row after 'endheader' (line " + std::to_string(endheader_line) + ")"};
  }
  const auto label_fields = text::split_whitespace(line.text);
  const std::size_t label_line = line.number;
  const std::size_t columns = label_fields.size();
  if (n_columns->has_value() && static_cast<long>(columns) != **n_columns) {
    return ReadError{path, text::at_line(label_line),
                     "column count mismatch: nColumns=" + std::to_string(**n_columns) +
                         " but the label row has " + std::to_string(columns) + " labels"};
  }
  if (columns == 0 || ascii_lower(label_fields[0].text) != "time") {
    return ReadError{path, text::at_line_column(label_line, columns ? label_fields[0].column : 1),
                     "the first column must be 'time', found " +
                         text::quote(columns ? label_fields[0].text : "")};
  }

  Capture c;
  c.source_path = path;
  c.format =
      ascii_lower(std::filesystem::path(path).extension().string()) == ".sto" ? "sto" : "mot";
  c.up = UpAxis::kY;
  c.first_frame = 0;  // rows are unnumbered
  if (const auto it = header.find("inDegrees"); it != header.end()) {
    c.source_units = it->second.text == "yes" ? "deg" : "rad";
  }
  std::vector<AnalogChannel> channels(columns);
  for (std::size_t i = 0; i < columns; ++i) {
    channels[i].label = std::string(label_fields[i].text);
    channels[i].unit = i == 0 ? "s" : unit_for(channels[i].label);
    if (n_rows->has_value()) {
      channels[i].values.reserve(std::min<std::size_t>(**n_rows, bytes->size() / 2 + 1));
    }
  }

  std::size_t rows = 0;
  std::size_t last_row_line = label_line;
  double first_time = 0.0;
  double last_time = 0.0;
  while (cursor.next(line)) {
    if (text::is_blank(line.text)) continue;
    const auto fields = text::split_whitespace(line.text);
    if (fields.size() != columns) {
      return ReadError{path, text::at_line(line.number),
                       "column count mismatch: row has " + std::to_string(fields.size()) +
                           " values, the label row (line " + std::to_string(label_line) + ") has " +
                           std::to_string(columns) + " columns"};
    }
    for (std::size_t i = 0; i < columns; ++i) {
      const text::Number n = text::parse_number(fields[i].text);
      // OpenSim writes NaN for samples it does not have (e.g. marker tables); keep those as
      // missing, but an infinity or a NaN time is a broken file.
      if (n.status == text::NumberStatus::kNotFinite && std::isnan(n.value) && i > 0) {
        channels[i].values.push_back(std::numeric_limits<float>::quiet_NaN());
        continue;
      }
      if (n.status != text::NumberStatus::kOk) {
        return text::number_error(path, line.number, fields[i], n.status,
                                  "column '" + channels[i].label + "'");
      }
      channels[i].values.push_back(static_cast<float>(n.value));
    }
    // Time must move forward; compare the parsed doubles, not the stored floats.
    const double t = text::parse_number(fields[0].text).value;
    if (rows > 0 && t < last_time) {
      return ReadError{path, text::at_line(line.number),
                       "time goes backwards (" + std::string(fields[0].text) + " after " +
                           std::to_string(last_time) + ")"};
    }
    if (rows == 0) first_time = t;
    last_time = t;
    ++rows;
    last_row_line = line.number;
  }
  if (n_rows->has_value() && static_cast<long>(rows) != **n_rows) {
    return ReadError{path, text::at_line(last_row_line),
                     "nRows=" + std::to_string(**n_rows) + " but the file has " +
                         std::to_string(rows) + " data rows (file ends after this line)"};
  }
  if (rows < 2) {
    return ReadError{
        path, text::at_line(last_row_line),
        "need at least 2 data rows to derive the sample rate, found " + std::to_string(rows)};
  }
  if (!(last_time > first_time)) {
    return ReadError{
        path, text::at_line(last_row_line),
        "time does not advance (first and last rows both at " + std::to_string(first_time) + " s)"};
  }
  // The time column is printed with 4 decimals (dt 0.0017 for 600 Hz): 1/dt of one step would be
  // off by 2 %, the span over all rows is exact to 1e-4 / duration.
  c.rate_hz = static_cast<double>(rows - 1) / (last_time - first_time);
  c.analog_rate_hz = c.rate_hz;
  c.frames = rows;
  // Data columns keep their order (column i -> analog i-1); time goes last so plate indices and
  // column order stay simple, and contact timing can still use the column itself.
  for (std::size_t i = 1; i < columns; ++i) c.analogs.push_back(std::move(channels[i]));
  c.analogs.push_back(std::move(channels[0]));
  c.force_plates = force_plates(c.analogs);
  return c;
}

}  // namespace holostep::io
