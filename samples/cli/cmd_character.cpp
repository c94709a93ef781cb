// `holostep character [FILE...] [--skin S] [--rig-map M] [--metres-per-unit U] [--json]
// [--out F.glb]`: what HoloStep reads of each skinned character (skin, units, rest height, the
// pelvis and legs it found, the joint map, the assumptions it made), or of the built-in
// mannequin when no file is given; --out (one character) writes it as a GLB (the mannequin's only
// file form). A bad file is reported and the others still are; exit status 2 when any character
// cannot be driven (the message names the file and why), 1 when the output cannot be written.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/io/atomic_file.h"
#include "runtime/gltf/animation_export.h"
#include "samples/cli/character_source.h"
#include "samples/cli/commands.h"

namespace holostep::cli {
namespace {

struct CharacterCommandArgs {
  std::vector<std::string> files;
  CharacterArgs character;
  bool json = false;
  std::string out;
};

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string joint_text(const runtime::gltf::CharacterFile& f, int joint) {
  if (joint < 0) return "none";
  const std::string& name = f.character.names[static_cast<std::size_t>(joint)];
  return (name.empty() ? std::string("(unnamed)") : name) + " (node " +
         std::to_string(f.joint_nodes[static_cast<std::size_t>(joint)]) + ")";
}

nlohmann::json joint_json(const runtime::gltf::CharacterFile& f, int joint) {
  if (joint < 0) return nullptr;
  return {{"joint", joint},
          {"node", f.joint_nodes[static_cast<std::size_t>(joint)]},
          {"name", f.character.names[static_cast<std::size_t>(joint)]}};
}

int show_character(const CharacterCommandArgs& args) {
  runtime::gltf::LoadResult loaded = load_character(args.character);
  if (!loaded.file) {
    std::cerr << "holostep character: " << loaded.error << "\n";
    return 2;
  }
  runtime::gltf::CharacterFile& f = *loaded.file;
  const runtime::Character& c = f.character;
  const tinygltf::Skin& skin = f.model.skins[static_cast<std::size_t>(f.skin)];
  if (args.json) {
    nlohmann::json j;
    j["schema"] = "holostep.character/1";
    j["source"] = f.source;
    j["skin"] = {{"index", f.skin}, {"name", skin.name}, {"joints", c.joint_count()}};
    j["metres_per_unit"] = f.metres_per_unit;
    j["rest_height_m"] = c.rest_height_m;
    j["rest_from"] = f.rest_from_mesh ? "skinned mesh" : "joints";
    j["ground_height_m"] = c.ground_height_m;
    j["rest_facing_deg"] = c.rest_facing_rad * 180.0 / 3.14159265358979323846;
    j["pelvis"] = joint_json(f, c.pelvis);
    j["root_motion"] = joint_json(f, c.root_motion);
    for (int side = 0; side < 2; ++side) {
      const runtime::LegRig& l = c.legs[static_cast<std::size_t>(side)];
      j["legs"][side == 0 ? "left" : "right"] = {{"hip", joint_json(f, l.joints.hip)},
                                                 {"knee", joint_json(f, l.joints.knee)},
                                                 {"ankle", joint_json(f, l.joints.ankle)},
                                                 {"toe", joint_json(f, l.joints.toe)},
                                                 {"thigh_m", l.thigh_length_m},
                                                 {"shin_m", l.shin_length_m},
                                                 {"foot_below_shin", l.ankle_below_knee}};
    }
    nlohmann::json body;
    for (int side = 0; side < 2; ++side) {
      const runtime::ArmJoints& a = c.body.arms[static_cast<std::size_t>(side)];
      body["arms"][side == 0 ? "left" : "right"] = {{"clavicle", joint_json(f, a.clavicle)},
                                                    {"upper", joint_json(f, a.upper)},
                                                    {"lower", joint_json(f, a.lower)},
                                                    {"hand", joint_json(f, a.hand)}};
    }
    body["spine"] = nlohmann::json::array();
    for (const int s : c.body.spine) body["spine"].push_back(joint_json(f, s));
    body["neck"] = joint_json(f, c.body.neck);
    body["head"] = joint_json(f, c.body.head);
    j["body"] = body;
    j["found_from"] = {{"legs", f.legs_from},
                       {"arms", f.arms_from},
                       {"spine", f.spine_from},
                       {"head", f.head_from}};
    j["joint_nodes"] = f.joint_nodes;
    j["animations"] = nlohmann::json::array();
    for (const auto& a : f.model.animations) j["animations"].push_back(a.name);
    j["notes"] = f.notes;
    std::cout << j.dump(1) << "\n";
  } else {
    std::cout << "character " << character_label(args.character) << ": skin " << f.skin
              << (skin.name.empty() ? "" : " '" + skin.name + "'") << " (" << c.joint_count()
              << " joints), " << fixed(f.metres_per_unit, 4) << " m per unit, rest height "
              << fixed(c.rest_height_m, 3) << " m (from the "
              << (f.rest_from_mesh ? "skinned mesh" : "joints") << "), ground at y "
              << fixed(c.ground_height_m, 3) << " m\n";
    std::cout << "  pelvis " << joint_text(f, c.pelvis) << "; root motion on "
              << joint_text(f, c.root_motion) << "\n";
    for (int side = 0; side < 2; ++side) {
      const runtime::LegRig& l = c.legs[static_cast<std::size_t>(side)];
      std::cout << "  " << (side == 0 ? "left " : "right") << " leg: hip "
                << joint_text(f, l.joints.hip) << ", knee " << joint_text(f, l.joints.knee)
                << ", ankle " << joint_text(f, l.joints.ankle) << ", toe "
                << joint_text(f, l.joints.toe) << "; thigh " << fixed(l.thigh_length_m, 3)
                << " m, shin " << fixed(l.shin_length_m, 3) << " m"
                << (l.ankle_below_knee ? "" : "; foot not below the shin (placed directly)")
                << "\n";
    }
    std::cout << "  legs from " << f.legs_from << "\n";
    for (int side = 0; side < 2; ++side) {
      const runtime::ArmJoints& a = c.body.arms[static_cast<std::size_t>(side)];
      std::cout << "  " << (side == 0 ? "left " : "right") << " arm: clavicle "
                << joint_text(f, a.clavicle) << ", upper " << joint_text(f, a.upper) << ", lower "
                << joint_text(f, a.lower) << ", hand " << joint_text(f, a.hand) << "\n";
    }
    std::cout << "  arms from " << f.arms_from << "\n";
    std::cout << "  spine:";
    if (c.body.spine.empty()) std::cout << " none";
    for (std::size_t i = 0; i < c.body.spine.size(); ++i) {
      std::cout << (i == 0 ? " " : ", ") << joint_text(f, c.body.spine[i]);
    }
    std::cout << " (from " << f.spine_from << ")\n";
    std::cout << "  neck " << joint_text(f, c.body.neck) << ", head " << joint_text(f, c.body.head)
              << " (from " << f.head_from << ")\n";
    std::cout << "  animations: " << f.model.animations.size() << "\n";
    for (const std::string& n : f.notes) std::cout << "  note: " << n << "\n";
  }
  if (!args.out.empty()) {
    std::string bytes;
    const std::string err = runtime::gltf::to_glb(f, &bytes);
    if (!err.empty()) {
      std::cerr << "holostep character: " << err << "\n";
      return 1;
    }
    auto written = io::write_atomically(args.out, bytes);
    if (!written) {
      std::cerr << "holostep character: " << written.error().message() << "\n";
      return 1;
    }
    if (!args.json) std::cout << "  written to " << args.out << "\n";
  }
  return 0;
}

int run_character(const CharacterCommandArgs& args) {
  if (args.files.size() > 1 && !args.out.empty()) {
    std::cerr << "holostep character: --out takes one character, " << args.files.size()
              << " given\n";
    return 2;
  }
  if (args.files.empty()) return show_character(args);
  int status = 0;
  for (const std::string& f : args.files) {
    CharacterCommandArgs one = args;
    one.character.file = f;
    status = std::max(status, show_character(one));
  }
  return status;
}

}  // namespace

void register_character(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CharacterCommandArgs>();
  CLI::App* cmd = app.add_subcommand(
      "character", "Show how HoloStep reads a skinned glTF character (or the built-in mannequin)");
  cmd->add_option("files", args->files,
                  "Skinned glTF/GLB characters (default: the built-in mannequin)");
  add_character_options(cmd, args->character, false);
  cmd->add_flag("--json", args->json, "Print JSON (holostep.character/1)");
  cmd->add_option("--out", args->out, "Also write the character as GLB (e.g. the mannequin)");
  cmd->callback([args, &exit_code] { exit_code = run_character(*args); });
}

}  // namespace holostep::cli
