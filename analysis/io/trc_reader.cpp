// OpenSim / Motion Analysis TRC marker tables (v3 and v4): five header lines, then one
// tab-separated row per frame. Empty fields and NaN (any letter case) are missing samples;
// everything else must be a finite number.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/io/ascii_case.h"
#include "analysis/io/readers.h"
#include "analysis/io/text_scan.h"
#include "analysis/io/up_axis.h"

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
  // Runs of tabs between the fields (some exporters pad either row): when both rows hold as many
  // non-empty fields, those pair up in order; otherwise fields pair by position, so an empty value
  // under its key stays empty.
  const auto non_empty = [](const std::vector<Field>& f) {
    std::vector<Field> out;
    for (const Field& x : f) {
      if (!text::is_blank(x.text)) out.push_back(x);
    }
    return out;
  };
  if (auto k = non_empty(key_fields), v = non_empty(value_fields);
      k.size() == v.size() && (k.size() != key_fields.size() || v.size() != value_fields.size())) {
    key_fields = std::move(k);
    value_fields = std::move(v);
  }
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

// Line 4: "Frame# Time NAME<tab><tab><tab>NAME...". Writers space the names differently (three
// columns per marker, OpenSim's shifted row with a name every second column, or none), so the
// names are read in order, whatever the empty fields between them; the coordinate row and the data
// rows then say whether the count is right.
Result<bool> parse_names_line(const std::string& path, const Line& line, TrcHeader& h) {
  auto fields = text::split_on(line.text, '\t');
  if (fields.empty() || text::trim(fields[0].text) != "Frame#") {
    return missing_line(path, line.number, "the marker name row starting with 'Frame#'");
  }
  bool time_seen = false;  // the second label (Time) heads no marker
  for (std::size_t i = 1; i < fields.size(); ++i) {
    const std::string_view name = text::trim(fields[i].text);
    if (name.empty()) continue;
    if (!time_seen) {
      time_seen = true;
      continue;
    }
    h.names.emplace_back(name);
  }
  if (static_cast<long>(h.names.size()) != h.num_markers) {
    return ReadError{path, text::at_line(line.number),
                     "NumMarkers says " + std::to_string(h.num_markers) +
                         " but the marker name row names " + std::to_string(h.names.size())};
  }
  return true;
}

// Line 5: "<tab><tab>X1<tab>Y1<tab>Z1..." (leading tabs or not). A data row here means the writer
// skipped it and every later line would be off by one. Its labels are only a check: the data rows
// decide how many columns there are, so a row that labels another count is a warning.
Result<bool> check_axis_line(const std::string& path, const Line& line, std::size_t markers,
                             std::vector<std::string>& warnings) {
  const auto fields = text::split_whitespace(line.text);
  const bool looks_like_axes =
      !fields.empty() && std::isalpha(static_cast<unsigned char>(fields[0].text[0]));
  if (!looks_like_axes && markers > 0) {
    return missing_line(path, line.number, "the coordinate label row (X1 Y1 Z1 ...)");
  }
  if (looks_like_axes && fields.size() != 3 * markers) {
    warnings.push_back(text::at_line(line.number) + ": the coordinate row labels " +
                       std::to_string(fields.size()) + " columns, the name row names " +
                       std::to_string(markers) + " markers (" + std::to_string(3 * markers) +
                       " columns); the data rows decide");
  }
  return true;
}

// A data row's values: Frame#, Time (and its text, for a warning), and the kept markers'
// coordinates in file units with a missing flag per marker.
struct Row {
  long frame = 0;
  double time = 0.0;
  std::string_view time_text;
  std::vector<double> xyz;
  std::vector<char> missing;
};

constexpr std::size_t kSkipped = std::numeric_limits<std::size_t>::max();

// What a data row must hold: 2 + 3 * names fields; file marker m's coordinates go to kept slot
// slot[m], or are not parsed (kSkipped).
struct RowLayout {
  const std::string& path;
  const TrcHeader& header;
  const std::vector<std::size_t>& slot;
  std::size_t kept;
  std::size_t fields() const { return 2 + 3 * header.names.size(); }
};

