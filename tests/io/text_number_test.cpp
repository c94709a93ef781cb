// text::parse_number's fixed-point fast path against std::from_chars, the reference it must equal
// bit for bit (both are correctly rounded), on the number forms of BVH, TRC and MOT files and on
// the forms that must leave the fast path.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <random>
#include <string>

#include "analysis/io/text_scan.h"

namespace holostep::io::text {
namespace {

double reference(const std::string& s) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_TRUE(ec == std::errc() && ptr == s.data() + s.size()) << s;
  return v;
}

void expect_same(const std::string& s) {
  const Number n = parse_number(s);
  ASSERT_EQ(n.status, NumberStatus::kOk) << s;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(n.value), std::bit_cast<std::uint64_t>(reference(s))) << s;
}

TEST(TextNumber, FixedPointMatchesFromCharsBitForBit) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 200000; ++trial) {
    const int int_digits = 1 + static_cast<int>(rng() % 9);
    const int frac_digits = static_cast<int>(rng() % 12);
    std::string s = (rng() % 2 == 0) ? "-" : "";
    for (int d = 0; d < int_digits; ++d) s += static_cast<char>('0' + rng() % 10);
    if (frac_digits > 0) {
      s += '.';
      for (int d = 0; d < frac_digits; ++d) s += static_cast<char>('0' + rng() % 10);
    }
    expect_same(s);
  }
}

TEST(TextNumber, EdgeFormsMatchFromChars) {
  // Zeros and signs, leading zeros, 15 and 16 significant digits (the fast path's edge), 22 and
  // 23 fraction digits, exponents and long mantissas (from_chars' path).
  for (const char* s :
       {"0", "-0", "0.0000", "-0.0000", "007.250", "-000.000001", "123456789012345",
        "1234567890123456", "9007199254740993", "0.1234567890123456789012",
        "0.00000000000000000000001", "1e5", "-2.5E-3", "17976931348623157e292",
        "4.9406564584124654e-324", "0.30000000000000004", "12345678901234567890.5"}) {
    expect_same(s);
  }
  EXPECT_EQ(parse_number("+1.5").value, 1.5);
  EXPECT_EQ(parse_number(" -3.25\t").value, -3.25);
}

TEST(TextNumber, FixedPointInARowStopsAtTheSpaceOrDeclines) {
  const std::string row = "-20.3817 0.0000\t7 1.5e3 1.2.3";
  std::size_t pos = 0;
  double v = 0.0;
  ASSERT_TRUE(parse_fixed_point_at(row, pos, v));
  EXPECT_EQ(v, -20.3817);
  EXPECT_EQ(pos, 8U);
  pos = 9;
  ASSERT_TRUE(parse_fixed_point_at(row, pos, v));
  EXPECT_EQ(v, 0.0);
  pos = 16;
  ASSERT_TRUE(parse_fixed_point_at(row, pos, v));
  EXPECT_EQ(v, 7.0);
  for (std::size_t at : {std::size_t{18}, std::size_t{24}}) {  // "1.5e3", "1.2.3": not this form
    pos = at;
    EXPECT_FALSE(parse_fixed_point_at(row, pos, v)) << at;
    EXPECT_EQ(pos, at);
  }
}

