// `holostep demo [--out DIR] [--take FILE]... [--character F.glb] [--model M.json] [--fps N]`:
// the product in one folder (docs/demo.md). With no arguments: the built-in model and mannequin,
// HoloStep's own synthetic captures of its built-in scenarios (synth, analysed, replanned like
// `plan --like`) and a fixed set of repositionings around the character (demo_goals.h), each
// planned and animated; then the figures of the analysed takes with the model's QDA contours,
// and a preview page offering every repositioning. With --take and --character: the user's
// captures and rig instead. The demo only orchestrates: every step is the library call the
// single-purpose command makes. The folder appears whole or not at all (io::StagedFolder): a
// capture that cannot be analysed or replanned, or a rig that cannot be driven, is named (exit
// 2) after every item was tried, and nothing is written.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/figures/criteria_csv.h"
#include "analysis/figures/figure_data.h"
#include "analysis/figures/figure_model_info.h"
#include "analysis/figures/figures.h"
#include "analysis/io/atomic_file.h"
#include "analysis/io/staged_folder.h"
#include "analysis/model/take_reader.h"
#include "analysis/stance/stance_settings.h"
#include "analysis/synth/scenarios.h"
#include "runtime/gltf/animation_export.h"
#include "runtime/model/model_loader.h"
#include "runtime/planner/plan_json.h"
#include "runtime/planner/plan_service.h"
#include "samples/cli/character_source.h"
#include "samples/cli/commands.h"
#include "samples/cli/demo_goals.h"
#include "samples/cli/demo_takes.h"
#include "samples/cli/like_request.h"
#include "samples/cli/preview_folder.h"
#include "samples/cli/preview_inputs.h"
#include "samples/cli/preview_skeleton.h"

