// The built-in default model is aggregate (issue 18): at most 100 KB; its size and shape do not
// grow with the trials it was fitted on (no per-trial value: fitted on 60 or on all 188 EPFL
// trials, the same keys and array lengths); no captured footprint is in it (no pair of its
// numbers is a trial's footprint, as a float or in the exemplar units); and planning each trial
// with it does not give the trial's footprints back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/model/take_reader.h"
#include "runtime/model/model_loader.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "tests/planner/model_fixtures.h"

namespace holostep::runtime {
namespace {

using nlohmann::json;

// Keys and array lengths, recursively (values left out).
std::string shape(const json& j) {
  if (j.is_object()) {
    std::string s = "{";
    for (auto it = j.begin(); it != j.end(); ++it) s += it.key() + ":" + shape(it.value()) + ",";
    return s + "}";
  }
  if (j.is_array()) {
    std::string s = "[" + std::to_string(j.size()) + ":";
    for (const json& e : j) s += shape(e) + ",";
    return s + "]";
  }
  return j.is_number() ? "n" : j.is_string() ? "s" : "b";
}

void numbers(const json& j, std::vector<double>& out) {
  if (j.is_object() || j.is_array()) {
    for (const json& e : j) numbers(e, out);
  } else if (j.is_number()) {
    out.push_back(j.get<double>());
  }
}

struct Footprint {
  double x_bh, y_bh;
};

// Every rest-to-rest trial's footprints (after the first stance of each foot) in its initial
// pelvis frame, body heights: what an exemplar would hold.
std::vector<std::vector<Footprint>> trial_footprints(const std::string& folder) {
  std::vector<std::vector<Footprint>> out;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    const auto r = model::read_take_json(e.path().string());
    if (!r || !r->take.starts_at_rest || !r->take.ends_at_rest) continue;
    const stance::Take& t = r->take;
    const double c = std::cos(t.initial_pelvis.heading_rad);
    const double s = std::sin(t.initial_pelvis.heading_rad);
    std::vector<stance::Stance> st = t.stances;
    std::sort(st.begin(), st.end(), [](const stance::Stance& a, const stance::Stance& b) {
      return a.start_s < b.start_s;
    });
    bool seen[2] = {false, false};
    std::vector<Footprint> f;
    for (const stance::Stance& x : st) {
      const int i = x.foot == stance::Foot::kLeft ? 0 : 1;
      const double dx = x.pose.x_m - t.initial_pelvis.x_m;
      const double dy = x.pose.y_m - t.initial_pelvis.y_m;
      if (seen[i])
        f.push_back({(c * dx + s * dy) / t.body_height_m, (-s * dx + c * dy) / t.body_height_m});
      seen[i] = true;
    }
    out.push_back(f);
  }
  return out;
}

TEST(DefaultModelAggregate, IsAtMost100KB) { EXPECT_LE(default_model_json().size(), 100u * 1024u); }

TEST(DefaultModelAggregate, HoldsNoExemplarAndNoPerEpisodePredictor) {
  const json d = json::parse(default_model_json());
  EXPECT_TRUE(d["exemplars"]["items"].empty());
  EXPECT_NE(d["population"]["step_count"]["predictor"]["kind"], "knn");
  ASSERT_TRUE(d["population"].contains("limits"));
  ASSERT_TRUE(d["population"].contains("placement"));
  ASSERT_TRUE(d["population"].contains("timing"));
  EXPECT_FALSE(d["population"]["placement"]["moves"].empty());
}

TEST(DefaultModelAggregate, ItsShapeDoesNotGrowWithTheTrials) {
  HOLOSTEP_EPFL_MODEL(model);
  const std::string takes = test::epfl_dir() + "/takes";
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(takes))
    files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  const std::string dir = test::temp_dir("default-model-shape");
  std::vector<std::string> few = {"fit", "--quiet", "--aggregate-only", "--max-reach",
                                  "0.6", "--out",   dir + "/few.json"};
  // Every third trial: a third of the data, the same design entries in proportion.
  for (std::size_t i = 0; i < files.size(); i += 3) few.push_back(files[i]);
  const test::CliRun a = test::run_holostep(few, dir);
  const test::CliRun b = test::run_holostep({"fit", "--quiet", "--aggregate-only", "--max-reach",
                                             "0.6", "--out", dir + "/all.json", takes},
                                            dir);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto read = [](const std::string& p) {
    std::ifstream in(p);
    return json::parse(in);
  };
  json x = read(dir + "/few.json");
  json y = read(dir + "/all.json");
  EXPECT_LT(x["provenance"]["episodes"].get<int>() * 2, y["provenance"]["episodes"].get<int>());
  // The fitted choices may differ (another penalty, another predictor); the sections that hold
  // the people's limits, footprints and timing are the same size.
  for (const char* section : {"limits", "timing", "step_statistics"}) {
    EXPECT_EQ(shape(x["population"][section]), shape(y["population"][section])) << section;
  }
  // The coverage's rings end at the reach its data covers (a third of the trials may reach one
  // ring less far), never more than 8 of them, each the same grid of bins and sectors.
  for (const json* m : {&x, &y}) {
    const json& c = (*m)["population"]["coverage"];
    const std::size_t rings = c["ring_outer_bh"].size();
    EXPECT_LE(rings, 8u);
    ASSERT_FALSE(c["counts"].empty());
    for (const json& bin : c["counts"]) {
      ASSERT_EQ(bin.size(), rings);
      for (const json& ring : bin) EXPECT_EQ(ring.size(), c["sectors"].get<std::size_t>());
    }
  }
  // The placement holds one entry per (step count, move) that enough episodes show (a count
  // seen in fewer than 20 is left to the rules), each entry the same size however many
  // episodes it summarises.
  const json& px = x["population"]["placement"]["moves"];
  const json& py = y["population"]["placement"]["moves"];
  ASSERT_FALSE(px.empty());
  EXPECT_LE(px.size(), py.size());
  for (const json& m : px) EXPECT_EQ(shape(m), shape(py[0]));
  EXPECT_EQ(shape(x["population"]["placement"]["final"]),
            shape(y["population"]["placement"]["final"]));
  EXPECT_TRUE(y["exemplars"]["items"].empty());
}

