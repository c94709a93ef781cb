// read_mot against tests/fixtures/text_reference.json (tests/tools/text_reference.py).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/io/readers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

using nlohmann::json;

TEST(MotNumpyReference, ColumnValuesAndRateAgree) {
  std::ifstream in(test::source_path("tests/fixtures/text_reference.json"));
  ASSERT_TRUE(in.good()) << "tests/fixtures/text_reference.json missing";
  const json ref = json::parse(in);
  ASSERT_FALSE(ref["mot"].empty());
  for (const json& file : ref["mot"]) {
    const std::string rel = file["file"];
    HOLOSTEP_SHARED_FILE(path, rel);
    const auto r = read_mot(path);
    ASSERT_TRUE(r.ok()) << r.error().message();
    const Capture& c = r.value();
    EXPECT_EQ(c.frames, file["rows"].get<std::size_t>());
    EXPECT_NEAR(c.rate_hz, file["rate_hz"].get<double>(), 1e-9);
    for (const json& v : file["values"]) {
      const std::string column = v["column"];
      const AnalogChannel* a = nullptr;
      for (const auto& ch : c.analogs) {
        if (ch.label == column) a = &ch;
      }
      ASSERT_NE(a, nullptr) << column;
      const double want = v["value"];
      // Stored as float: relative precision 6e-8.
      EXPECT_NEAR(a->values[v["row"].get<std::size_t>()], want,
                  1e-6 * std::max(1.0, std::abs(want)))
          << column;
    }
  }
}

}  // namespace
}  // namespace holostep::io
