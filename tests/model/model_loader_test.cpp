// The runtime loader: the built-in default model loads; every kind of bad file is refused with a
// message naming the JSON field and the reason; nothing throws.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "runtime/model/model_loader.h"
#include "tests/model/prior_model_doc.h"
#include "tests/support/shared_data.h"

namespace holostep::runtime {
namespace {

using nlohmann::json;

json default_doc() { return test::prior_model_doc(); }

ModelError load_error(const json& doc) {
  auto m = load_model_buffer(doc.dump(), "test.json");
  EXPECT_FALSE(m.ok());
  return m.ok() ? ModelError{} : m.error();
}

TEST(ModelLoader, DefaultModelLoads) {
  auto m = load_default_model();
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_EQ(m.value()->provenance().holostep_version.empty(), false);
  // Loaded once and shared.
  EXPECT_EQ(load_default_model().value().get(), m.value().get());
}

TEST(ModelLoader, FileAndBufferGiveTheSameModel) {
  const std::string dir = test::temp_dir("model_loader");
  const std::string path = dir + "/m.json";
  std::ofstream(path) << default_model_json();
  // (the built-in default model, whatever it holds)
  auto a = load_model_file(path);
  ASSERT_TRUE(a.ok()) << a.error().message();
  auto b = load_model_buffer(default_model_json());
  ASSERT_TRUE(b.ok());
  const ModelTarget t{0.1, 0.2, 90.0};
  EXPECT_EQ(predict_p_left(*a.value(), kPopulation, t), predict_p_left(*b.value(), kPopulation, t));
}

TEST(ModelLoader, MissingFileIsNamed) {
  auto m = load_model_file("/nonexistent/dir/model.json");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().file, "/nonexistent/dir/model.json");
  EXPECT_NE(m.error().reason.find("cannot be opened"), std::string::npos);
}

TEST(ModelLoader, NotJson) {
  auto m = load_model_buffer("{\"schema\": \"holostep.model/1\",", "x.json");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().reason.rfind("not valid JSON", 0), 0u) << m.error().reason;
  EXPECT_EQ(m.error().file, "x.json");
}

TEST(ModelLoader, WrongSchemaIsRefused) {
  json d = default_doc();
  d["schema"] = "holostep.model/2";
  const ModelError e = load_error(d);
  EXPECT_EQ(e.field, "schema");
  EXPECT_NE(e.message().find("holostep.model/2"), std::string::npos);
  d["schema"] = "holostep.take/1";
  EXPECT_EQ(load_error(d).field, "schema");
}

TEST(ModelLoader, MissingFieldIsNamed) {
  json d = default_doc();
  d["population"]["step_count"].erase("predictor");
  const ModelError e = load_error(d);
  EXPECT_EQ(e.field, "population.step_count.predictor");
  EXPECT_EQ(e.reason, "missing");
  EXPECT_NE(e.message().find("test.json: field population.step_count.predictor: missing"),
            std::string::npos);
}

TEST(ModelLoader, NonFiniteNumberIsRefused) {
  json d = default_doc();
  // JSON has no NaN; an overflowing literal or a NaN token is how a non-finite number reaches a
  // file, and the parser refuses both, naming the place.
  std::string text = d.dump();
  const std::string key = "\"turn_in_place_bh\":0.1";
  ASSERT_NE(text.find(key), std::string::npos);
  for (const char* bad : {"1e999", "NaN", "-Infinity"}) {
    std::string t = text;
    t.replace(t.find(key), key.size(), std::string("\"turn_in_place_bh\":") + bad);
    auto m = load_model_buffer(t, "inf.json");
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().reason.find("not valid JSON"), std::string::npos);
    const bool placed = m.error().reason.find("column") != std::string::npos ||
                        m.error().reason.find(bad) != std::string::npos;
    EXPECT_TRUE(placed) << m.error().reason;
  }
  // A null where a number belongs (what some writers make of NaN).
  d["population"]["strategy"]["turn_in_place_bh"] = nullptr;
  const ModelError e = load_error(d);
  EXPECT_EQ(e.field, "population.strategy.turn_in_place_bh");
  EXPECT_EQ(e.reason, "not a number");
}

