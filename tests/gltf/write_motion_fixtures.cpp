// Writes the animated files the file-based checks measure (tests/gltf/check_motion.py,
// blender_check.py, node/validate.js): for each character (the built-in mannequin, and
// RiggedFigure when given) and each goal of tests/support/plan_fixtures.h (hand-made plans) and
// of planner_goals() below (plans of the planner with the default model, as `holostep step`
// makes them: both starting feet, both strategies, distances and turns to 180 degrees), the
// HoloStep animation (NAME.glb), the naive baseline (NAME.baseline.glb) and what the checks need to
// know of the plan and the rig (NAME.json: stance windows come from the plan, never from the
// solver).
//
//   holostep_motion_fixtures --out DIR [--shared DIR] [--fps 60]
//
// --shared is ../shared/data: RiggedFigure (gltf-rigged-figure/RiggedFigure.glb, baseline = its
// own walk), the Quaternius robot (gltf-quaternius-robot/robot.glb at 0.4 m per unit, its
// Robot_Idle layered on the upper body, baseline = its Robot_Walking) and every humanoid of
// gltf-rig-corpus (loaded with the defaults, on two goals each) join the mannequin when present;
// absent, they are left out with a message, or the run fails when HOLOSTEP_REQUIRE_SHARED_DATA=1.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/gltf/animation_export.h"
#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/mannequin.h"
#include "runtime/model/model_loader.h"
#include "runtime/planner/plan_service.h"
#include "runtime/planner/request_json.h"
#include "tests/support/plan_fixtures.h"

namespace {

using holostep::runtime::Foot;
using holostep::runtime::Plan;
namespace gltf = holostep::runtime::gltf;

nlohmann::json pose_json(const holostep::runtime::GroundPose& p) {
  return {p.position.x, p.position.y, p.heading_rad};
}

nlohmann::json plan_json(const Plan& p) {
  nlohmann::json j;
  j["duration_s"] = p.duration_s;
  j["body_height_m"] = p.body_height_m;
  j["start"] = {{"pelvis", pose_json(p.start.pelvis)},
                {"left", pose_json(p.start.left)},
                {"right", pose_json(p.start.right)}};
  j["final"] = {{"pelvis", pose_json(p.final_pose.pelvis)},
                {"left", pose_json(p.final_pose.left)},
                {"right", pose_json(p.final_pose.right)}};
  j["footprints"] = nlohmann::json::array();
  for (int i = 0; i < p.footprint_count; ++i) {
    const auto& f = p.footprints[static_cast<std::size_t>(i)];
    j["footprints"].push_back({{"foot", holostep::runtime::to_string(f.foot)},
                               {"lift_s", f.lift_s},
                               {"land_s", f.land_s},
                               {"pivot", f.pivot == holostep::runtime::Pivot::kNone   ? "none"
                                         : f.pivot == holostep::runtime::Pivot::kHeel ? "heel"
                                                                                      : "toe"},
                               {"pose", pose_json(f.pose)}});
  }
  return j;
}

nlohmann::json rig_json(const gltf::CharacterFile& file) {
  const auto& c = file.character;
  const auto node = [&file](int joint) -> nlohmann::json {
    if (joint < 0) return nullptr;
    return file.joint_nodes[static_cast<std::size_t>(joint)];
  };
  nlohmann::json j;
  j["pelvis"] = node(c.pelvis);
  for (int side = 0; side < 2; ++side) {
    const auto& l = c.legs[static_cast<std::size_t>(side)].joints;
    j[side == 0 ? "left" : "right"] = {{"hip", node(l.hip)},
                                       {"knee", node(l.knee)},
                                       {"ankle", node(l.ankle)},
                                       {"toe", node(l.toe)}};
  }
  // The upper body, for the arm, head and hand-thigh figures (null where the loader found none).
  nlohmann::json arms;
  for (int side = 0; side < 2; ++side) {
    const auto& a = c.body.arms[static_cast<std::size_t>(side)];
    arms[side == 0 ? "left" : "right"] = {{"clavicle", node(a.clavicle)},
                                          {"upper", node(a.upper)},
                                          {"lower", node(a.lower)},
                                          {"hand", node(a.hand)}};
  }
  nlohmann::json spine = nlohmann::json::array();
  for (const int s : c.body.spine) spine.push_back(node(s));
  j["body"] = {
      {"arms", arms}, {"spine", spine}, {"neck", node(c.body.neck)}, {"head", node(c.body.head)}};
  j["joint_nodes"] = file.joint_nodes;
  return j;
}

std::string in_dir(const std::string& dir, const std::string& file) {
  std::string path = dir;
  path += '/';
  path += file;
  return path;
}

bool write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(out);
}

// A goal for the planner: the pelvis's goal in body heights and degrees, and the options forced.
struct PlannerGoal {
  std::string name;
  float dx_bh, dy_bh, gamma_deg;
  const char* foot;      // "auto", "left", "right"
  const char* strategy;  // "auto", "line_of_sight", "shortest_path"
};

