// read_trc against tests/fixtures/text_reference.json (tests/tools/text_reference.py, plain
// split() and the Units header with numpy).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/io/readers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

using nlohmann::json;

TEST(TrcNumpyReference, MarkerPositionsAgreeWithin0p1Millimetre) {
  std::ifstream in(test::source_path("tests/fixtures/text_reference.json"));
  ASSERT_TRUE(in.good()) << "tests/fixtures/text_reference.json missing";
  const json ref = json::parse(in);
  ASSERT_FALSE(ref["trc"].empty());
  std::size_t compared = 0;
  double worst = 0.0;
  for (const json& file : ref["trc"]) {
    const std::string rel = file["file"];
    HOLOSTEP_SHARED_FILE(path, rel);
    const auto r = read_trc(path);
    ASSERT_TRUE(r.ok()) << r.error().message();
    const Capture& c = r.value();
    EXPECT_EQ(c.frames, file["frames"].get<std::size_t>());
    for (const json& p : file["points"]) {
      const std::string marker = p["marker"];
      const std::size_t f = p["frame"];
      const Trajectory* t = c.find_marker(marker);
      ASSERT_NE(t, nullptr) << marker;
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, std::abs(t->xyz[3 * f + k] - p["position_m"][k].get<double>()));
        EXPECT_NEAR(t->xyz[3 * f + k], p["position_m"][k].get<double>(), 1e-4)
            << marker << " frame " << f;
      }
      ++compared;
    }
  }
  std::printf("max |C++ - numpy| = %.3g m over %zu points\n", worst, compared);
  EXPECT_GE(compared, 6u);
}

}  // namespace
}  // namespace holostep::io