// Inside a row the parser reads eight bytes at a time; the buffer's last bytes one at a time. Every
// run length, leading zeros, and every kind of byte after the number, against from_chars and
// the rule (at most 15 significant digits and 22 decimals, then a blank or the end).
TEST(TextNumber, FixedPointInsideARowMatchesFromCharsAndTheRule) {
  std::mt19937_64 rng(11);
  const std::string after[] = {"", "\t", " ", "\r", "e5", ".5", "x", "\x80", "/", ":", "-"};
  for (int trial = 0; trial < 100000; ++trial) {
    const int int_digits = 1 + static_cast<int>(rng() % 22);
    const int frac_digits = static_cast<int>(rng() % 26) - 1;  // -1: no '.'
    const int zeros = static_cast<int>(rng() % 4) == 0 ? static_cast<int>(rng() % 20) : 0;
    std::string number = (rng() % 2 == 0) ? "-" : "";
    int significant = 0;
    const auto digit = [&](bool may_lead) {
      const char c = zeros > 0 && may_lead ? '0' : static_cast<char>('0' + rng() % 10);
      if (significant > 0 || c != '0') ++significant;
      number += c;
    };
    for (int d = 0; d < int_digits; ++d) digit(d < zeros);
    if (frac_digits >= 0) {
      number += '.';
      for (int d = 0; d < frac_digits; ++d) digit(int_digits + d < zeros);
    }
    std::string tail = after[rng() % std::size(after)];
    if (tail == ".5" && frac_digits < 0) tail = ".5.";  // ".5" would only extend the number
    std::string row = "7\t";
    row += number;
    row += tail;
    if (rng() % 2 == 1) row += "\t12345678.25";
    const bool ends_here = tail.empty() || tail == "\t" || tail == " " || tail == "\r";
    const bool expected =
        frac_digits != 0 && ends_here && significant <= 15 && std::max(frac_digits, 0) <= 22;
    std::size_t pos = 2;
    double v = 0.0;
    ASSERT_EQ(parse_fixed_point_at(row, pos, v), expected) << row;
    if (!expected) {
      EXPECT_EQ(pos, 2U) << row;
      continue;
    }
    EXPECT_EQ(pos, 2 + number.size()) << row;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(v), std::bit_cast<std::uint64_t>(reference(number)))
        << row;
  }
}

// Exponent forms ("5.1072e-06", as Bandai's BVH writes small angles) take a second fast path
// while the power of ten stays within +-22; they must equal from_chars bit for bit either way.
TEST(TextNumber, ExponentFormsMatchFromCharsBitForBit) {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 200000; ++trial) {
    std::string s = (rng() % 2 == 0) ? "-" : "";
    const int int_digits = 1 + static_cast<int>(rng() % 8);
    const int frac_digits = static_cast<int>(rng() % 12) - 1;  // -1: no '.'
    for (int d = 0; d < int_digits; ++d) s += static_cast<char>('0' + rng() % 10);
    if (frac_digits >= 0) {
      s += '.';
      for (int d = 0; d < frac_digits; ++d) s += static_cast<char>('0' + rng() % 10);
    }
    s += (rng() % 2 == 0) ? 'e' : 'E';
    const int sign = static_cast<int>(rng() % 3);
    if (sign == 1) s += '-';
    if (sign == 2) s += '+';
    s += std::to_string(rng() % 40);
    expect_same(s);
  }
  for (const char* s : {"5.1072e-06", "-1.3905e-06", "1e22", "1e23", "1e-22", "1e-23", "1.e5",
                        "0e0", "-0.0e5", "123456789012345e7", "1234567890123456e-3", "1e0005",
                        "9007199254740993e0", "4.9406564584124654e-324"}) {
    expect_same(s);
  }
  for (const char* s : {"1e", "1e+", "e5", "1e5.0", "1e-5e2", "1ee5", "1e5 x"}) {
    EXPECT_EQ(parse_number(s).status, NumberStatus::kNotANumber) << s;
  }
}

TEST(TextNumber, MalformedNumbersAreStillRejected) {
  for (const char* s : {"-", ".", "1.2.3", "--1", "+-1", "1-", "abc", "1,5", "0x10"}) {
    EXPECT_EQ(parse_number(s).status, NumberStatus::kNotANumber) << s;
  }
  EXPECT_EQ(parse_number("").status, NumberStatus::kEmpty);
  EXPECT_EQ(parse_number("1e999").status, NumberStatus::kNotFinite);
  EXPECT_EQ(parse_number("inf").status, NumberStatus::kNotFinite);
}

}  // namespace
}  // namespace holostep::io::text
