// read_bvh against tests/fixtures/text_reference.json, produced by tests/tools/text_reference.py:
// an independent numpy parser with matrix forward kinematics and the SOURCE.md unit factors.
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

json load_reference() {
  std::ifstream in(test::source_path("tests/fixtures/text_reference.json"));
  EXPECT_TRUE(in.good()) << "tests/fixtures/text_reference.json missing";
  return in.good() ? json::parse(in) : json::object();
}

TEST(BvhNumpyReference, JointPositionsAgreeWithin0p1Millimetre) {
  const json ref = load_reference();
  ASSERT_TRUE(ref.contains("bvh"));
  ASSERT_GE(ref["bvh"].size(), 5u);
  std::size_t compared = 0;
  double worst = 0.0;
  for (const json& file : ref["bvh"]) {
    const std::string rel = file["file"];
    HOLOSTEP_SHARED_FILE(path, rel);
    SCOPED_TRACE(rel);
    // Default options: the unit guess must land on the factor SOURCE.md states.
    const auto r = read_bvh(path);
    ASSERT_TRUE(r.ok()) << r.error().message();
    const Capture& c = r.value();
    EXPECT_EQ(c.frames, file["frames"].get<std::size_t>());
    EXPECT_NEAR(c.rate_hz, file["rate_hz"].get<double>(), 1e-9);
    for (const json& p : file["points"]) {
      const std::string joint = p["joint"];
      const std::size_t f = p["frame"];
      const Trajectory* t = c.find_marker(joint);
      ASSERT_NE(t, nullptr) << joint;
      ASSERT_LT(f, t->frames());
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, std::abs(t->xyz[3 * f + k] - p["position_m"][k].get<double>()));
        EXPECT_NEAR(t->xyz[3 * f + k], p["position_m"][k].get<double>(), 1e-4)
            << joint << " frame " << f << " axis " << k;
      }
      ++compared;
    }
  }
  std::printf("max |C++ - numpy| = %.3g m over %zu points\n", worst, compared);
  EXPECT_GE(compared, 25u);
}

}  // namespace
}  // namespace holostep::io