// The row as nearly every writer makes it: tab-separated, Frame# digits, every parsed value a
// plain fixed-point number or an empty field, trailing blanks after the last field. One pass,
// skipping the columns of markers not kept. False leaves the row to parse_checked_row, which
// reads the same numbers field by field and names whatever is wrong; a true here never hides an
// error that path would report, other than in a skipped column.
bool parse_plain_row(std::string_view s, const RowLayout& layout, Row& row) {
  const std::size_t n = s.size();
  std::uint64_t frame = 0;
  std::size_t pos = text::detail::take_digits(s.data(), s.data() + n, frame);
  if (pos == 0 || pos > 18 || pos >= n || s[pos] != '\t') return false;  // 18 digits fit a long
  const std::size_t time_start = ++pos;
  if (!text::parse_fixed_point_at(s, pos, row.time) || pos >= n || s[pos] != '\t') return false;
  row.time_text = s.substr(time_start, pos - time_start);
  row.frame = static_cast<long>(frame);
  const std::size_t markers = layout.header.names.size();
  for (std::size_t m = 0; m < markers; ++m) {
    const std::size_t k = layout.slot[m];
    if (k != kSkipped) row.missing[k] = 0;
    for (std::size_t a = 0; a < 3; ++a) {
      // pos is on the tab before this field.
      ++pos;
      const bool last = m + 1 == markers && a == 2;
      if (k == kSkipped) {
        pos = text::find_byte(s, pos, '\t');
        if (pos == std::string_view::npos) {
          if (!last) return false;
          pos = n;
        }
        continue;
      }
      if (pos == n || s[pos] == '\t') {
        row.missing[k] = 1;
      } else if (!text::parse_fixed_point_at(s, pos, row.xyz[3 * k + a])) {
        return false;
      }
      if (last) break;
      if (pos >= n || s[pos] != '\t') return false;
    }
  }
  return text::is_blank(s.substr(pos));
}

// Field by field, with an error naming the line, column and reason for anything that is not a
// row of 2 + 3 * markers fields of finite numbers.
Result<bool> parse_checked_row(const Line& line, const RowLayout& layout,
                               std::vector<Field>& fields, Row& row) {
  const std::string& path = layout.path;
  const std::size_t expected_fields = layout.fields();
  const std::size_t markers = layout.header.names.size();
  text::split_on_into(line.text, '\t', fields);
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
  const auto frame = text::parse_integer(fields[0].text);
  if (!frame) {
    const text::Number n = text::parse_number(fields[0].text);
    return text::number_error(path, line.number, fields[0],
                              n.status == NumberStatus::kOk ? NumberStatus::kNotANumber : n.status,
                              "Frame# (an integer)");
  }
  const text::Number time = text::parse_number(fields[1].text);
  if (time.status != NumberStatus::kOk) {
    return text::number_error(path, line.number, fields[1], time.status, "Time");
  }
  row.frame = *frame;
  row.time = time.value;
  row.time_text = fields[1].text;
  for (std::size_t m = 0; m < markers; ++m) {
    const std::size_t k = layout.slot[m];
    if (k == kSkipped) continue;
    row.missing[k] = 0;
    for (std::size_t a = 0; a < 3; ++a) {
      const Field& f = fields[2 + 3 * m + a];
      const text::Number v = text::parse_number(f.text);
      // OpenSim's missing sample: an empty field, or NaN in any letter case (NaN, nan, NAN...).
      if (v.status == NumberStatus::kEmpty ||
          (v.status == NumberStatus::kNotFinite && std::isnan(v.value))) {
        row.missing[k] = 1;
        continue;
      }
      if (v.status != NumberStatus::kOk) {
        return text::number_error(
            path, line.number, f, v.status,
            std::string(1, static_cast<char>('x' + a)) + " of marker " + layout.header.names[m]);
      }
      row.xyz[3 * k + a] = v.value;
    }
  }
  return true;
}

}  // namespace

