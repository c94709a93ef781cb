// Line and number scanning shared by the text readers (TRC, MOT/STO, BVH). Every piece carries its
// 1-based line and column so a reader can say exactly where a file went wrong. Numbers are parsed
// with std::from_chars: no locale (a German "1,5" never sneaks in as 1) and no partial matches.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/io/read_error.h"

namespace holostep::io::text {

// The whole file as bytes; text captures are small enough that one read beats streaming.
Result<std::string> load_file(const std::string& path);

struct Line {
  std::string_view text;   // without the line terminator (LF, CRLF or a lone CR before LF)
  std::size_t number = 0;  // 1-based
};

// Walks the lines of a buffer without copying. Mixed CRLF/LF endings (CMU files have both) are
// accepted; a trailing CR is dropped from each line.
class LineCursor {
 public:
  explicit LineCursor(std::string_view content) : content_(content) {}
  // Fills `line` with the next line; false at end of input.
  bool next(Line& line);
  // Line number of the last line returned (0 before the first call).
  std::size_t last_number() const { return number_; }
  // True when the input did not end with a line terminator (the last line was cut off).
  bool ended_without_newline() const { return ended_without_newline_; }

 private:
  std::string_view content_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
  bool ended_without_newline_ = false;
};

std::string_view trim(std::string_view s);  // spaces, tabs, CR
bool is_blank(std::string_view s);

struct Field {
  std::string_view text;   // not trimmed
  std::size_t column = 0;  // 1-based byte column of the field's first character
};

// Splits on every `separator`, keeping empty fields ("a\t\tb" gives three fields).
std::vector<Field> split_on(std::string_view line, char separator);
// The same into `fields` (cleared first), for a reader that splits every row into one vector.
void split_on_into(std::string_view line, char separator, std::vector<Field>& fields);
// Splits on runs of spaces/tabs, dropping empty pieces.
std::vector<Field> split_whitespace(std::string_view line);

enum class NumberStatus { kOk, kEmpty, kNotANumber, kNotFinite };

struct Number {
  NumberStatus status = NumberStatus::kEmpty;
  double value = 0.0;
};

// Strict decimal parse of a whole token (surrounding spaces ignored, one leading '+' allowed).
// "nan"/"inf" parse but come back kNotFinite so callers can reject them with a clear reason.
Number parse_number(std::string_view token);
// The fixed-point number ("-20.3817": optional '-', digits, optional '.' and digits) that starts
// at s[pos], when it has at most 15 significant digits and 22 decimals: `value` is what
// parse_number gives for it and `pos` moves past it. False (pos unchanged) for any other form;
// the caller then takes the token to parse_number. For rows of numbers read in one pass.
bool parse_fixed_point_at(std::string_view s, std::size_t& pos, double& value);
// Position of the first `c` at or after `from`, or npos: for skipping a field of a row without
// parsing it (eight bytes at a time; a library search per short field costs more than that).
std::size_t find_byte(std::string_view s, std::size_t from, char c);
// Whole-token base-10 integer, or nullopt.
std::optional<long> parse_integer(std::string_view token);

// "line 7" / "line 7, column 12" for ReadError::where.
std::string at_line(std::size_t line);
std::string at_line_column(std::size_t line, std::size_t column);
// Token for a message, quoted and shortened so a binary blob does not flood the error.
std::string quote(std::string_view token);

// The ReadError for a token that should have been a finite number (`what` names the value, e.g.
// "x of marker L.Heel"). Call only when parse_number gave kNotANumber or kNotFinite.
ReadError number_error(const std::string& path, std::size_t line, const Field& field,
                       NumberStatus status, const std::string& what);

}  // namespace holostep::io::text