namespace holostep::cli {
namespace {

namespace fs = std::filesystem;
namespace gltf = runtime::gltf;
using nlohmann::json;

constexpr const char* kMe = "holostep demo";
constexpr const char* kManifest = "demo.json";  // marks a folder this command may replace
constexpr const char* kSchema = "holostep.demo/1";
constexpr int kBadInput = 2;
constexpr int kCannotWrite = 1;
// The population figures draw targets up to this far (figures' own default).
constexpr double kFigureReachBh = 1.0;

struct DemoArgs {
  std::string out = "holostep-demo";
  std::vector<std::string> takes;
  CharacterArgs character;
  std::string model;
  float fps = 60.0f;
};

std::string fixed(double v, int digits) {
  if (std::abs(v) < 0.5 * std::pow(10.0, -digits)) v = 0.0;  // no "-0.00"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// "[ 3/19]"
std::string counter(std::size_t k, std::size_t n) {
  const int width = static_cast<int>(std::to_string(n).size());
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%*zu/%zu]", width, k, n);
  return buf;
}

std::string file_stem(const std::string& path) {
  std::string stem = fs::path(path).stem().string();
  std::string out;
  for (const char c : stem) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_' || c == '.';
    out += keep ? c : '_';
  }
  if (out.empty() || out[0] == '.') out.insert(0, "take");
  return out;
}

bool read_text(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

// Where an item failed: its own input (a capture, the planner's refusal) or the character.
enum class Failure { kNone, kBadInput, kCannotWrite };

struct ItemOutcome {
  Failure failure = Failure::kNone;
  std::string error;
};

// One repositioning of the folder, as demo.json lists it.
// The NOLINT: a false positive of clang-tidy 14. The implicit default constructor is noexcept and
// calls nlohmann::json's noexcept null constructor, whose body clang-tidy inspects and finds a
// throw reachable only for non-null types (the library carries the same NOLINT there).
// NOLINTNEXTLINE(bugprone-exception-escape)
struct DemoItem {
  std::string name;
  std::string source;  // "goal" or "take"
  json request;
  json goal_bh;           // goal items: [dx_bh, dy_bh, gamma_deg]
  std::string capture;    // take items: the capture analysed (relative when in the folder)
  std::string truth_rel;  // synthetic captures: their ground truth (holostep.synth-truth/1)
  std::string take_rel;   // take items
  std::string criteria_rel;
  std::string take_summary;
  std::string plan_rel, glb_rel;
  json plan_summary;
};

// What every repositioning shares: the model, the character and the folder being filled.
struct DemoContext {
  const runtime::SteppingModel* model = nullptr;
  const gltf::CharacterFile* character = nullptr;
  std::string character_label;
  std::string dir;  // the staged folder
  float fps = 60.0f;
};

json plan_summary(const runtime::Plan& p, int keys) {
  json overrides = json::array();
  for (int k = 0; k < p.override_count; ++k) {
    const runtime::OverrideNote& o = p.overrides[static_cast<std::size_t>(k)];
    overrides.push_back({{"what", runtime::to_string(o.what)}, {"limit", o.limit}});
  }
  return {{"step_count", p.step_count},
          {"starting_foot", runtime::to_string(p.starting_foot)},
          {"strategy", runtime::to_string(p.strategy)},
          {"placement", runtime::to_string(p.placement)},
          {"duration_s", p.duration_s},
          {"extrapolated", p.extrapolated},
          {"overrides", overrides},
          {"animation_keys", keys}};
}

std::string describe_plan(const json& s) {
  std::string text = std::to_string(s["step_count"].get<int>()) + " steps, " +
                     s["starting_foot"].get<std::string>() + " foot first, " +
                     s["strategy"].get<std::string>() + ", " +
                     fixed(s["duration_s"].get<double>(), 2) + " s";
  for (const json& o : s["overrides"]) {
    text += ", " + o["what"].get<std::string>() + " (" + o["limit"].get<std::string>() + ")";
  }
  if (s["extrapolated"].get<bool>()) text += ", beyond the model's data";
  return text;
}

// Plans item.request, writes plans/<name>.plan.json, animates it on the character and writes
// animations/<name>.glb.
ItemOutcome plan_and_animate(const DemoContext& c, DemoItem& item) {
  const runtime::JsonPlanOutcome planned =
      runtime::plan_json_for_request(item.request.dump(), c.model, runtime::PlannerSettings{});
  if (!planned.ok) return {Failure::kBadInput, "the planner refuses it: " + planned.error};
  auto plan = std::make_unique<runtime::Plan>();
  const runtime::PlanParseResult parsed = runtime::parse_plan_json(planned.json, *plan);
  if (!parsed.ok) return {Failure::kCannotWrite, "the plan does not read back: " + parsed.error};

  gltf::CharacterFile file = *c.character;  // each repositioning on a fresh copy of the document
  gltf::ExportOptions options;
  options.fps = c.fps;
  gltf::ExportSummary summary;
  std::string err =
      gltf::add_plan_animation(file, *plan, runtime::MotionSettings{}, options, &summary);
  if (!err.empty()) return {Failure::kBadInput, c.character_label + " cannot be driven: " + err};
  std::string bytes;
  err = gltf::to_glb(file, &bytes);
  if (!err.empty()) return {Failure::kCannotWrite, err};

  item.plan_rel = "plans/" + item.name + ".plan.json";
  item.glb_rel = "animations/" + item.name + ".glb";
  auto written = io::write_atomically((fs::path(c.dir) / item.plan_rel).string(), planned.json);
  if (written) written = io::write_atomically((fs::path(c.dir) / item.glb_rel).string(), bytes);
  if (!written) return {Failure::kCannotWrite, written.error().message()};
  item.plan_summary = plan_summary(*plan, summary.key_count);
  return {};
}

std::string describe_take(const stance::Take& t) {
  return std::to_string(t.stances.size()) + " stances, " + std::to_string(t.step_count) +
         " steps, " +
         (t.starting_foot ? std::string(stance::to_string(*t.starting_foot)) + " foot first"
                          : std::string("not starting at rest")) +
         ", " + stance::to_string(t.strategy);
}

// A capture: analysed into takes/, then replanned as `holostep plan --like` does.
ItemOutcome take_item(const DemoContext& c, const std::string& capture, const std::string& stem,
                      DemoItem& item) {
  const std::string takes_dir = (fs::path(c.dir) / "takes").string();
  auto analysed = analyse_capture(capture, takes_dir, stem);
  if (!analysed) return {Failure::kBadInput, analysed.error().message()};
  item.take_rel = "takes/" + stem + ".take.json";
  item.criteria_rel = "takes/" + stem + ".criteria.csv";
  item.take_summary = describe_take(analysed->take);
  json req;
  std::string error;
  if (!like_request(analysed->take_path, req, error)) {
    return {Failure::kBadInput, capture + ": cannot be replanned: " + error};
  }
  req["foot"] = "auto";
  req["steps"] = "auto";
  req["strategy"] = "auto";
  req["seed"] = 0;
  req["variability"] = 0.0;
  item.request = req;
  ItemOutcome o = plan_and_animate(c, item);
  if (o.failure != Failure::kNone && o.error.rfind("the planner", 0) == 0) {
    o.error = capture + ": cannot be replanned: " + o.error;
  }
  return o;
}

// The analysed takes' figures (as `holostep figures TAKES --model M` draws them) into figures/.
io::Result<std::vector<std::string>> write_figures(const DemoContext& c,
                                                   const std::vector<DemoItem>& items,
                                                   const figures::ModelInfo& info,
                                                   const std::string& label, std::string& counts) {
  std::vector<model::TakeRecord> records;
  std::vector<std::string> criteria_paths;
  for (const DemoItem& item : items) {
    if (item.take_rel.empty()) continue;
    auto r = model::read_take_json((fs::path(c.dir) / item.take_rel).string());
    if (!r) return r.error();
    records.push_back(std::move(r.value()));
    criteria_paths.push_back((fs::path(c.dir) / item.criteria_rel).string());
  }
  std::vector<std::string> written;
  const auto write = [&](const std::string& rel, const std::string& svg) -> io::Result<bool> {
    auto w = io::write_atomically((fs::path(c.dir) / rel).string(), svg);
    if (w) written.push_back(rel);
    return w;
  };
  figures::FigureSettings settings;
  settings.max_reach_bh = kFigureReachBh;
  settings.label = label;
  const figures::FigureData data = figures::collect_episodes(records, settings);
  counts = data.counts_line();
  const std::pair<const char*, std::string> population[] = {
      {"figures/left_foot_percentage.svg", figures::left_foot_figure(data)},
      {"figures/step_count_voronoi.svg", figures::step_count_voronoi_figure(data)},
      {"figures/starting_foot_qda.svg", figures::starting_foot_qda_figure(data, info)},
      {"figures/strategy_map.svg", figures::strategy_map_figure(data)}};
  for (const auto& [rel, svg] : population) {
    auto w = write(rel, svg);
    if (!w) return w.error();
  }
  const double threshold = stance::StanceSettings{}.threshold_per480;
  std::set<std::string> used;
  for (std::size_t k = 0; k < records.size(); ++k) {
    auto table = figures::read_criteria_csv(criteria_paths[k]);
    if (!table) return table.error();
    figures::TakeFigureInput in;
    in.record = &records[k];
    in.criteria = &table.value();
    in.criteria_path = criteria_paths[k];
    in.threshold_per480 = threshold;
    std::string stem = file_stem(records[k].path);
    if (stem.size() > 5 && stem.compare(stem.size() - 5, 5, ".take") == 0)
      stem.resize(stem.size() - 5);
    auto w = write("figures/takes/" + stem + ".svg", figures::take_figure(in));
    if (!w) return w.error();
  }
  return written;
}

// The character's foot joints by node name (ankle, toe or null), for the page and demo.json.
json rig_joints(const gltf::CharacterFile& f) {
  json rig = json::object();
  for (int foot = 0; foot < 2; ++foot) {
    const runtime::LegJoints& j = f.character.legs[static_cast<std::size_t>(foot)].joints;
    const auto name = [&](int joint) -> json {
      if (joint < 0) return nullptr;
      return f.model.nodes[static_cast<std::size_t>(f.joint_nodes[static_cast<std::size_t>(joint)])]
          .name;
    };
    rig[foot == 0 ? "left" : "right"] = {{"ankle", name(j.ankle)}, {"toe", name(j.toe)}};
  }
  return rig;
}

int fail(int code, const std::string& message) {
  std::cerr << kMe << ": " << message << "\n";
  return code;
}

int run_demo(const DemoArgs& args) {
  // The staged viewer first: without three.js there is no page to write, and nothing to start.
  auto viewer = find_viewer_dir();
  if (!viewer) return fail(kCannotWrite, viewer.error().message());
  if (auto files = viewer_files(*viewer); !files)
    return fail(kCannotWrite, files.error().message());
  auto foot_names = read_foot_joint_names(*viewer + "/foot_joint_names.json");
  if (!foot_names) return fail(kCannotWrite, foot_names.error().message());

  const bool default_model = args.model.empty() || args.model == "default";
  auto loaded_model =
      default_model ? runtime::load_default_model() : runtime::load_model_file(args.model);
  if (!loaded_model.ok()) {
    return fail(kBadInput, "cannot use the model: " + loaded_model.error().message());
  }
  const runtime::SteppingModel& model = *loaded_model.value();
  std::string model_json;
  if (default_model) {
    model_json = std::string(runtime::default_model_json());
  } else if (!read_text(args.model, model_json)) {
    return fail(kBadInput, args.model + ": cannot open the model");
  }
  const std::string model_label = default_model ? "the built-in default model" : args.model;

  gltf::LoadResult character = load_character(args.character);
  if (!character.file) return fail(kBadInput, character.error);
  const float height_m = character.file->character.rest_height_m;
  const std::string rig_label = character_label(args.character);
  const json rig = rig_joints(*character.file);

  // The captures: the user's, or the built-in scenarios made by HoloStep itself.
  const bool synthetic = args.takes.empty();
  std::vector<std::string> captures = args.takes;
  if (synthetic) {
    for (const synth::ScenarioInfo& s : synth::scenario_list()) captures.push_back(s.name);
  }
  const std::vector<DemoGoal>& goals = demo_goals();
  const std::size_t total = captures.size() + goals.size();

  auto staged = io::StagedFolder::begin(args.out, kManifest);
  if (!staged) return fail(kCannotWrite, staged.error().message());
  const std::string dir = staged->path();
  for (const char* sub : {"plans", "animations", "takes", "figures/takes"}) {
    std::error_code ec;
    fs::create_directories(fs::path(dir) / sub, ec);
    if (ec) return fail(kCannotWrite, (fs::path(dir) / sub).string() + ": " + ec.message());
  }
  DemoContext c;
  c.model = &model;
  c.character = character.file.get();
  c.character_label = rig_label;
  c.dir = dir;
  c.fps = args.fps;

  std::cout << kMe << ": " << model_label << " (" << model.provenance().episode_count
            << " episodes fitted), " << rig_label << " (" << fixed(height_m, 2) << " m, "
            << character.file->character.joint_count() << " joints)\n"
            << kMe << ": " << captures.size()
            << (synthetic ? " synthetic captures (holostep synth, built-in scenarios) to analyse"
                          : " captures to analyse")
            << " and replan, " << goals.size() << " repositionings to plan, each animated at "
            << fixed(args.fps, 0) << " fps; then the figures and the preview -> " << args.out << "/"
            << std::endl;
  for (const std::string& n : character.file->notes) std::cout << kMe << ": note: " << n << "\n";

  std::vector<DemoItem> items;
  std::size_t failed = 0;
  Failure worst = Failure::kNone;
  std::set<std::string> stems;
  std::size_t k = 0;
  const auto report = [&](const DemoItem& item, const ItemOutcome& o, const std::string& what) {
    if (o.failure != Failure::kNone) {
      ++failed;
      if (o.failure == Failure::kCannotWrite || worst == Failure::kNone) worst = o.failure;
      std::cout << counter(k, total) << " " << item.name << ": FAILED" << std::endl;
      std::cerr << kMe << ": " << item.name << ": " << o.error << "\n";
      return;
    }
    std::cout << counter(k, total) << " " << item.name << ": " << what
              << describe_plan(item.plan_summary) << " -> " << item.plan_rel << ", " << item.glb_rel
              << " (" << item.plan_summary["animation_keys"].get<int>() << " keys)" << std::endl;
  };

  for (const std::string& input : captures) {
    ++k;
    DemoItem item;
    item.source = "take";
    std::string capture = input;
    std::string prefix;
    if (synthetic) {
      auto written = write_synthetic_capture(input, (fs::path(dir) / "takes").string());
      if (!written) return fail(kCannotWrite, written.error().message());
      capture = *written;
      item.capture = "takes/" + input + ".c3d";
      item.truth_rel = "takes/" + input + ".truth.json";
      prefix = "synthetic capture " + item.capture + " + " + item.truth_rel + ", ";
    } else {
      item.capture = input;
    }
    std::string stem = file_stem(input);
    for (int n = 2; !stems.insert(stem).second; ++n)
      stem = file_stem(input) + "-" + std::to_string(n);
    item.name = (synthetic ? "synth-" : "take-") + stem;
    const ItemOutcome o = take_item(c, capture, stem, item);
    report(item, o,
           prefix + "analysed (" + item.take_summary + ") -> " + item.take_rel + ", " +
               item.criteria_rel + "; replanned: ");
    if (o.failure == Failure::kNone) items.push_back(std::move(item));
  }
  for (const DemoGoal& g : goals) {
    ++k;
    DemoItem item;
    item.name = g.name;
    item.source = "goal";
    item.goal_bh = {g.dx_bh, g.dy_bh, g.gamma_deg};
    item.request = demo_request(g, height_m);
    const json& to = item.request["to"];
    const ItemOutcome o = plan_and_animate(c, item);
    report(item, o,
           "goal (" + fixed(to[0].get<double>(), 2) + ", " + fixed(to[1].get<double>(), 2) +
               ") m, " + fixed(g.gamma_deg, 0) + " deg, foot " + g.foot + ", strategy " +
               g.strategy + ": ");
    if (o.failure == Failure::kNone) items.push_back(std::move(item));
  }
  if (failed > 0) {
    std::cerr << kMe << ": " << failed << " of " << total
              << " repositionings failed (named above); nothing written to " << args.out << "\n";
    return worst == Failure::kCannotWrite ? kCannotWrite : kBadInput;
  }

  const figures::ModelInfo info = figures::model_info(model, model_label, model_json);
  std::string counts;
  auto figure_files = write_figures(
      c, items, info, synthetic ? "HoloStep's synthetic captures" : "the captures given", counts);
  if (!figure_files) return fail(kCannotWrite, figure_files.error().message());
  std::cout << "figures: " << figure_files->size() << " SVG files (" << counts
            << "; QDA contours of " << model_label << ") -> figures/" << std::endl;

  // The preview: the take items first (captured stances beside the replanned steps).
  FootJointPairs pairs;
  if (rig["left"]["ankle"].is_string() && rig["right"]["ankle"].is_string()) {
    pairs.emplace_back(rig["left"]["ankle"].get<std::string>(),
                       rig["right"]["ankle"].get<std::string>());
  }
  pairs.insert(pairs.end(), foot_names->begin(), foot_names->end());
  std::vector<PreviewItem> preview;
  // The interactive mode drives the character of the animations (they hold its metre scale).
  const std::string skeleton_json = preview_skeleton_json(*character.file, true);
  for (const DemoItem& item : items) {
    const std::string glb = (fs::path(dir) / item.glb_rel).string();
    auto summary = read_glb_summary(glb, pairs);
    if (!summary) return fail(kBadInput, rig_label + ": " + summary.error().message());
    PreviewItem p;
    p.name = item.name;
    p.glb_path = glb;
    p.plan_path = (fs::path(dir) / item.plan_rel).string();
    if (!item.take_rel.empty()) p.take_path = (fs::path(dir) / item.take_rel).string();
    p.foot_joints = std::make_pair(summary->left_foot, summary->right_foot);
    p.skeleton_json = skeleton_json;
    preview.push_back(std::move(p));
  }
  auto page = write_preview_folder(*viewer, preview, (fs::path(dir) / "preview").string());
  if (!page) return fail(kCannotWrite, page.error().message());
  std::cout << "preview: " << preview.size()
            << " repositionings -> preview/ (index.html, preview.json, assets/, three/)"
            << std::endl;

  json manifest = {{"schema", kSchema},
                   {"model", model_label},
                   {"character", rig_label},
                   {"character_height_m", height_m},
                   {"fps", args.fps},
                   {"rig", rig},
                   {"items", json::array()},
                   {"figures", *figure_files},
                   {"preview", "preview/index.html"}};
  for (const DemoItem& item : items) {
    json e = {{"name", item.name},       {"source", item.source}, {"request", item.request},
              {"plan", item.plan_rel},   {"glb", item.glb_rel},   {"summary", item.plan_summary},
              {"goal_bh", item.goal_bh}, {"capture", nullptr},    {"take", nullptr},
              {"criteria", nullptr},     {"truth", nullptr}};
    if (item.source == "take") {
      e["capture"] = item.capture;
      e["take"] = item.take_rel;
      e["criteria"] = item.criteria_rel;
      if (!item.truth_rel.empty()) e["truth"] = item.truth_rel;
    }
    manifest["items"].push_back(e);
  }
  auto written =
      io::write_atomically((fs::path(dir) / kManifest).string(), manifest.dump(1) + "\n");
  if (!written) return fail(kCannotWrite, written.error().message());
  auto committed = staged->commit();
  if (!committed) return fail(kCannotWrite, committed.error().message());

  std::cout << "wrote " << args.out << "/: " << kManifest << ", " << items.size()
            << " plans (plans/), " << items.size() << " animations (animations/), "
            << captures.size() << " analysed takes (takes/), " << figure_files->size()
            << " figures (figures/), the preview (preview/)\n"
            << "open the preview through a local web server, e.g.\n"
            << "  /usr/bin/python3 -m http.server 8000 --bind 127.0.0.1 --directory " << args.out
            << "/preview\n"
            << "  then http://127.0.0.1:8000/ and choose a repositioning in the list\n"
            << "  (or: holostep preview --serve --out " << args.out << "/preview)\n";
  return 0;
}

}  // namespace

void register_demo(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Plan, animate and preview a set of repositionings (and replan captures) in one folder");
  cmd->add_option("--out", args->out,
                  "Output folder (default holostep-demo; replaced if it is an earlier demo)");
  cmd->add_option("--take", args->takes,
                  "Captures (C3D, TRC, BVH) to analyse and replan (default: HoloStep's synthetic "
                  "captures of its built-in scenarios)");
  add_character_options(cmd, args->character, true);
  cmd->add_option("--model", args->model,
                  "Stepping model (holostep.model/1); default: the built-in model");
  cmd->add_option("--fps", args->fps, "Key rate of the animations (default 60)")
      ->check(CLI::Range(1.0f, 1000.0f));
  cmd->callback([args, &exit_code] { exit_code = run_demo(*args); });
}

}  // namespace holostep::cli
