// read_trc against tests/fixtures/text_reference.json (tests/tools/text_reference.py: an
// independent numpy TRC reader that follows OpenSim's TRCFileAdapter rules), on the dev take and
// every TRC of ../shared/data/opensim-trc-corpus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/io/readers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

using nlohmann::json;

TEST(TrcNumpyReference, MarkerPositionsAgreeWithinFloatPrecision) {
  std::ifstream in(test::source_path("tests/fixtures/text_reference.json"));
  ASSERT_TRUE(in.good()) << "tests/fixtures/text_reference.json missing";
  const json ref = json::parse(in);
  ASSERT_FALSE(ref["trc"].empty());
  std::size_t compared = 0;
  std::size_t files = 0;
  double worst = 0.0;
  for (const json& file : ref["trc"]) {
    const std::string rel = file["file"];
    SCOPED_TRACE(rel);
    HOLOSTEP_SHARED_FILE(path, rel);
    const auto r = read_trc(path);
    ASSERT_TRUE(r.ok()) << r.error().message();
    const Capture& c = r.value();
    ++files;
    EXPECT_EQ(c.frames, file["frames"].get<std::size_t>());
    if (file.contains("markers")) {
      std::vector<std::string> labels;
      for (const auto& m : c.markers) labels.push_back(m.label);
      EXPECT_EQ(labels, file["markers"].get<std::vector<std::string>>());
      EXPECT_DOUBLE_EQ(c.rate_hz, file["rate_hz"].get<double>());
      std::size_t missing = 0;
      for (const auto& m : c.markers) {
        for (std::size_t f = 0; f < m.frames(); ++f) missing += m.valid(f) ? 0 : 1;
      }
      EXPECT_EQ(missing, file["missing_samples"].get<std::size_t>());
    }
    for (const json& p : file["points"]) {
      const std::string marker = p["marker"];
      const std::size_t f = p["frame"];
      const Trajectory* t = c.find_marker(marker);
      ASSERT_NE(t, nullptr) << marker;
      ASSERT_LT(f, t->frames());
      if (p["position_m"].is_null()) {
        EXPECT_FALSE(t->valid(f)) << marker << " frame " << f << " should be missing";
        continue;
      }
      ASSERT_TRUE(t->valid(f)) << marker << " frame " << f;
      for (int k = 0; k < 3; ++k) {
        const double want = p["position_m"][k].get<double>();
        worst = std::max(worst, std::abs(t->xyz[3 * f + k] - want));
        // Capture stores float; the text's last digit is finer than that.
        EXPECT_NEAR(t->xyz[3 * f + k], want, 1e-9 + 1.2e-7 * std::abs(want))
            << marker << " frame " << f;
      }
      ++compared;
    }
  }
  std::printf("max |C++ - numpy| = %.3g m over %zu points of %zu files\n", worst, compared, files);
  EXPECT_GE(compared, 6u);
}

TEST(TrcNumpyReference, CoversEveryTrcOfTheOpenSimCorpus) {
  HOLOSTEP_SHARED_FILE(source, "opensim-trc-corpus/SOURCE.md");
  std::ifstream in(test::source_path("tests/fixtures/text_reference.json"));
  const json ref = json::parse(in);
  std::vector<std::string> covered;
  for (const json& file : ref["trc"]) covered.push_back(file["file"]);
  std::size_t n = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(source).parent_path())) {
    if (e.path().extension() != ".trc") continue;
    ++n;
    const std::string rel = "opensim-trc-corpus/" + e.path().filename().string();
    EXPECT_NE(std::find(covered.begin(), covered.end(), rel), covered.end())
        << rel << " is not in tests/fixtures/text_reference.json (run text_reference.py)";
  }
  EXPECT_EQ(n, 8u) << "SOURCE.md lists 8 TRC files";
}

}  // namespace
}  // namespace holostep::io
