// Writing a preview folder: the staged viewer (page + three.js files), the inputs as assets and
// preview.json (holostep.preview/1) naming them. The folder appears whole or not at all: it is
// assembled beside DIR and renamed into place. docs/viewer.md.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/io/read_error.h"

namespace holostep::cli {

// One repositioning the page can show (a folder may hold several; the page offers a list).
struct PreviewItem {
  std::string name;  // shown in the page; also the stem of its asset files
  std::string glb_path;
  std::string plan_path;
  std::string take_path;         // empty: none
  std::string take_motion_path;  // the take's holostep.take-motion/1, or empty
  std::string obstacles_path;    // holostep.obstacles/1 the plan kept clear of; empty: none
  std::optional<std::pair<std::string, std::string>> foot_joints;  // left, right
  // The character as the WebAssembly module drives it (holostep.skeleton/1, preview_character.h)
  // for the page's interactive mode; empty with `skeleton_note` saying why there is none.
  std::string skeleton_json;
  std::string skeleton_note;
};

// The WebAssembly module staged beside the viewer (../wasm: holostep_wasm.js and .wasm), or an
// error saying why there is none (emscripten was not installed when the build ran).
io::Result<std::string> find_module_dir(const std::string& viewer_dir);

// The staged viewer: $HOLOSTEP_VIEWER_DIR when set, else ../share/holostep/viewer beside the
// running executable (build/bin/holostep -> build/share/holostep/viewer, and the same layout
// under an install prefix). The error says where it looked and how to stage it.
io::Result<std::string> find_viewer_dir();
// The files the staged viewer lists in files.txt, each checked present (relative paths).
io::Result<std::vector<std::string>> viewer_files(const std::string& viewer_dir);

// Writes `out_dir` with the viewer, the WebAssembly module when staged (wasm/; without it the
// page has no interactive mode and the manifest says why) and every item's files (copied byte
// for byte; identical character files once). An existing out_dir is replaced only when it is
// empty or an earlier preview (it holds a preview.json).
io::Result<bool> write_preview_folder(const std::string& viewer_dir,
                                      const std::vector<PreviewItem>& items,
                                      const std::string& out_dir);

}  // namespace holostep::cli