Result<Capture> read_trc(const std::string& path, const TrcReadOptions& options) {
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
  Capture c;
  if (auto ok = check_axis_line(path, header[4], h.names.size(), c.warnings); !ok) {
    return ok.error();
  }
  c.source_path = path;
  c.format = "trc";
  c.rate_hz = h.rate_hz;
  c.up = UpAxis::kY;  // OpenSim's convention; the file does not say
  c.source_units = h.units;
  const std::size_t markers = h.names.size();
  // Reserve from the declared count, capped by what the file could possibly hold.
  const std::size_t reserve =
      std::min<std::size_t>(static_cast<std::size_t>(h.num_frames), bytes->size() / 4 + 1);
  // File marker m goes to c.markers[slot[m]], or nowhere (kSkipped) when the options leave it out.
  std::vector<std::size_t> slot(markers, kSkipped);
  const std::vector<char> keep =
      options.keep_marker ? options.keep_marker.select(h.names) : std::vector<char>(markers, 1);
  for (std::size_t m = 0; m < markers; ++m) {
    if (!keep[m]) continue;
    slot[m] = c.markers.size();
    c.markers.emplace_back();
    c.markers.back().label = h.names[m];
    c.markers.back().xyz.reserve(reserve * 3);
  }

  const RowLayout layout{path, h, slot, c.markers.size()};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::size_t rows = 0;
  std::size_t last_row_line = header[4].number;
  long previous_frame = 0;
  double first_time = 0.0;
  bool warned_time = false;
  bool warned_frame = false;
  Line line;
  std::vector<Field> fields;
  Row row;
  row.xyz.resize(3 * layout.kept);
  row.missing.resize(layout.kept);
  // The up axis is judged on every marker of up to kUpSampleFrames rows spread over the declared
  // frames, whatever the options keep, so an analysis read and a full read agree.
  AxisExtents extents;
  const std::size_t up_step =
      std::max<std::size_t>(1, static_cast<std::size_t>(h.num_frames) / kUpSampleFrames);
  std::vector<std::array<float, 3>> up_frame(markers);
  while (cursor.next(line)) {
    if (text::is_blank(line.text)) continue;
    if (!parse_plain_row(line.text, layout, row)) {
      if (auto ok = parse_checked_row(line, layout, fields, row); !ok) return ok.error();
    }
    if (rows % up_step == 0) {
      text::split_on_into(line.text, '\t', fields);
      for (std::size_t m = 0; m < markers; ++m) {
        for (std::size_t a = 0; a < 3; ++a) {
          const std::size_t k = 2 + 3 * m + a;
          const text::Number v =
              k < fields.size() ? text::parse_number(fields[k].text) : text::Number{};
          up_frame[m][a] =
              v.status == NumberStatus::kOk ? static_cast<float>(v.value * h.metres_per_unit) : nan;
        }
      }
      add_frame_extents(up_frame, extents);
    }
    if (rows == 0) {
      c.first_frame = row.frame;
      first_time = row.time;
    } else {
      if (row.frame != previous_frame + 1 && !warned_frame) {
        c.warnings.push_back(text::at_line(line.number) + ": Frame# " + std::to_string(row.frame) +
                             " does not follow " + std::to_string(previous_frame));
        warned_frame = true;
      }
      const double expected_time = first_time + static_cast<double>(rows) / h.rate_hz;
      if (std::abs(row.time - expected_time) > 0.5 / h.rate_hz && !warned_time) {
        c.warnings.push_back(
            text::at_line(line.number) + ": Time " + std::string(text::trim(row.time_text)) +
            " disagrees with DataRate (expected " + std::to_string(expected_time) + ")");
        warned_time = true;
      }
    }
    previous_frame = row.frame;
    for (std::size_t k = 0; k < layout.kept; ++k) {
      auto& out = c.markers[k].xyz;
      for (std::size_t a = 0; a < 3; ++a) {
        out.push_back(row.missing[k] ? nan
                                     : static_cast<float>(row.xyz[3 * k + a] * h.metres_per_unit));
      }
    }
    ++rows;
    last_row_line = line.number;
  }
  // Writers leave NumFrames at what they meant to write (abdbonepin.trc: 3514 for 1991 rows, every
  // row whole): the rows are what the file holds. A row cut short is still an error above.
  if (static_cast<long>(rows) != h.num_frames) {
    c.warnings.push_back("NumFrames says " + std::to_string(h.num_frames) + " but the file has " +
                         std::to_string(rows) + " data rows (the last at line " +
                         std::to_string(last_row_line) + "); read " + std::to_string(rows));
  }
  c.frames = rows;
  // OpenSim writes Y up; Vicon and Cortex exports keep their lab's Z up (the file says neither).
  c.up = choose_up_axis(std::move(extents), UpAxis::kY, "a TRC file does not say which axis is up",
                        c.warnings);
  return c;
}

}  // namespace holostep::io