TEST(ModelLoader, OutOfRangeValueIsRefused) {
  json d = default_doc();
  d["population"]["strategy"]["turn_in_place_bh"] = -0.5;
  const ModelError e = load_error(d);
  EXPECT_EQ(e.field, "population.strategy.turn_in_place_bh");
  EXPECT_NE(e.reason.find("below 0"), std::string::npos);
  d = default_doc();
  d["population"]["coverage"]["ring_outer_bh"] = {0.3, 0.2};
  EXPECT_EQ(load_error(d).field, "population.coverage.ring_outer_bh[1]");
  d = default_doc();
  d["population"]["step_statistics"]["swing_s"] = {
      {"count", 3}, {"q", {0.1, 0.2, 0.3, 0.4, 0.5, 0.4, 0.7, 0.8, 0.9}}};
  EXPECT_EQ(load_error(d).field, "population.step_statistics.swing_s.q[5]");
}

TEST(ModelLoader, UnknownTermAndKindAreRefused) {
  json d = default_doc();
  d["population"]["starting_foot"]["predictor"] = {
      {"kind", "logistic"}, {"terms", {"1", "dz"}}, {"coef", {0.1, 0.2}}};
  ModelError e = load_error(d);
  EXPECT_EQ(e.field, "population.starting_foot.predictor.terms[1]");
  EXPECT_NE(e.reason.find("unknown term 'dz'"), std::string::npos);
  d["population"]["starting_foot"]["predictor"] = {{"kind", "neural"}};
  EXPECT_EQ(load_error(d).field, "population.starting_foot.predictor.kind");
  d["population"]["starting_foot"]["predictor"] = {
      {"kind", "logistic"}, {"terms", {"1", "dx"}}, {"coef", {0.1}}};
  EXPECT_EQ(load_error(d).field, "population.starting_foot.predictor.coef");
}

TEST(ModelLoader, ProbabilitiesMustSumToOne) {
  json d = default_doc();
  json bins = json::array();
  for (int b = 0; b < 8; ++b) bins.push_back({{"p", {{"2", 0.5}, {"3", 0.5}}}});
  bins[3]["p"]["3"] = 0.3;
  d["population"]["step_count"]["predictor"] = {{"kind", "per_bin"}, {"bins", bins}};
  const ModelError e = load_error(d);
  EXPECT_EQ(e.field, "population.step_count.predictor.bins[3].p");
  EXPECT_NE(e.reason.find("sum to 0.8"), std::string::npos);
}

TEST(ModelLoader, BadGridsAreRefused) {
  json d = default_doc();
  json g = {{"dx0_bh", 0.0}, {"dy0_bh", 0.0},    {"step_bh", 0.1}, {"nx", 2},
            {"ny", 1},       {"gamma_nodes", 2}, {"unit", 0.001},  {"values", {500, 500, 500}}};
  d["population"]["starting_foot"]["predictor"] = {{"kind", "grid"}, {"grid", g}};
  ModelError e = load_error(d);
  EXPECT_EQ(e.field, "population.starting_foot.predictor.grid.values");
  EXPECT_NE(e.reason.find("expected 4"), std::string::npos) << e.reason;
  g["values"] = {500, 500, 500, 1500};
  d["population"]["starting_foot"]["predictor"]["grid"] = g;
  EXPECT_EQ(load_error(d).field, "population.starting_foot.predictor.grid.values[3]");
  // A distribution's node needs some weight.
  g["values"] = {1, 0, 0, 0, 3, 1, 0, 2};
  d["population"]["starting_foot"]["predictor"] = {{"kind", "prior"}};
  d["population"]["step_count"]["predictor"] = {{"kind", "grid"}, {"counts", {2, 3}}, {"grid", g}};
  e = load_error(d);
  EXPECT_EQ(e.field, "population.step_count.predictor.grid.values");
  EXPECT_NE(e.reason.find("node 1 has no weight"), std::string::npos) << e.reason;
  g["nx"] = 1000;
  d["population"]["step_count"]["predictor"]["grid"] = g;
  EXPECT_EQ(load_error(d).field, "population.step_count.predictor.grid.nx");
}

