#include "analysis/io/text_scan.h"

#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace holostep::io::text {

Result<std::string> load_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return ReadError{path, "", std::string("cannot open file: ") + std::strerror(errno)};
  const std::streamoff size = in.tellg();
  if (size < 0) return ReadError{path, "", "cannot determine the file size"};
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  // One bulk read: istreambuf_iterator copies byte by byte and is several times slower.
  if (!in.read(bytes.data(), size)) return ReadError{path, "", "read failed"};
  return bytes;
}

bool LineCursor::next(Line& line) {
  if (pos_ >= content_.size()) return false;
  const std::size_t end = content_.find('\n', pos_);
  std::string_view text;
  if (end == std::string_view::npos) {
    text = content_.substr(pos_);
    pos_ = content_.size();
    ended_without_newline_ = true;
  } else {
    text = content_.substr(pos_, end - pos_);
    pos_ = end + 1;
  }
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  line.text = text;
  line.number = ++number_;
  return true;
}

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

bool is_blank(std::string_view s) { return trim(s).empty(); }

namespace {

// Eight bytes at a time: a table row is mostly short fields, and one library search per field
// costs more than the scan itself.
constexpr std::uint64_t kOnes = 0x0101010101010101ULL;
constexpr std::uint64_t kLow7 = 0x7F7F7F7F7F7F7F7FULL;
constexpr std::uint64_t kHigh = 0x8080808080808080ULL;

std::uint64_t load8(const char* p) {
  std::uint64_t word;
  std::memcpy(&word, p, 8);
  if constexpr (std::endian::native == std::endian::big) word = __builtin_bswap64(word);
  return word;
}

// The top bit of every byte of `word` that equals the byte repeated in `pattern`; exact per byte
// (no borrow crosses bytes in this form). Byte i of the input is bit 8 i + 7.
std::uint64_t byte_hits(std::uint64_t word, std::uint64_t pattern) {
  const std::uint64_t x = word ^ pattern;
  return ~(((x & kLow7) + kLow7) | x | kLow7);
}

}  // namespace

std::size_t find_byte(std::string_view s, std::size_t from, char c) {
  const std::uint64_t pattern = kOnes * static_cast<unsigned char>(c);
  const char* data = s.data();
  const std::size_t n = s.size();
  std::size_t i = from;
  for (; i + 8 <= n; i += 8) {
    const std::uint64_t hits = byte_hits(load8(data + i), pattern);
    if (hits != 0) return i + static_cast<std::size_t>(std::countr_zero(hits)) / 8;
  }
  for (; i < n; ++i) {
    if (data[i] == c) return i;
  }
  return std::string_view::npos;
}

bool skip_tokens(std::string_view s, std::size_t& pos, std::size_t count) {
  // pos is on a token's first byte: the first of the count + 1 token starts to reach. A token
  // starts where a non-blank byte follows a blank one (or the position itself).
  std::size_t need = count + 1;
  const char* data = s.data();
  const std::size_t n = s.size();
  std::size_t i = pos;
  bool previous_nonblank = false;
  for (; i + 8 <= n; i += 8) {
    const std::uint64_t word = load8(data + i);
    const std::uint64_t blank = byte_hits(word, kOnes * ' ') | byte_hits(word, kOnes * '\t') |
                                byte_hits(word, kOnes * '\r');
    const std::uint64_t nonblank = ~blank & kHigh;
    const std::uint64_t before = (nonblank << 8) | (previous_nonblank ? 0x80U : 0U);
    std::uint64_t starts = nonblank & ~before;
    // One flag per byte, in its top bit: the multiplication sums the bytes into the top one (no
    // popcount instruction in baseline x86-64; the library call cost more than the rest).
    const auto found = static_cast<std::size_t>(((starts >> 7) * kOnes) >> 56);
    if (found >= need) {
      for (std::size_t k = 1; k < need; ++k) starts &= starts - 1;
      pos = i + static_cast<std::size_t>(std::countr_zero(starts)) / 8;
      return true;
    }
    need -= found;
    previous_nonblank = (nonblank >> 63) != 0;
  }
  for (; i < n; ++i) {
    const bool nonblank = data[i] != ' ' && data[i] != '\t' && data[i] != '\r';
    if (nonblank && !previous_nonblank && --need == 0) {
      pos = i;
      return true;
    }
    previous_nonblank = nonblank;
  }
  pos = n;
  return need == 1;
}

void split_on_into(std::string_view line, char separator, std::vector<Field>& fields) {
  fields.clear();
  const std::uint64_t pattern = kOnes * static_cast<unsigned char>(separator);
  const char* data = line.data();
  const std::size_t n = line.size();
  std::size_t start = 0;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    for (std::uint64_t hits = byte_hits(load8(data + i), pattern); hits != 0; hits &= hits - 1) {
      const std::size_t at = i + static_cast<std::size_t>(std::countr_zero(hits)) / 8;
      fields.push_back({line.substr(start, at - start), start + 1});
      start = at + 1;
    }
  }
  for (; i < n; ++i) {
    if (data[i] == separator) {
      fields.push_back({line.substr(start, i - start), start + 1});
      start = i + 1;
    }
  }
  fields.push_back({line.substr(start), start + 1});
}

std::vector<Field> split_on(std::string_view line, char separator) {
  std::vector<Field> fields;
  split_on_into(line, separator, fields);
  return fields;
}

