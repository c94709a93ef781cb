// `holostep predict --model MODEL.json TAKE_OR_DIR... [--json]`: the model's starting foot, step
// count and strategy for each take's own target (target.dx_bh, target.dy_bh, gamma_deg; never
// its observed results), through the runtime loader and queries.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/model/take_reader.h"
#include "samples/cli/commands.h"
#include "samples/cli/runtime_predict.h"

namespace holostep::cli {
namespace {

struct PredictArgs {
  std::vector<std::string> inputs;
  std::string model = "default";
  std::string subject;
  bool json = false;
};

const char* strategy_name(int s) {
  return s == 0 ? "line_of_sight" : s == 1 ? "shortest_path" : "other";
}

int run(const PredictArgs& a) {
  auto loaded =
      a.model == "default" ? runtime::load_default_model() : runtime::load_model_file(a.model);
  if (!loaded.ok()) {
    std::cerr << "holostep predict: " << loaded.error().message() << "\n";
    return 2;
  }
  const runtime::SteppingModel& m = *loaded.value();
  int subject = runtime::kPopulation;
  if (!a.subject.empty()) {
    subject = runtime::find_subject(m, a.subject);
    if (subject == runtime::kPopulation) {
      std::cerr << "holostep predict: the model has no subject '" << a.subject << "'\n";
      return 2;
    }
  }
  std::vector<std::string> errors;
  const std::vector<std::string> files = model::list_take_files(a.inputs, errors);
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const std::string& f : files) {
    auto r = model::read_take_json(f);
    if (!r.ok()) {
      errors.push_back(r.error().message());
      continue;
    }
    const stance::Take& t = r->take;
    const Prediction p = runtime_prediction(m, subject, t.dx_bh, t.dy_bh, t.gamma_deg);
    const int count = model::most_likely_count(p.p_count);
    const int strategy = static_cast<int>(
        std::max_element(p.p_strategy.begin(), p.p_strategy.end()) - p.p_strategy.begin());
    nlohmann::ordered_json steps = nlohmann::ordered_json::object();
    for (int c = 0; c <= model::kMaxCount; ++c) {
      if (p.p_count[c] > 0.0) steps[std::to_string(c)] = p.p_count[c];
    }
    out.push_back({{"take", t.name},
                   {"starting_foot", p.p_left >= 0.5 ? "left" : "right"},
                   {"p_left", p.p_left},
                   {"step_count", count},
                   {"p_steps", steps},
                   {"strategy", strategy_name(strategy)}});
    if (!a.json) {
      std::printf("%-24s %-5s p_left %.3f  steps %d (p %.2f)  %s\n", t.name.c_str(),
                  p.p_left >= 0.5 ? "left" : "right", p.p_left, count, p.p_count[count],
                  strategy_name(strategy));
    }
  }
  if (a.json) std::cout << out.dump(1) << "\n";
  for (const std::string& e : errors) std::cerr << "holostep predict: " << e << "\n";
  return errors.empty() ? 0 : 1;
}

}  // namespace

void register_predict(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<PredictArgs>();
  CLI::App* cmd = app.add_subcommand(
      "predict", "Starting foot, step count and strategy the model gives each take's target");
  cmd->add_option("inputs", a->inputs, "*.take.json files or folders of them")->required();
  cmd->add_option("--model", a->model, "holostep.model/1 file (default: the built-in model)");
  cmd->add_option("--subject", a->subject, "Answer with this subject's sub-model");
  cmd->add_flag("--json", a->json, "Print a JSON array (one object per take) on stdout");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace holostep::cli
