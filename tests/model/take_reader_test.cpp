// holostep.take/1 reader: what the analysis writes reads back field for field; a bad file is an
// error naming the path, the field and the reason.
#include "analysis/model/take_reader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/io/readers.h"
#include "analysis/stance/analysis_input.h"
#include "analysis/stance/analyze_take.h"
#include "analysis/stance/take_json.h"
#include "tests/support/shared_data.h"

namespace holostep::model {
namespace {

using nlohmann::json;

stance::Take sample_take() {
  stance::Take t;
  t.name = "sample";
  t.source_path = "/data/sample.c3d";
  t.rate_hz = 480.0;
  t.frames = 1500;
  t.body_height_m = 1.86;
  t.starts_at_rest = true;
  t.ends_at_rest = true;
  auto add = [&](stance::Foot f, double a, double b, double x, double y, double h) {
    stance::Stance s;
    s.foot = f;
    s.start_s = a;
    s.end_s = b;
    s.start_frame = static_cast<std::size_t>(a * 480);
    s.end_frame = static_cast<std::size_t>(b * 480);
    s.pose = {x, y, h};
    t.stances.push_back(s);
  };
  add(stance::Foot::kLeft, 0.0, 1.0, -0.1, 0.0, 0.0);
  add(stance::Foot::kRight, 0.0, 1.4, 0.1, 0.0, 0.0);
  add(stance::Foot::kLeft, 1.3, 3.1, -0.3, 0.2, 0.5);
  add(stance::Foot::kRight, 1.8, 3.1, -0.1, 0.3, 0.6);
  t.starting_foot = stance::Foot::kLeft;
  t.step_count = 2;
  t.final_pelvis = {-0.2, 0.25, 0.55};
  t.dx_m = -0.2;
  t.dy_m = 0.25;
  t.dx_bh = -0.2 / 1.86;
  t.dy_bh = 0.25 / 1.86;
  t.gamma_deg = 31.5;
  t.strategy = stance::Strategy::kShortestPath;
  return t;
}

TEST(TakeReader, ReadsBackWhatTheAnalysisWrites) {
  const stance::Take t = sample_take();
  auto r = parse_take_json(stance::take_to_json(t).dump(1), "a.take.json");
  ASSERT_TRUE(r.ok()) << r.error().message();
  const stance::Take& b = r->take;
  EXPECT_EQ(b.name, "sample");
  EXPECT_EQ(b.body_height_m, 1.86);
  ASSERT_EQ(b.stances.size(), 4u);
  EXPECT_EQ(b.stances[2].foot, stance::Foot::kLeft);
  EXPECT_EQ(b.stances[2].start_s, 1.3);
  EXPECT_EQ(b.stances[3].pose.heading_rad, 0.6);
  EXPECT_EQ(*b.starting_foot, stance::Foot::kLeft);
  EXPECT_EQ(b.step_count, 2);
  EXPECT_EQ(b.dx_bh, t.dx_bh);
  EXPECT_EQ(b.gamma_deg, 31.5);
  EXPECT_EQ(b.strategy, stance::Strategy::kShortestPath);
  EXPECT_FALSE(r->episode.present);
  EXPECT_EQ(r->path, "a.take.json");
}

TEST(TakeReader, EpisodeBlock) {
  json j = stance::take_to_json(sample_take());
  j["episode"] = {{"index", 2},
                  {"count", 3},
                  {"session", "long"},
                  {"motion_start_s", 0.8},
                  {"motion_end_s", 3.0},
                  {"in_range", false},
                  {"out_of_range", "target 0.52 bh is beyond --max-reach 0.4 bh"}};
  auto r = parse_take_json(j.dump(), "e.take.json");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_TRUE(r->episode.present);
  EXPECT_EQ(r->episode.index, 2);
  EXPECT_FALSE(r->episode.in_range);
  EXPECT_EQ(r->episode.motion_start_s, 0.8);
  j["episode"]["out_of_range"] = nullptr;
  auto bad = parse_take_json(j.dump(), "e.take.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().where, "field episode.out_of_range");
}

struct Mutation {
  const char* name;
  void (*apply)(json&);
  const char* where;
  const char* reason_part;
};

TEST(TakeReader, BadFilesNameTheField) {
  const Mutation cases[] = {
      {"schema", [](json& j) { j["schema"] = "holostep.take/2"; }, "field schema", "take/2"},
      {"missing", [](json& j) { j.erase("gamma_deg"); }, "field gamma_deg", "missing"},
      {"nan", [](json& j) { j["target"]["dx_bh"] = nullptr; }, "field target.dx_bh", "NaN"},
      {"stance nan", [](json& j) { j["stances"][2]["y_m"] = nullptr; }, "field stances[2].y_m",
       "null"},
      {"range", [](json& j) { j["gamma_deg"] = 270.0; }, "field gamma_deg", "outside"},
      {"type", [](json& j) { j["step_count"] = "three"; }, "field step_count", "integer"},
      {"foot", [](json& j) { j["starting_foot"] = "middle"; }, "field starting_foot", "middle"},
      {"height", [](json& j) { j["body_height_m"] = 0.0; }, "field body_height_m", "outside"},
      {"order", [](json& j) { j["stances"][1]["end_s"] = -1.0; }, "field stances[1].end_s",
       "before"},
  };
  for (const Mutation& m : cases) {
    json j = stance::take_to_json(sample_take());
    m.apply(j);
    auto r = parse_take_json(j.dump(), "bad.take.json");
    ASSERT_FALSE(r.ok()) << m.name;
    EXPECT_EQ(r.error().file, "bad.take.json");
    EXPECT_EQ(r.error().where, m.where) << m.name << ": " << r.error().message();
    EXPECT_NE(r.error().reason.find(m.reason_part), std::string::npos)
        << m.name << ": " << r.error().message();
  }
  auto r = parse_take_json("{\"schema\": ", "cut.take.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().reason.find("not valid JSON"), std::string::npos);
  EXPECT_FALSE(read_take_json("/nonexistent/x.take.json").ok());
}

TEST(TakeReader, ListsTakeFilesSortedWhateverTheOrder) {
  const std::string dir = test::temp_dir("take_list");
  for (const char* n : {"b.take.json", "a.take.json", "c.txt", "x.criteria.csv"}) {
    std::ofstream(dir + "/" + n) << "{}";
  }
  std::vector<std::string> errors;
  auto files = list_take_files({dir, dir + "/a.take.json", dir + "/missing"}, errors);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0], dir + "/a.take.json");
  EXPECT_EQ(files[1], dir + "/b.take.json");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("missing"), std::string::npos);
}

TEST(TakeReader, ReadsAnAnalysedSeedTrial) {
  HOLOSTEP_SHARED_FILE(file, "epfl-stepping-subject12/101.c3d");
  auto capture = io::read_capture(file, stance::analysis_read_options("auto"));
  ASSERT_TRUE(capture.ok()) << capture.error().message();
  stance::AnalyzeTakeJob job;
  job.capture = &capture.value();
  auto take = job.Run();
  ASSERT_TRUE(take.ok()) << take.error().message();
  auto r = parse_take_json(stance::take_to_json(take.value()).dump(1), "101.take.json");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->take.stances.size(), take->stances.size());
  EXPECT_EQ(r->take.step_count, take->step_count);
  EXPECT_EQ(r->take.gamma_deg, take->gamma_deg);
  EXPECT_EQ(r->take.dx_bh, take->dx_bh);
  EXPECT_EQ(r->take.starting_foot, take->starting_foot);
}

}  // namespace
}  // namespace holostep::model
