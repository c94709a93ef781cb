// Characters: load (glTF file, memory, built-in mannequin), joints, rest pose, destroy.
#include <fstream>
#include <memory>
#include <string>

#include "holostep/holostep.h"
#include "plugin/src/arg_checks.h"
#include "plugin/src/c_conversions.h"
#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/mannequin.h"

using namespace holostep::plugin;
namespace rt = holostep::runtime;
namespace gltf = holostep::runtime::gltf;

namespace {

// The loader's options from the C struct (NULL: the defaults). `rig_map` receives the parsed map
// the options point at.
gltf::LoadOptions load_options(const holostep_character_options* options, gltf::RigMap* rig_map,
                               std::string* base_dir) {
  gltf::LoadOptions o;
  if (options == nullptr) return o;
  require_size(options->size, sizeof(holostep_character_options), "options",
               "holostep_character_options");
  require_finite(options->metres_per_unit, "options->metres_per_unit");
  if (options->metres_per_unit < 0.0f) {
    fail(HOLOSTEP_ERROR_INVALID_ARGUMENT,
         "options->metres_per_unit: " + std::to_string(options->metres_per_unit) +
             " is negative (0 guesses the unit from the rest height)");
  }
  o.metres_per_unit = options->metres_per_unit;
  if (options->skin != nullptr) o.skin = options->skin;
  if (options->layer_clip != nullptr) o.layer_clip = options->layer_clip;
  if (options->base_dir != nullptr) *base_dir = options->base_dir;
  if (options->rig_map_json != nullptr) {
    const std::string error = gltf::parse_rig_map(options->rig_map_json, rig_map);
    if (!error.empty()) fail(HOLOSTEP_ERROR_BAD_DATA, "options->rig_map_json: " + error);
    o.rig_map = rig_map;
  }
  return o;
}

void issue_character(gltf::LoadResult loaded, const std::string& source, holostep_character** out) {
  if (loaded.file == nullptr) fail(HOLOSTEP_ERROR_BAD_DATA, loaded.error);
  auto object = std::make_shared<CharacterObject>();
  object->character = std::move(loaded.file->character);
  object->source = source;
  issue<holostep_character>(std::move(object), out);
}

std::size_t joint_count_of(const CharacterObject& c) {
  return static_cast<std::size_t>(c.character.joint_count());
}

}  // namespace

int holostep_character_load_file(const char* path, const holostep_character_options* options,
                                 holostep_character** out) noexcept {
  return guarded("holostep_character_load_file", [&] {
    require_pointer(path, "path");
    require_pointer(out, "out");
    gltf::RigMap rig_map;
    std::string base_dir;
    const gltf::LoadOptions o = load_options(options, &rig_map, &base_dir);
    if (!std::ifstream(path, std::ios::binary)) {
      fail(HOLOSTEP_ERROR_IO, std::string(path) + ": cannot be opened");
    }
    issue_character(gltf::load_character_file(path, o), path, out);
  });
}

int holostep_character_load_memory(const void* data, size_t size, const char* name,
                                   const holostep_character_options* options,
                                   holostep_character** out) noexcept {
  return guarded("holostep_character_load_memory", [&] {
    require_pointer(data, "data");
    require_pointer(out, "out");
    gltf::RigMap rig_map;
    std::string base_dir;
    const gltf::LoadOptions o = load_options(options, &rig_map, &base_dir);
    const std::string source = name == nullptr ? "<memory>" : name;
    const std::string bytes(static_cast<const char*>(data), size);
    issue_character(gltf::load_character_bytes(bytes, source, base_dir, o), source, out);
  });
}

int holostep_character_load_mannequin(holostep_character** out) noexcept {
  return guarded("holostep_character_load_mannequin", [&] {
    require_pointer(out, "out");
    issue_character(gltf::load_character_model(gltf::make_mannequin(), "mannequin", {}),
                    "mannequin", out);
  });
}

int holostep_character_info_get(const holostep_character* character,
                                holostep_character_info* out) noexcept {
  return guarded("holostep_character_info_get", [&] {
    const auto c = lookup(character, "character");
    require_pointer(out, "out");
    require_size(out->size, sizeof(holostep_character_info), "out", "holostep_character_info");
    const rt::Character& ch = c->character;
    holostep_character_info info{};
    info.size = sizeof(holostep_character_info);
    info.joint_count = ch.joint_count();
    info.pelvis = ch.pelvis;
    info.root_motion = ch.root_motion;
    for (int f = 0; f < 2; ++f) {
      const rt::LegJoints& leg = ch.legs[static_cast<std::size_t>(f)].joints;
      info.legs[f][0] = leg.hip;
      info.legs[f][1] = leg.knee;
      info.legs[f][2] = leg.ankle;
      info.legs[f][3] = leg.toe;
    }
    info.rest_height_m = ch.rest_height_m;
    info.ground_height_m = ch.ground_height_m;
    *out = info;
  });
}

int holostep_character_joint_count(const holostep_character* character, int32_t* count) noexcept {
  return guarded("holostep_character_joint_count", [&] {
    const auto c = lookup(character, "character");
    require_pointer(count, "count");
    *count = c->character.joint_count();
  });
}

int holostep_character_joint_name(const holostep_character* character, int32_t index, char* out,
                                  size_t out_size, size_t* written) noexcept {
  return guarded("holostep_character_joint_name", [&] {
    const auto c = lookup(character, "character");
    require_range(index, 0, c->character.joint_count() - 1, "index");
    write_text(c->character.names[static_cast<std::size_t>(index)], out, out_size, written);
  });
}

int holostep_character_find_joint(const holostep_character* character, const char* name,
                                  int32_t* index) noexcept {
  return guarded("holostep_character_find_joint", [&] {
    const auto c = lookup(character, "character");
    require_pointer(name, "name");
    require_pointer(index, "index");
    const int i = c->character.find(name);
    if (i < 0) {
      fail(HOLOSTEP_ERROR_NOT_FOUND,
           std::string("name: ") + c->source + " has no joint named '" + name + "'");
    }
    *index = i;
  });
}

int holostep_character_parents(const holostep_character* character, int32_t* out, size_t capacity,
                               size_t* written) noexcept {
  return guarded("holostep_character_parents", [&] {
    const auto c = lookup(character, "character");
    const std::size_t n = joint_count_of(*c);
    require_capacity(out, capacity, n, written, "out");
    for (std::size_t j = 0; j < n; ++j) out[j] = c->character.parents[j];
  });
}

int holostep_character_rest_pose(const holostep_character* character,
                                 holostep_joint_transform* locals, float* models,
                                 size_t joint_capacity) noexcept {
  return guarded("holostep_character_rest_pose", [&] {
    const auto c = lookup(character, "character");
    if (locals == nullptr && models == nullptr) {
      fail(HOLOSTEP_ERROR_NULL_POINTER, "locals and models: both NULL (give at least one)");
    }
    const std::size_t n = joint_count_of(*c);
    if (joint_capacity < n) {
      fail(HOLOSTEP_ERROR_BUFFER_TOO_SMALL, "joint_capacity: " + std::to_string(joint_capacity) +
                                                ", the character has " + std::to_string(n) +
                                                " joints");
    }
    for (std::size_t j = 0; j < n; ++j) {
      if (locals != nullptr) locals[j] = to_c(c->character.rest_locals[j]);
      if (models != nullptr) to_c_matrix(c->character.rest_models[j], models + j * 16);
    }
  });
}

int holostep_character_destroy(holostep_character* character) noexcept {
  return guarded("holostep_character_destroy", [&] { release(character, "character"); });
}
