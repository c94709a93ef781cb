// Truth JSON: schema, and every field carries the in-memory truth.
#include "analysis/synth/truth_json.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/support/shared_data.h"
#include "tests/synth/synth_test_util.h"

namespace holostep::synth {
namespace {

TEST(TruthJson, CarriesTheTruthAndTheGenerationOptions) {
  TakeOptions o;
  o.rate_hz = 120.0;
  o.noise_mm = 0.8;
  o.seed = 99;
  o.gaps = {{"M009", 1.5, 0.2}};
  const SyntheticTake take = test::take_or_die("micro-adjust-end", o);
  const nlohmann::json j = truth_to_json(take.truth, o);
  EXPECT_EQ(j.at("schema"), "holostep.synth-truth/1");
  EXPECT_EQ(j.at("scenario"), "micro-adjust-end");
  EXPECT_EQ(j.at("generator").at("rate_hz"), 120.0);
  EXPECT_EQ(j.at("generator").at("frames"), take.capture.frames);
  EXPECT_EQ(j.at("generator").at("seed"), 99u);
  EXPECT_EQ(j.at("generator").at("noise_mm"), 0.8);
  EXPECT_EQ(j.at("generator").at("layout"), "phasespace19");
  EXPECT_EQ(j.at("generator").at("marker_labels").size(), 19u);
  ASSERT_EQ(j.at("generator").at("gaps").size(), 1u);
  EXPECT_EQ(j.at("generator").at("gaps")[0].at("marker"), "M009");
  EXPECT_EQ(j.at("starting_foot"), "left");
  EXPECT_EQ(j.at("step_count"), take.truth.step_count);
  EXPECT_EQ(j.at("stance_count"), take.truth.stance_count);
  EXPECT_EQ(j.at("micro_adjustments"), 1);
  EXPECT_DOUBLE_EQ(j.at("gamma_deg").get<double>(), take.truth.gamma_deg);
  EXPECT_DOUBLE_EQ(j.at("displacement").at("x_m").get<double>(), take.truth.displacement_m.x);
  EXPECT_DOUBLE_EQ(j.at("pelvis_final").at("heading_deg").get<double>(),
                   rad_to_deg(take.truth.pelvis_final.heading_rad));
  const auto& stances = j.at("stances");
  ASSERT_EQ(stances.size(), take.truth.stances.size());
  for (std::size_t i = 0; i < stances.size(); ++i) {
    const TruthStance& s = take.truth.stances[i];
    EXPECT_EQ(stances[i].at("foot"), to_string(s.foot));
    EXPECT_EQ(stances[i].at("start_s").get<double>(), s.start_s);
    EXPECT_EQ(stances[i].at("end_s").get<double>(), s.end_s);
    EXPECT_EQ(stances[i].at("start_frame"), s.start_frame);
    EXPECT_EQ(stances[i].at("end_frame"), s.end_frame);
    EXPECT_EQ(stances[i].at("merged"), s.merged);
    EXPECT_EQ(stances[i].at("pose").at("x_m").get<double>(), s.pose.x_m);
  }
  ASSERT_EQ(j.at("swings").size(), take.truth.swings.size());
  EXPECT_EQ(j.at("swings").back().at("micro"), true);
  EXPECT_EQ(j.at("swings").back().at("kind"), "step");
}

TEST(TruthJson, IsWrittenAtomicallyAndParsesBack) {
  const SyntheticTake take = test::take_or_die("pivot-turn-180");
  const std::string path = ::holostep::test::temp_dir("synth_truth") + "/truth.json";
  const auto w = write_truth_json(take.truth, TakeOptions{}, path);
  ASSERT_TRUE(w.ok()) << w.error().message();
  std::ifstream in(path);
  ASSERT_TRUE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("scenario"), "pivot-turn-180");
  EXPECT_EQ(j.at("starting_foot"), "right");
  EXPECT_EQ(j.at("gamma_deg").get<double>(), 180.0);
  EXPECT_EQ(j.at("swings")[0].at("kind"), "pivot");

  const auto bad = write_truth_json(take.truth, TakeOptions{}, "/nonexistent-dir/x/truth.json");
  EXPECT_FALSE(bad.ok());
}

}  // namespace
}  // namespace holostep::synth