std::vector<PlannerGoal> planner_goals() {
  return {
      {"plan_side_left_auto", -0.2f, 0.0f, 0.0f, "auto", "auto"},
      {"plan_forward_right_foot", 0.0f, 0.3f, 0.0f, "right", "auto"},
      {"plan_back_left_45", 0.1f, -0.15f, 45.0f, "left", "auto"},
      {"plan_turn_90_in_place", 0.0f, 0.0f, 90.0f, "auto", "auto"},
      {"plan_diag_135_line_of_sight", 0.2f, 0.25f, -135.0f, "auto", "line_of_sight"},
      {"plan_diag_135_shortest_path", 0.2f, 0.25f, -135.0f, "auto", "shortest_path"},
      {"plan_left_180_right_foot", -0.25f, 0.1f, 180.0f, "right", "shortest_path"},
      {"plan_far_forward_line_of_sight", -0.1f, 0.38f, 90.0f, "left", "line_of_sight"},
  };
}

// One animation to write: its name, what the checks log of its goal, and its plan for a body
// height (empty error) or why there is none.
struct Item {
  std::string name;
  nlohmann::json goal;
  std::function<std::string(float body_height_m, Plan& plan)> make;
};

std::vector<Item> items() {
  std::vector<Item> out;
  for (const auto& g : holostep::test::fixture_goals()) {
    out.push_back({g.name,
                   {{"name", g.name},
                    {"source", "fixture"},
                    {"dx_bh", g.dx_bh},
                    {"dy_bh", g.dy_bh},
                    {"turn_deg", g.turn_deg},
                    {"pivots", g.pivots}},
                   [g](float bh, Plan& plan) {
                     plan = holostep::test::make_fixture_plan(g, bh);
                     return std::string();
                   }});
  }
  static const holostep::runtime::ModelPtr model = holostep::runtime::load_default_model().value();
  for (const auto& g : planner_goals()) {
    out.push_back(
        {g.name,
         {{"name", g.name},
          {"source", "planner"},
          {"dx_bh", g.dx_bh},
          {"dy_bh", g.dy_bh},
          {"turn_deg", g.gamma_deg},
          {"foot", g.foot},
          {"strategy", g.strategy}},
         [g](float bh, Plan& plan) {
           const nlohmann::json request = {{"to", {g.dx_bh * bh, g.dy_bh * bh, g.gamma_deg}},
                                           {"body_height_m", bh},
                                           {"foot", g.foot},
                                           {"strategy", g.strategy}};
           holostep::runtime::PlanRequestSpec spec;
           const auto parsed = holostep::runtime::parse_plan_request_json(request.dump(), spec);
           if (!parsed.ok) return parsed.error;
           std::string error;
           holostep::runtime::plan_from_spec(spec, model.get(), {}, plan, error);
           return error;
         }});
  }
  return out;
}

// `only`: the goals to write (empty = all of them).
int write_character(const std::string& label, const std::string& out_dir, float fps,
                    const std::string& baseline_clip, const std::function<gltf::LoadResult()>& load,
                    nlohmann::json& index, const std::vector<std::string>& only = {}) {
  for (const auto& item : items()) {
    if (!only.empty() && std::find(only.begin(), only.end(), item.name) == only.end()) continue;
    gltf::LoadResult loaded = load();
    if (!loaded.file) {
      std::cerr << loaded.error << "\n";
      return 1;
    }
    gltf::CharacterFile& file = *loaded.file;
    const std::string name = label + "__" + item.name;
    Plan plan;
    if (const std::string why = item.make(file.character.rest_height_m, plan); !why.empty()) {
      std::cerr << name << ": cannot plan: " << why << "\n";
      return 1;
    }
    gltf::ExportOptions options;
    options.fps = fps;
    gltf::ExportSummary summary;
    std::string err = gltf::add_plan_animation(file, plan, holostep::runtime::MotionSettings{},
                                               options, &summary);
    std::string bytes;
    if (err.empty()) err = gltf::to_glb(file, &bytes);
    if (err.empty() && !write_bytes(in_dir(out_dir, name + ".glb"), bytes)) err = "cannot write";
    // The baseline on a fresh copy (the character's own clips as they came).
    gltf::LoadResult again = load();
    if (err.empty() && !again.file) err = again.error;
    std::string base_bytes;
    if (err.empty()) {
      gltf::ExportOptions base = options;
      base.animation_name = "baseline";
      base.keep_clips = false;
      err = gltf::add_baseline_animation(*again.file, plan, baseline_clip, base);
    }
    if (err.empty()) err = gltf::to_glb(*again.file, &base_bytes);
    if (err.empty() && !write_bytes(in_dir(out_dir, name + ".baseline.glb"), base_bytes)) {
      err = "cannot write";
    }
    if (!err.empty()) {
      std::cerr << name << ": " << err << "\n";
      return 1;
    }
    nlohmann::json side;
    side["name"] = name;
    side["character"] = label;
    side["goal"] = item.goal;
    side["file"] = name + ".glb";
    side["baseline"] = name + ".baseline.glb";
    side["baseline_clip"] = baseline_clip.empty() ? "rest pose" : baseline_clip;
    side["fps"] = fps;
    side["body_height_m"] = file.character.rest_height_m;
    // A file left in the character's own units (no scale node): metres per world unit.
    side["metres_per_world_unit"] = file.units_node < 0 ? file.metres_per_unit : 1.0f;
    side["rest_pose"] = file.rest_pose;
    side["layered_clip"] = file.character.layer_name;
    side["animation"] = options.animation_name;
    side["rig"] = rig_json(file);
    side["plan"] = plan_json(plan);
    side["solver"] = {{"keys", summary.key_count},
                      {"reach_limited_keys", summary.reach_limited_keys},
                      {"max_reach_fraction", summary.max_reach_fraction}};
    std::ofstream(in_dir(out_dir, name + ".json")) << side.dump(1) << "\n";
    index.push_back(name + ".json");
    std::cout << name << ": " << summary.key_count << " keys, " << summary.channel_count
              << " channels, " << summary.duration_s << " s, max reach "
              << summary.max_reach_fraction << ", knee " << summary.min_knee_flexion_deg << ".."
              << summary.max_knee_flexion_deg << " deg, " << summary.reach_limited_keys
              << " reach-limited keys\n";
  }
  return 0;
}

