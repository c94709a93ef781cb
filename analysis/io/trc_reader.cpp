// OpenSim / Motion Analysis TRC marker tables (v3 and v4): five header lines, then one
// tab-separated row per frame. Empty fields are missing samples; everything else must be a finite
// number.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/io/ascii_case.h"
#include "analysis/io/readers.h"
#include "analysis/io/text_scan.h"

namespace holostep::io {
namespace {

using text::Field;
using text::Line;
using text::NumberStatus;

struct TrcHeader {
  double rate_hz = 0.0;
  long num_frames = 0;
  long num_markers = 0;
  std::string units;
  double metres_per_unit = 1.0;
  std::vector<std::string> names;
};

std::optional<double> metres_per(const std::string& units) {
  const std::string u = ascii_lower(units);
  if (u == "mm") return 0.001;
  if (u == "cm") return 0.01;
  if (u == "m") return 1.0;
  return std::nullopt;
}

// Fields after the last non-empty one are the trailing tabs most writers leave; drop them.
void drop_trailing_empty(std::vector<Field>& fields, std::size_t keep_at_least) {
  while (fields.size() > keep_at_least && text::is_blank(fields.back().text)) fields.pop_back();
}

ReadError missing_line(const std::string& path, std::size_t number, const std::string& what) {
  return ReadError{path, text::at_line(number), "missing header line: expected " + what};
}

// Lines 2 and 3: field names, then their values, matched by name so column order may vary.
Result<TrcHeader> parse_rates_line(const std::string& path, const Line& keys, const Line& values) {
  auto key_fields = text::split_on(keys.text, '\t');
  auto value_fields = text::split_on(values.text, '\t');
  drop_trailing_empty(key_fields, 0);
  drop_trailing_empty(value_fields, 0);
  std::map<std::string, Field> by_key;
  const char* const required[] = {"DataRate", "NumFrames", "NumMarkers", "Units"};
  for (std::size_t i = 0; i < key_fields.size(); ++i) {
    const std::string key(text::trim(key_fields[i].text));
    if (i < value_fields.size()) {
      by_key[key] = value_fields[i];
      continue;
    }
    // Writers sometimes leave the Orig* values off; only a missing required value is fatal.
    if (std::find(std::begin(required), std::end(required), key) != std::end(required)) {
      return ReadError{path, text::at_line(values.number),
                       "header value for '" + key + "' is missing (line " +
                           std::to_string(keys.number) + " names " +
                           std::to_string(key_fields.size()) + " fields, this line has " +
                           std::to_string(value_fields.size()) + ")"};
    }
  }
  TrcHeader h;
  for (const char* key : required) {
    if (by_key.find(key) == by_key.end()) {
      return ReadError{path, text::at_line(keys.number),
                       std::string("missing header field '") + key +
                           "' (expected DataRate CameraRate NumFrames NumMarkers Units ...)"};
    }
  }
  const Field& rate = by_key["DataRate"];
  const text::Number r = text::parse_number(rate.text);
  if (r.status != NumberStatus::kOk) {
    return text::number_error(path, values.number, rate, r.status, "DataRate");
  }
  if (r.value <= 0.0) {
    return ReadError{path, text::at_line_column(values.number, rate.column),
                     "DataRate must be positive, found " + text::quote(text::trim(rate.text))};
  }
  h.rate_hz = r.value;
  for (const auto& [key, out] : {std::pair<const char*, long*>{"NumFrames", &h.num_frames},
                                 std::pair<const char*, long*>{"NumMarkers", &h.num_markers}}) {
    const Field& f = by_key[key];
    const auto n = text::parse_integer(f.text);
    if (!n || *n < 0) {
      return ReadError{path, text::at_line_column(values.number, f.column),
                       std::string(key) + " must be a non-negative integer, found " +
                           text::quote(text::trim(f.text))};
    }
    *out = *n;
  }
  const Field& units = by_key["Units"];
  h.units = std::string(text::trim(units.text));
  const auto scale = metres_per(h.units);
  if (!scale) {
    return ReadError{path, text::at_line_column(values.number, units.column),
                     "unknown Units " + text::quote(h.units) + " (expected mm, cm or m)"};
  }
  h.metres_per_unit = *scale;
  return h;
}

// Line 4: "Frame# Time NAME<tab><tab><tab>NAME..." — each name heads its three coordinate columns.
Result<bool> parse_names_line(const std::string& path, const Line& line, TrcHeader& h) {
  auto fields = text::split_on(line.text, '\t');
  if (fields.empty() || text::trim(fields[0].text) != "Frame#") {
    return missing_line(path, line.number, "the marker name row starting with 'Frame#'");
  }
  drop_trailing_empty(fields, 2);
  for (std::size_t i = 2; i < fields.size(); ++i) {
    const std::string_view name = text::trim(fields[i].text);
    const bool name_column = (i - 2) % 3 == 0;
    if (name_column && name.empty()) {
      return ReadError{path, text::at_line_column(line.number, fields[i].column),
                       "marker " + std::to_string((i - 2) / 3 + 1) + " has no name"};
    }
    if (!name_column && !name.empty()) {
      return ReadError{path, text::at_line_column(line.number, fields[i].column),
                       "marker name " + text::quote(name) +
                           " is not in a name column (names sit in every third column from "
                           "column 3)"};
    }
    if (name_column) h.names.emplace_back(name);
  }
  if (static_cast<long>(h.names.size()) != h.num_markers) {
    return ReadError{path, text::at_line(line.number),
                     "NumMarkers says " + std::to_string(h.num_markers) +
                         " but the marker name row names " + std::to_string(h.names.size())};
  }
  return true;
}

// Line 5: "<tab><tab>X1<tab>Y1<tab>Z1..." — only its presence matters; a data row here means the
// writer skipped it and every later line would be off by one.
Result<bool> check_axis_line(const std::string& path, const Line& line, std::size_t markers) {
  const auto fields = text::split_whitespace(line.text);
  const bool looks_like_axes =
      !fields.empty() && std::isalpha(static_cast<unsigned char>(fields[0].text[0]));
  if (!looks_like_axes && markers > 0) {
    return missing_line(path, line.number, "the coordinate label row (X1 Y1 Z1 ...)");
  }
  return true;
}

}  // namespace

Result<Capture> read_trc(const std::string& path) {
  auto bytes = text::load_file(path);
  if (!bytes) return bytes.error();
  text::LineCursor cursor(*bytes);

  Line header[5];
  const char* expected[5] = {"'PathFileType ...'", "the header field names (DataRate ...)",
                             "the header values", "the marker name row starting with 'Frame#'",
                             "the coordinate label row (X1 Y1 Z1 ...)"};
  for (int i = 0; i < 5; ++i) {
    if (!cursor.next(header[i])) {
      return missing_line(path, cursor.last_number() + 1, expected[i]);
    }
  }
  if (text::trim(header[0].text).rfind("PathFileType", 0) != 0) {
    return missing_line(path, header[0].number, expected[0]);
  }
  if (text::trim(header[1].text).find("DataRate") == std::string_view::npos) {
    return missing_line(path, header[1].number, expected[1]);
  }
  auto parsed = parse_rates_line(path, header[1], header[2]);
  if (!parsed) return parsed.error();
  TrcHeader& h = *parsed;
  if (auto ok = parse_names_line(path, header[3], h); !ok) return ok.error();
  if (auto ok = check_axis_line(path, header[4], h.names.size()); !ok) return ok.error();

  Capture c;
  c.source_path = path;
  c.format = "trc";
  c.rate_hz = h.rate_hz;
  c.up = UpAxis::kY;  // OpenSim's convention; the file does not say
  c.source_units = h.units;
  const std::size_t markers = h.names.size();
  // Reserve from the declared count, capped by what the file could possibly hold.
  const std::size_t reserve =
      std::min<std::size_t>(static_cast<std::size_t>(h.num_frames), bytes->size() / 4 + 1);
  c.markers.resize(markers);
  for (std::size_t m = 0; m < markers; ++m) {
    c.markers[m].label = h.names[m];
    c.markers[m].xyz.reserve(reserve * 3);
  }

  const std::size_t expected_fields = 2 + 3 * markers;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::size_t rows = 0;
  std::size_t last_row_line = header[4].number;
  long previous_frame = 0;
  double first_time = 0.0;
  bool warned_time = false;
  bool warned_frame = false;
  Line line;
  while (cursor.next(line)) {
    if (text::is_blank(line.text)) continue;
    auto fields = text::split_on(line.text, '\t');
    drop_trailing_empty(fields, expected_fields);
    if (fields.size() < expected_fields) {
      return ReadError{path, text::at_line(line.number),
                       "truncated row: " + std::to_string(fields.size()) + " of " +
                           std::to_string(expected_fields) + " fields (Frame#, Time, 3 x " +
                           std::to_string(markers) + " coordinates)"};
    }
    if (fields.size() > expected_fields) {
      return ReadError{path, text::at_line_column(line.number, fields[expected_fields].column),
                       "row has " + std::to_string(fields.size()) + " fields, more than the " +
                           std::to_string(expected_fields) + " that NumMarkers " +
                           std::to_string(markers) + " allows"};
    }
    if (static_cast<long>(rows) >= h.num_frames) {
      return ReadError{path, text::at_line(line.number),
                       "more data rows than NumFrames (" + std::to_string(h.num_frames) + ")"};
    }
    const auto frame = text::parse_integer(fields[0].text);
    if (!frame) {
      const text::Number n = text::parse_number(fields[0].text);
      return text::number_error(
          path, line.number, fields[0],
          n.status == NumberStatus::kOk ? NumberStatus::kNotANumber : n.status,
          "Frame# (an integer)");
    }
    const text::Number time = text::parse_number(fields[1].text);
    if (time.status != NumberStatus::kOk) {
      return text::number_error(path, line.number, fields[1], time.status, "Time");
    }
    if (rows == 0) {
      c.first_frame = *frame;
      first_time = time.value;
    } else {
      if (*frame != previous_frame + 1 && !warned_frame) {
        c.warnings.push_back(text::at_line(line.number) + ": Frame# " + std::to_string(*frame) +
                             " does not follow " + std::to_string(previous_frame));
        warned_frame = true;
      }
      const double expected_time = first_time + static_cast<double>(rows) / h.rate_hz;
      if (std::abs(time.value - expected_time) > 0.5 / h.rate_hz && !warned_time) {
        c.warnings.push_back(
            text::at_line(line.number) + ": Time " + std::string(text::trim(fields[1].text)) +
            " disagrees with DataRate (expected " + std::to_string(expected_time) + ")");
        warned_time = true;
      }
    }
    previous_frame = *frame;
    for (std::size_t m = 0; m < markers; ++m) {
      double xyz[3];
      bool missing = false;
      for (int k = 0; k < 3; ++k) {
        const Field& f = fields[2 + 3 * m + k];
        const text::Number n = text::parse_number(f.text);
        if (n.status == NumberStatus::kEmpty) {
          missing = true;
          continue;
        }
        if (n.status != NumberStatus::kOk) {
          return text::number_error(
              path, line.number, f, n.status,
              std::string(1, static_cast<char>('x' + k)) + " of marker " + h.names[m]);
        }
        xyz[k] = n.value * h.metres_per_unit;
      }
      auto& out = c.markers[m].xyz;
      for (int k = 0; k < 3; ++k) out.push_back(missing ? nan : static_cast<float>(xyz[k]));
    }
    ++rows;
    last_row_line = line.number;
  }
  if (static_cast<long>(rows) != h.num_frames) {
    return ReadError{path, text::at_line(last_row_line),
                     "NumFrames says " + std::to_string(h.num_frames) + " but the file has " +
                         std::to_string(rows) + " data rows (file ends after this line)"};
  }
  c.frames = rows;
  return c;
}

}  // namespace holostep::io