std::vector<Field> split_whitespace(std::string_view line) {
  std::vector<Field> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    fields.push_back({line.substr(start, i - start), start + 1});
  }
  return fields;
}

bool detail::parse_fixed_point_by_digit(std::string_view t, std::size_t& pos, double& value) {
  std::size_t i = pos;
  const bool negative = i < t.size() && t[i] == '-';
  if (negative) ++i;
  std::uint64_t m = 0;
  int digits = 0;  // significant digits so far (leading zeros excluded)
  const std::size_t int_start = i;
  for (; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i) {
    m = m * 10 + static_cast<std::uint64_t>(t[i] - '0');
    if (m != 0) ++digits;
  }
  if (i == int_start) return false;
  int fraction = 0;
  if (i < t.size() && t[i] == '.') {
    ++i;
    const std::size_t frac_start = i;
    for (; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i) {
      m = m * 10 + static_cast<std::uint64_t>(t[i] - '0');
      if (m != 0) ++digits;
      ++fraction;
    }
    if (i == frac_start) return false;
  }
  if (digits > 15 || fraction > 22) return false;
  // A letter, sign or second dot right after is not the end of this number ("1.5e3", "1.2.3").
  if (i < t.size() && t[i] != ' ' && t[i] != '\t' && t[i] != '\r') return false;
  const double magnitude = static_cast<double>(m) / detail::kPow10[fraction];
  value = negative ? -magnitude : magnitude;
  pos = i;
  return true;
}

namespace {

// A whole token "<digits>[.<digits>](e|E)[+|-]<digits>" (what exporters write for tiny angles:
// "5.1072e-06") with at most 15 significant digits and a power of ten within +-22 once the
// fraction is folded in: Clinger's fast path again, m * 10^p or m / 10^-p, one correctly rounded
// operation on exact operands, so the double from_chars gives. False for any other token.
bool parse_exponent_form(std::string_view t, double& value) {
  const char* p = t.data();
  const char* end = t.data() + t.size();
  detail::Mantissa d;
  if (!detail::take_mantissa(p, end, d)) return false;
  if (d.int_digits + d.fraction > 19 || d.m >= 1000000000000000ULL) return false;
  if (p == end || (*p != 'e' && *p != 'E')) return false;
  ++p;
  const bool negative_exponent = p != end && *p == '-';
  if (p != end && (*p == '-' || *p == '+')) ++p;
  std::uint64_t e = 0;
  const std::size_t exponent_digits = detail::take_digits(p, end, e);
  if (exponent_digits == 0 || exponent_digits > 4 || p + exponent_digits != end) return false;
  const long power = (negative_exponent ? -static_cast<long>(e) : static_cast<long>(e)) -
                     static_cast<long>(d.fraction);
  if (power < -22 || power > 22) return false;
  const auto mantissa = static_cast<double>(d.m);
  const double magnitude =
      power >= 0 ? mantissa * detail::kPow10[power] : mantissa / detail::kPow10[-power];
  value = d.negative ? -magnitude : magnitude;
  return true;
}

}  // namespace

Number parse_number(std::string_view token) {
  token = trim(token);
  if (token.empty()) return {NumberStatus::kEmpty, 0.0};
  // from_chars rejects a leading '+', which some exporters write; "+-1" must still fail.
  if (token.front() == '+') {
    token.remove_prefix(1);
    if (token.empty() || token.front() == '-' || token.front() == '+') {
      return {NumberStatus::kNotANumber, 0.0};
    }
  }
  double value = 0.0;
  std::size_t end = 0;
  if (parse_fixed_point_at(token, end, value) && end == token.size()) {
    return {NumberStatus::kOk, value};
  }
  if (parse_exponent_form(token, value)) return {NumberStatus::kOk, value};
  const char* first = token.data();
  const char* last = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
  // Out-of-range magnitudes (1e999) are not a coordinate anyone meant; report them as non-finite.
  if (ec == std::errc::result_out_of_range && ptr == last) return {NumberStatus::kNotFinite, 0.0};
  if (ec != std::errc() || ptr != last) return {NumberStatus::kNotANumber, 0.0};
  if (!std::isfinite(value)) return {NumberStatus::kNotFinite, value};
  return {NumberStatus::kOk, value};
}

std::optional<long> parse_integer(std::string_view token) {
  token = trim(token);
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return std::nullopt;
  long value = 0;
  const char* last = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), last, value);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return value;
}

std::string at_line(std::size_t line) { return "line " + std::to_string(line); }

std::string at_line_column(std::size_t line, std::size_t column) {
  return at_line(line) + ", column " + std::to_string(column);
}

std::string quote(std::string_view token) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    out += (c < 0x20 || c >= 0x7f) ? '?' : static_cast<char>(c);
  }
  if (token.size() > kMax) out += "...";
  return out + "'";
}

ReadError number_error(const std::string& path, std::size_t line, const Field& field,
                       NumberStatus status, const std::string& what) {
  std::string reason;
  switch (status) {
    case NumberStatus::kEmpty:
      reason = what + " is empty";
      break;
    case NumberStatus::kNotFinite:
      reason = what + " is not a finite number (" + quote(trim(field.text)) + ")";
      break;
    default:
      reason =
          "non-numeric text " + quote(trim(field.text)) + " where " + what + " should be a number";
  }
  return ReadError{path, at_line_column(line, field.column), reason};
}

}  // namespace holostep::io::text