TEST(DefaultModelAggregate, NoTrialsFootprintsCanBeReadBack) {
  HOLOSTEP_EPFL_MODEL(model);
  const auto trials = trial_footprints(test::epfl_dir() + "/takes");
  ASSERT_EQ(trials.size(), 188u);
  json d = json::parse(default_model_json());
  d.erase("provenance");
  std::vector<double> v;
  numbers(d, v);
  // A footprint as two consecutive numbers: as stored (a float), or in the exemplar units
  // (integers of 0.001 bh).
  int hits = 0;
  int footprints = 0;
  for (const auto& t : trials) {
    for (const Footprint& f : t) {
      ++footprints;
      const double ix = std::round(f.x_bh / 0.001);
      const double iy = std::round(f.y_bh / 0.001);
      for (std::size_t k = 0; k + 1 < v.size(); ++k) {
        const bool as_float = std::abs(v[k] - f.x_bh) < 1e-6 && std::abs(v[k + 1] - f.y_bh) < 1e-6;
        const bool as_units = v[k] == ix && v[k + 1] == iy && std::abs(ix) + std::abs(iy) > 20;
        if (as_float || as_units) ++hits;
      }
    }
  }
  EXPECT_GT(footprints, 500);
  EXPECT_EQ(hits, 0) << "of " << footprints << " captured footprints appear in the default model";
}

TEST(DefaultModelAggregate, PlanningATrialDoesNotGiveItsFootprintsBack) {
  HOLOSTEP_EPFL_MODEL(model);
  auto builtin = load_default_model();
  ASSERT_TRUE(builtin.ok());
  const std::string takes = test::epfl_dir() + "/takes";
  int trials = 0;
  int reproduced = 0;
  std::vector<double> errors;
  for (const auto& e : std::filesystem::directory_iterator(takes)) {
    const auto r = model::read_take_json(e.path().string());
    if (!r || !r->take.starts_at_rest || !r->take.ends_at_rest || !r->take.starting_foot) continue;
    const stance::Take& t = r->take;
    std::vector<stance::Stance> st = t.stances;
    std::sort(st.begin(), st.end(), [](const stance::Stance& a, const stance::Stance& b) {
      return a.start_s < b.start_s;
    });
    PlanRequest q;
    bool seen[2] = {false, false};
    std::vector<GroundPose> moves;
    for (const stance::Stance& x : st) {
      const int i = x.foot == stance::Foot::kLeft ? 0 : 1;
      const GroundPose p{{static_cast<float>(x.pose.x_m), static_cast<float>(x.pose.y_m)},
                         static_cast<float>(x.pose.heading_rad)};
      if (!seen[i]) (i == 0 ? q.start.left : q.start.right) = p;
      if (seen[i]) moves.push_back(p);
      seen[i] = true;
    }
    if (moves.size() < 3) continue;  // no intermediate footprint to read back
    q.start.pelvis = {
        {static_cast<float>(t.initial_pelvis.x_m), static_cast<float>(t.initial_pelvis.y_m)},
        static_cast<float>(t.initial_pelvis.heading_rad)};
    q.goal = {{static_cast<float>(t.final_pelvis.x_m), static_cast<float>(t.final_pelvis.y_m)},
              static_cast<float>(t.final_pelvis.heading_rad)};
    q.goal_frame = GoalFrame::kWorld;
    q.body_height_m = static_cast<float>(t.body_height_m);
    q.options.starting_foot =
        *t.starting_foot == stance::Foot::kLeft ? FootOption::kLeft : FootOption::kRight;
    q.options.step_count = static_cast<int>(moves.size());
    Plan plan;
    PlanFootstepsJob job;
    job.model = builtin.value().get();
    job.request = q;
    job.limits = default_limits(job.model, kPopulationSubject);
    job.output = &plan;
    if (!job.Run().ok() || plan.step_count != static_cast<int>(moves.size())) continue;
    ++trials;
    bool all_near = true;
    for (std::size_t j = 0; j + 2 < moves.size(); ++j) {
      const double d = std::hypot(plan.footprints[j].pose.position.x - moves[j].position.x,
                                  plan.footprints[j].pose.position.y - moves[j].position.y);
      errors.push_back(d);
      all_near = all_near && d < 0.005;
    }
    reproduced += all_near ? 1 : 0;
  }
  ASSERT_GT(trials, 100);
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  const double median = errors[errors.size() / 2];
  EXPECT_EQ(reproduced, 0)
      << "trials whose intermediate footprints the model gives back within 5 mm";
  EXPECT_GT(median, 0.02) << "the model's footprints are a trial's own (median error, m)";
}

}  // namespace
}  // namespace holostep::runtime
