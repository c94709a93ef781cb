// Models for the planner tests: one with probabilities set by the test (the built-in model's
// document with its heads replaced), and the model `holostep fit` makes from the EPFL
// development trials (../shared/data, analysed and fitted once per test process).
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "runtime/model/model_loader.h"
#include "tests/cli/cli_run.h"
#include "tests/support/shared_data.h"

namespace holostep::test {

// P(left) = p_left everywhere; P(count = c) = counts[c] in every gamma bin; P(strategy) =
// strategy (line of sight, shortest path, other) in every bin; every target covered. Without
// `timing` the durations come from the step statistics.
inline runtime::ModelPtr probability_model(double p_left, const std::array<double, 17>& counts,
                                           const std::array<double, 3>& strategy,
                                           bool timing = true) {
  nlohmann::json d = nlohmann::json::parse(runtime::default_model_json());
  auto& pop = d["population"];
  if (!timing) pop.erase("timing");
  pop["starting_foot"]["predictor"] = {
      {"kind", "logistic"}, {"terms", {"1"}}, {"coef", {std::log(p_left / (1.0 - p_left))}}};
  nlohmann::json p = nlohmann::json::object();
  for (int c = 0; c < 17; ++c) {
    if (counts[c] > 0.0) p[std::to_string(c)] = counts[c];
  }
  nlohmann::json bins = nlohmann::json::array();
  nlohmann::json sbins = nlohmann::json::array();
  for (int b = 0; b < 8; ++b) {
    bins.push_back({{"p", p}});
    sbins.push_back({strategy[0], strategy[1], strategy[2]});
  }
  pop["step_count"]["predictor"] = {{"kind", "per_bin"}, {"bins", bins}};
  pop["strategy"]["predictor"] = {{"kind", "per_bin"}, {"bins", sbins}};
  pop["strategy"]["turn_in_place_bh"] = 0.0;
  for (auto& bin : pop["coverage"]["counts"]) {
    for (auto& ring : bin) {
      for (auto& c : ring) c = 1;
    }
  }
  auto m = runtime::load_model_buffer(d.dump(), "probability_model");
  if (!m.ok()) {
    ADD_FAILURE() << m.error().message();
    return nullptr;
  }
  return m.value();
}

// The folder of the analysed EPFL development trials (`dir`/takes) and of the models fitted on
// them, set by epfl_model().
inline std::string& epfl_dir() {
  static std::string dir;
  return dir;
}

// The EPFL development trials analysed and fitted (`holostep analyze`, `holostep fit
// --max-reach 0.6`), or nullptr when the data is absent; `why` says what happened. The takes lie
// in epfl_dir() + "/takes".
inline runtime::ModelPtr epfl_model(std::string& why) {
  static runtime::ModelPtr model;
  static std::string reason;
  static bool tried = false;
  if (!tried) {
    tried = true;
    const std::string data = shared_path("epfl-stepping-subject12");
    if (data.empty()) {
      reason = "missing shared data epfl-stepping-subject12";
    } else {
      const std::string dir = temp_dir("planner-epfl-model");
      epfl_dir() = dir;
      std::vector<std::string> analyze = {"analyze", "--quiet", "--out", dir + "/takes"};
      for (const auto& e : std::filesystem::directory_iterator(data)) {
        const std::string name = e.path().filename().string();
        if (e.path().extension() == ".c3d" && name != "Body.c3d" && name != "Left.c3d" &&
            name != "Right.c3d") {
          analyze.push_back(e.path().string());
        }
      }
      const CliRun a = run_holostep(analyze, dir);
      const CliRun f = run_holostep({"fit", "--quiet", "--max-reach", "0.6", "--out",
                                     dir + "/epfl.model.json", dir + "/takes"},
                                    dir);
      if (a.status != 0 || f.status != 0) {
        reason = "analyze/fit failed: " + a.err + f.err;
      } else {
        auto m = runtime::load_model_file(dir + "/epfl.model.json");
        if (m.ok()) {
          model = m.value();
        } else {
          reason = m.error().message();
        }
      }
    }
  }
  why = reason;
  return model;
}

}  // namespace holostep::test

// Declares `var` as the fitted EPFL model, or skips / fails the test.
#define HOLOSTEP_EPFL_MODEL(var)                                                     \
  std::string var##_why;                                                             \
  const ::holostep::runtime::ModelPtr var = ::holostep::test::epfl_model(var##_why); \
  if (var == nullptr) {                                                              \
    if (::holostep::test::shared_data_required()) {                                  \
      FAIL() << var##_why;                                                           \
    } else {                                                                         \
      GTEST_SKIP() << var##_why << " (place ../shared/data beside the project)";     \
    }                                                                                \
  }