int run(int argc, char** argv) {
  std::string out_dir;
  std::string shared;
  float fps = 60.0f;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--out") {
      out_dir = argv[i + 1];
    } else if (a == "--shared") {
      shared = argv[i + 1];
    } else if (a == "--fps") {
      fps = std::stof(argv[i + 1]);
    }
  }
  if (out_dir.empty()) {
    std::cerr << "usage: holostep_motion_fixtures --out DIR [--shared DIR] [--fps 60]\n";
    return 2;
  }
  std::filesystem::create_directories(out_dir);
  const char* require = std::getenv("HOLOSTEP_REQUIRE_SHARED_DATA");
  const bool required = require != nullptr && std::string(require) == "1";
  const auto shared_file = [&shared, required](const std::string& rel, std::string* path) {
    *path = shared + "/" + rel;
    if (!shared.empty() && std::filesystem::is_regular_file(*path)) return true;
    std::cerr << "shared data not present: " << rel
              << (required ? " (HOLOSTEP_REQUIRE_SHARED_DATA=1: failing)" : " (left out)") << "\n";
    return false;
  };
  nlohmann::json index = nlohmann::json::array();
  int rc = write_character(
      "mannequin", out_dir, fps, "",
      [] { return gltf::load_character_model(gltf::make_mannequin(), "mannequin", {}); }, index);
  std::string rigged;
  if (rc == 0 && shared_file("gltf-rigged-figure/RiggedFigure.glb", &rigged)) {
    rc = write_character(
        "rigged_figure", out_dir, fps, "0",
        [&rigged] { return gltf::load_character_file(rigged, {}); }, index);
  } else if (required) {
    rc = 1;
  }
  std::string robot;
  if (rc == 0 && shared_file("gltf-quaternius-robot/robot.glb", &robot)) {
    rc = write_character(
        "robot", out_dir, fps, "Robot_Walking",
        [&robot] {
          gltf::LoadOptions o;
          o.metres_per_unit = 0.4f;
          o.layer_clip = "Robot_Idle";
          return gltf::load_character_file(robot, o);
        },
        index);
  } else if (required) {
    rc = 1;
  }
  // The developer corpus (gltf-rig-corpus/SOURCE.md): every humanoid, each as a user loads it
  // (defaults: units read or assumed, the idle clip layered), on two goals to keep CI lean.
  struct Corpus {
    const char* label;
    const char* file;
    const char* baseline;  // its walk, or "" (rest pose)
  };
  const Corpus corpus[] = {
      {"xbot", "gltf-rig-corpus/Xbot.glb", "walk"},
      {"soldier", "gltf-rig-corpus/Soldier.glb", "Walk"},
      {"readyplayerme", "gltf-rig-corpus/readyplayer.me.glb", ""},
      {"robot_expressive", "gltf-rig-corpus/RobotExpressive.glb", "Walking"},
      {"cesium_man", "gltf-rig-corpus/CesiumMan.gltf", "0"},
      {"vrm1", "gltf-rig-corpus/Example_vrm1.vrm", ""},
  };
  const std::vector<std::string> corpus_goals = {"forward_left_45", "plan_diag_135_shortest_path"};
  for (const Corpus& c : corpus) {
    std::string path;
    if (rc != 0) break;
    if (!shared_file(c.file, &path)) {
      if (required) rc = 1;
      continue;
    }
    rc = write_character(
        c.label, out_dir, fps, c.baseline,
        [path] {
          gltf::LoadOptions o;
          o.layer_clip = gltf::kLayerIdleClip;
          return gltf::load_character_file(path, o);
        },
        index, corpus_goals);
  }
  std::ofstream(out_dir + "/index.json") << index.dump(1) << "\n";
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "holostep_motion_fixtures: " << e.what() << "\n";
    return 1;
  }
}
