#include "analysis/io/bvh_motion.h"

#include <algorithm>
#include <string_view>

namespace holostep::io::bvh {
namespace {

bool next_nonblank(text::LineCursor& cursor, text::Line& line) {
  while (cursor.next(line)) {
    if (!text::is_blank(line.text)) return true;
  }
  return false;
}

// "Frames: 31", "Frames:\t31" and "Frame Time: .0083" all appear; the value is what follows the
// first ':' on a line whose text before the ':' is `label`.
std::optional<text::Field> value_after(std::string_view line, std::string_view label) {
  const std::size_t colon = line.find(':');
  if (colon == std::string_view::npos) return std::nullopt;
  // Collapse internal whitespace so "Frame   Time" still matches.
  std::string key;
  for (const auto& f : text::split_whitespace(line.substr(0, colon))) {
    if (!key.empty()) key += ' ';
    key += f.text;
  }
  if (key != label) return std::nullopt;
  return text::Field{line.substr(colon + 1), colon + 2};
}

// One motion row's values appended straight to `values`, without a field list (most of a BVH
// read is its motion rows). skip_run[c] (null: every channel is wanted) is the number of channels
// from c on that are not wanted: their tokens are skipped together and 0s stored. False, with
// `values` as it was, unless the row is exactly `channels` tokens and every wanted one a valid
// number: the caller then reports what is wrong.
bool parse_row(std::string_view row, std::size_t channels, const std::size_t* skip_run,
               std::vector<double>& values) {
  const std::size_t before = values.size();
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  std::size_t count = 0;
  std::size_t i = 0;
  for (;;) {
    while (i < row.size() && is_space(row[i])) ++i;
    if (i >= row.size()) break;
    if (count == channels) {
      values.resize(before);
      return false;
    }
    if (skip_run != nullptr && skip_run[count] > 0) {
      const std::size_t run = skip_run[count];
      if (!text::skip_tokens(row, i, run)) {
        values.resize(before);
        return false;
      }
      values.resize(values.size() + run);
      count += run;
      continue;
    }
    double v = 0.0;
    if (!text::parse_fixed_point_at(row, i, v)) {  // other forms: the whole token, strictly
      const std::size_t start = i;
      while (i < row.size() && !is_space(row[i])) ++i;
      const text::Number n = text::parse_number(row.substr(start, i - start));
      if (n.status != text::NumberStatus::kOk) {
        values.resize(before);
        return false;
      }
      v = n.value;
    }
    values.push_back(v);
    ++count;
  }
  if (count == channels) return true;
  values.resize(before);
  return false;
}

}  // namespace

Result<Motion> parse_motion(const std::string& path, text::LineCursor& cursor, std::size_t channels,
                            const std::vector<char>& wanted) {
  if (!wanted.empty() && wanted.size() != channels) {
    return ReadError{path, "",
                     "internal: channel mask of " + std::to_string(wanted.size()) + " flags for " +
                         std::to_string(channels) + " channels"};
  }
  const char* wanted_flags = wanted.empty() ? nullptr : wanted.data();
  std::vector<std::size_t> skip_run;
  if (!wanted.empty()) {
    skip_run.assign(channels + 1, 0);
    for (std::size_t c = channels; c-- > 0;) skip_run[c] = wanted[c] != 0 ? 0 : skip_run[c + 1] + 1;
  }
  Motion m;
  m.channels = channels;
  text::Line line;
  if (!next_nonblank(cursor, line)) {
    return ReadError{path, text::at_line(cursor.last_number()),
                     "truncated: file ends after MOTION (no 'Frames:' line)"};
  }
  const auto frames_field = value_after(line.text, "Frames");
  if (!frames_field) {
    return ReadError{path, text::at_line(line.number),
                     "expected 'Frames: <count>' after MOTION, found " + text::quote(line.text)};
  }
  const auto frames = text::parse_integer(frames_field->text);
  if (!frames || *frames < 0) {
    return ReadError{path, text::at_line(line.number),
                     "Frames must be a non-negative integer, found " +
                         text::quote(text::trim(frames_field->text))};
  }
  const std::size_t frames_line = line.number;
  m.frames = static_cast<std::size_t>(*frames);

  if (!next_nonblank(cursor, line)) {
    return ReadError{path, text::at_line(cursor.last_number()),
                     "truncated: file ends before the 'Frame Time:' line"};
  }
  const auto time_field = value_after(line.text, "Frame Time");
  if (!time_field) {
    return ReadError{
        path, text::at_line(line.number),
        "expected 'Frame Time: <seconds>' after Frames, found " + text::quote(line.text)};
  }
  const text::Number t = text::parse_number(time_field->text);
  if (t.status != text::NumberStatus::kOk) {
    return text::number_error(path, line.number, *time_field, t.status, "Frame Time");
  }
  if (t.value <= 0.0) {
    return ReadError{
        path, text::at_line(line.number),
        "Frame Time must be positive, found " + text::quote(text::trim(time_field->text))};
  }
  m.frame_time_s = t.value;

  // The declared count is only a hint for reserve(): a lying header must not allocate terabytes.
  m.values.reserve(std::min<std::size_t>(m.frames, 1u << 20) * channels);
  std::size_t rows = 0;
  std::size_t last_row_line = line.number;
  while (cursor.next(line)) {
    if (text::is_blank(line.text)) continue;
    if (rows >= m.frames) {
      return ReadError{path, text::at_line(line.number),
                       "more motion rows than 'Frames: " + std::to_string(m.frames) + "' (line " +
                           std::to_string(frames_line) + ")"};
    }
    if (parse_row(line.text, channels, skip_run.empty() ? nullptr : skip_run.data(), m.values)) {
      ++rows;
      last_row_line = line.number;
      continue;
    }
    // Not exactly `channels` numbers: the field list says which value is wrong, and where.
    const auto fields = text::split_whitespace(line.text);
    if (fields.size() != channels) {
      const bool cut_off = fields.size() < channels && cursor.ended_without_newline();
      std::string reason = cut_off ? "truncated: file ends inside motion row " : "motion row ";
      reason += std::to_string(rows + 1) + " (frame " + std::to_string(rows) + ") has " +
                std::to_string(fields.size()) + " values, expected " + std::to_string(channels) +
                " (the CHANNELS of the HIERARCHY)";
      if (!cut_off) {
        reason.insert(0, fields.size() < channels ? "too few values: " : "too many values: ");
      }
      return ReadError{path, text::at_line(line.number), reason};
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const text::Field& f = fields[c];
      if (wanted_flags != nullptr && wanted_flags[c] == 0) {
        m.values.push_back(0.0);
        continue;
      }
      const text::Number n = text::parse_number(f.text);
      if (n.status != text::NumberStatus::kOk) {
        return text::number_error(path, line.number, f, n.status,
                                  "a channel value of frame " + std::to_string(rows));
      }
      m.values.push_back(n.value);
    }
    ++rows;
    last_row_line = line.number;
  }
  if (rows != m.frames) {
    return ReadError{path, text::at_line(last_row_line),
                     "Frames count mismatch: 'Frames: " + std::to_string(m.frames) +
                         "' but the file has " + std::to_string(rows) +
                         " motion rows (file ends after this line)"};
  }
  return m;
}

}  // namespace holostep::io::bvh
