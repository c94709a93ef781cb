// The word-at-a-time row scanners of text_scan.h (split_on_into, find_byte, skip_tokens) against
// plain byte-by-byte references, on random rows whose fields and blanks cross the eight-byte
// words at every offset.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "analysis/io/text_scan.h"

namespace holostep::io::text {
namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Token starts of `row` at or after `from`, byte by byte.
std::vector<std::size_t> token_starts(const std::string& row, std::size_t from) {
  std::vector<std::size_t> starts;
  for (std::size_t i = from; i < row.size(); ++i) {
    if (!blank(row[i]) && (i == from || blank(row[i - 1]))) starts.push_back(i);
  }
  return starts;
}

std::string random_row(std::mt19937& rng, const std::string& alphabet, std::size_t length) {
  std::string row;
  for (std::size_t i = 0; i < length; ++i) row += alphabet[rng() % alphabet.size()];
  return row;
}

TEST(TextSplit, SkipTokensMatchesCountingTokenStarts) {
  std::mt19937 rng(5);
  const std::string alphabet = "0123456789.-e  \t\r\x80";
  for (int trial = 0; trial < 20000; ++trial) {
    const std::string row = random_row(rng, alphabet, rng() % 70);
    const std::vector<std::size_t> all = token_starts(row, 0);
    if (all.empty()) continue;
    const std::size_t first = all[rng() % all.size()];
    const std::vector<std::size_t> starts = token_starts(row, first);
    const std::size_t count = rng() % (starts.size() + 2);
    std::size_t pos = first;
    const bool ok = skip_tokens(row, pos, count);
    if (count < starts.size()) {
      ASSERT_TRUE(ok) << row << " from " << first << " count " << count;
      EXPECT_EQ(pos, starts[count]) << row << " from " << first << " count " << count;
    } else {
      EXPECT_EQ(ok, count == starts.size()) << row << " from " << first << " count " << count;
      EXPECT_EQ(pos, row.size()) << row;
    }
  }
}

TEST(TextSplit, SplitOnAndFindByteMatchTheByteByByteScan) {
  std::mt19937 rng(6);
  const std::string alphabet = "ab1.\t\t,\x80";
  std::vector<Field> fields;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::string row = random_row(rng, alphabet, rng() % 60);
    split_on_into(row, '\t', fields);
    std::vector<std::string> expected(1);
    std::vector<std::size_t> columns = {1};
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (row[i] == '\t') {
        expected.emplace_back();
        columns.push_back(i + 2);
      } else {
        expected.back() += row[i];
      }
    }
    ASSERT_EQ(fields.size(), expected.size()) << row;
    for (std::size_t f = 0; f < fields.size(); ++f) {
      EXPECT_EQ(fields[f].text, expected[f]) << row;
      EXPECT_EQ(fields[f].column, columns[f]) << row;
    }
    const std::size_t from = row.empty() ? 0 : rng() % row.size();
    EXPECT_EQ(find_byte(row, from, ','), row.find(',', from)) << row;
  }
}

}  // namespace
}  // namespace holostep::io::text