TEST(ModelLoader, BinsAreFixedByTheFormat) {
  json d = default_doc();
  d["gamma_bin_centres_deg"][2] = 80;
  EXPECT_EQ(load_error(d).field, "gamma_bin_centres_deg[2]");
}

TEST(ModelLoader, SubjectsInheritMissingHeads) {
  json d = default_doc();
  d["population"]["strategy"]["turn_in_place_bh"] = 0.2;
  d["subjects"] = json::array({{{"id", "s1"}, {"episodes", 3}}});
  auto m = load_model_buffer(d.dump());
  ASSERT_TRUE(m.ok()) << m.error().message();
  ASSERT_EQ(m.value()->subject_count(), 1);
  EXPECT_EQ(find_subject(*m.value(), "s1"), 0);
  EXPECT_EQ(find_subject(*m.value(), "nobody"), kPopulation);
  EXPECT_EQ(m.value()->sub_model(0).strategy.turn_in_place_bh, 0.2);
  EXPECT_EQ(m.value()->sub_model(0).episodes, 3);
  d["subjects"].push_back({{"id", "s1"}, {"episodes", 1}});
  EXPECT_EQ(load_error(d).field, "subjects[1].id");
}

TEST(ModelLoader, ExemplarsAreDecodedInTheirUnits) {
  json d = default_doc();
  d["exemplars"]["subjects"] = {"s"};
  // take, subject, dx, dy, gamma, foot, strategy, rest, moves, first_lift, settle
  d["exemplars"]["items"] = json::array({{"t1",
                                          0,
                                          100,
                                          200,
                                          900,
                                          1,
                                          1,
                                          {-80, 0, 0, 80, 0, 0},
                                          {{1, 100, 150, 450, 40, 80}},
                                          35,
                                          30}});
  auto m = load_model_buffer(d.dump());
  ASSERT_TRUE(m.ok()) << m.error().message();
  ASSERT_EQ(exemplars(*m.value()).size(), 1u);
  const Exemplar& e = exemplars(*m.value())[0];
  EXPECT_NEAR(e.target.dx_bh, 0.1, 1e-12);
  EXPECT_NEAR(e.target.gamma_deg, 90.0, 1e-9);
  EXPECT_EQ(e.starting_foot, Foot::kRight);
  EXPECT_EQ(e.step_count, 1);
  EXPECT_NEAR(e.footprints[0].heading_rad, 45.0 * 3.14159265358979 / 180.0, 1e-6);
  EXPECT_NEAR(e.footprints[0].land_s, 0.8f, 1e-6);
  EXPECT_NEAR(e.first_lift_s, 0.35f, 1e-6);
  EXPECT_EQ(m.value()->exemplar_take(0), "t1");
  EXPECT_EQ(m.value()->exemplar_subject(0), "s");
  d["exemplars"]["items"][0][8][0][5] = 30;  // lands before it lifts
  EXPECT_EQ(load_error(d).field, "exemplars.items[0][8][0][5]");
  d["exemplars"]["items"][0][8] = json::array();
  EXPECT_EQ(load_error(d).field, "exemplars.items[0][8]");
  d["exemplars"]["items"][0][1] = 3;  // no such subject
  EXPECT_EQ(load_error(d).field, "exemplars.items[0][1]");
  d["exemplars"]["layout"] = "take, foot";
  EXPECT_EQ(load_error(d).field, "exemplars.layout");
}

TEST(ModelLoader, GarbageNeverThrows) {
  const char* cases[] = {
      "",
      "null",
      "[]",
      "{}",
      "1",
      "\"x\"",
      "{\"schema\":1}",
      "{\"schema\":\"holostep.model/1\",\"provenance\":[]}",
      "{\"a\":[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]}"};
  for (const char* c : cases) {
    auto m = load_model_buffer(c, "g");
    EXPECT_FALSE(m.ok()) << c;
  }
}

}  // namespace
}  // namespace holostep::runtime
