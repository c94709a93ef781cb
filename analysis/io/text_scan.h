// Line and number scanning shared by the text readers (TRC, MOT/STO, BVH). Every piece carries its
// 1-based line and column so a reader can say exactly where a file went wrong. Numbers are parsed
// without locale (a German "1,5" never sneaks in as 1) and without partial matches: plain decimal
// forms by Clinger's exact fast path below, anything else by std::from_chars, with the same double.
#pragma once

#include <cstddef>
#include <cstdint>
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
// From `pos` on the first byte of a token of a row of tokens separated by spaces, tabs or CRs:
// moves `pos` past `count` tokens to the first byte of the next one (or to s.size() when the row
// ends there); false (pos at s.size()) when fewer than `count` tokens are left. Eight bytes at a
// time, for skipping the columns a reader does not need.
bool skip_tokens(std::string_view s, std::size_t& pos, std::size_t count);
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

namespace detail {

// Clinger's fast path for the fixed-point numbers text captures are made of ("-20.3817"): with at
// most 15 significant digits the digits form an integer m < 2^53 and the value is m / 10^k with
// k <= 22, two exactly representable doubles, so one IEEE division gives the correctly rounded
// value, the one from_chars gives. parse_number takes exponent forms the same way while the power
// of ten stays within +-22; other forms (long mantissas, ".5", "1.", inf/nan) go to from_chars.
inline constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                    1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                    1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// Appends the run of digits at p[0, end) to m (m = m * 10^run + digits) and returns the run's
// length; m is meaningful only for runs that keep the total within 19 digits (below 2^64).
inline std::size_t take_digits(const char* p, const char* end, std::uint64_t& m) {
  const char* q = p;
  for (; q != end; ++q) {
    const auto d = static_cast<unsigned>(static_cast<unsigned char>(*q)) - '0';
    if (d > 9) break;
    m = m * 10 + d;
  }
  return static_cast<std::size_t>(q - p);
}

// "[-]digits[.digits]" at p: every digit in one integer m (meaningful for at most 19 digits), how
// many before and after the '.', and p moved past them. False when no digit precedes the '.'.
struct Mantissa {
  std::uint64_t m = 0;
  std::size_t int_digits = 0;
  std::size_t fraction = 0;
  bool negative = false;
  bool dot = false;
};
inline bool take_mantissa(const char*& p, const char* end, Mantissa& out) {
  out.negative = p != end && *p == '-';
  if (out.negative) ++p;
  out.int_digits = take_digits(p, end, out.m);
  if (out.int_digits == 0) return false;
  p += out.int_digits;
  out.dot = p != end && *p == '.';
  if (out.dot) {
    ++p;
    out.fraction = take_digits(p, end, out.m);
    p += out.fraction;
  }
  return true;
}

// The same rule one digit at a time, counting significant digits as it goes, for numbers of more
// than 19 digits, where the 64-bit integer of the loop above overflows.
bool parse_fixed_point_by_digit(std::string_view t, std::size_t& pos, double& value);

}  // namespace detail

// Inline: the text readers call it once per number of every row, and the call itself cost a
// fifth of it.
inline bool parse_fixed_point_at(std::string_view t, std::size_t& pos, double& value) {
  const char* p = t.data() + pos;
  const char* end = t.data() + t.size();
  detail::Mantissa d;
  if (!detail::take_mantissa(p, end, d) || (d.dot && d.fraction == 0)) return false;
  if (d.int_digits + d.fraction > 19) return detail::parse_fixed_point_by_digit(t, pos, value);
  // With at most 19 digits m is exact, and its decimal length is the count of significant digits
  // (leading zeros excluded, trailing ones included): at most 15 means m < 10^15.
  if (d.m >= 1000000000000000ULL) return false;
  // A letter, sign or second dot right after is not the end of this number ("1.5e3", "1.2.3").
  if (p != end && *p != ' ' && *p != '\t' && *p != '\r') return false;
  const double magnitude = static_cast<double>(d.m) / detail::kPow10[d.fraction];
  value = d.negative ? -magnitude : magnitude;
  pos = static_cast<std::size_t>(p - t.data());
  return true;
}

}  // namespace holostep::io::text
