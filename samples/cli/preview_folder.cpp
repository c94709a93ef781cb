// Assembling a preview folder (see preview_folder.h).
#include "samples/cli/preview_folder.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <system_error>

#include "analysis/io/atomic_file.h"

namespace holostep::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kInstallHint =
    "install three.js with `bash scripts/install-node-deps.sh`, then build the holostep target "
    "(it stages samples/viewer into build/share/holostep/viewer), or point HOLOSTEP_VIEWER_DIR at "
    "a staged viewer";

// Asset stems are file names: keep letters, digits, '-', '_' and '.'.
std::string file_stem(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_' || c == '.';
    out += keep ? c : '_';
  }
  if (out.empty() || out[0] == '.') out.insert(0, "item");
  return out;
}

bool is_preview_folder(const fs::path& dir) {
  std::ifstream in(dir / "preview.json");
  if (!in) return false;
  const json j = json::parse(in, nullptr, false);
  return j.is_object() && j.value("schema", "") == "holostep.preview/1";
}

io::Result<bool> copy_into(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  if (!ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec)
    return io::ReadError{to.string(), "", "cannot copy " + from.string() + ": " + ec.message()};
  return true;
}

constexpr const char* kModuleFiles[] = {"holostep_wasm.js", "holostep_wasm.wasm"};

// Fills `dir` (fresh); any failure leaves it for the caller to remove.
io::Result<bool> fill_folder(const fs::path& dir, const std::string& viewer_dir,
                             const std::vector<std::string>& files,
                             const std::vector<PreviewItem>& items) {
  for (const std::string& f : files) {
    auto copied = copy_into(fs::path(viewer_dir) / f, dir / f);
    if (!copied) return copied.error();
  }
  json manifest = {{"schema", "holostep.preview/1"}, {"items", json::array()}};
  const auto module_dir = find_module_dir(viewer_dir);
  if (module_dir) {
    for (const char* f : kModuleFiles) {
      auto copied = copy_into(fs::path(module_dir.value()) / f, dir / "wasm" / f);
      if (!copied) return copied.error();
    }
    manifest["module"] = "wasm/holostep_wasm.js";
  } else {
    manifest["module"] = nullptr;
    manifest["module_note"] = module_dir.error().message();
  }
  std::map<std::string, std::string> character_files;  // text -> asset, each written once
  std::set<std::string> stems;
  for (const PreviewItem& item : items) {
    std::string stem = file_stem(item.name);
    for (int n = 2; !stems.insert(stem).second; ++n)
      stem = file_stem(item.name) + "-" + std::to_string(n);
    json entry = {{"name", item.name},
                  {"glb", "assets/" + stem + ".glb"},
                  {"plan", "assets/" + stem + ".plan.json"},
                  {"take", nullptr}};
    std::vector<std::pair<std::string, std::string>> copies = {{item.glb_path, entry["glb"]},
                                                               {item.plan_path, entry["plan"]}};
    if (!item.take_path.empty()) {
      entry["take"] = "assets/" + stem + ".take.json";
      copies.emplace_back(item.take_path, entry["take"]);
    }
    if (!item.take_motion_path.empty()) {
      entry["take_motion"] = "assets/" + stem + ".motion.json";
      copies.emplace_back(item.take_motion_path, entry["take_motion"]);
    } else {
      entry["take_motion"] = nullptr;
    }
    if (!item.obstacles_path.empty()) {
      entry["obstacles"] = "assets/" + stem + ".obstacles.json";
      copies.emplace_back(item.obstacles_path, entry["obstacles"]);
    }
    if (item.foot_joints) {
      entry["foot_joints"] = {{"left", item.foot_joints->first},
                              {"right", item.foot_joints->second}};
    }
    if (!item.skeleton_json.empty()) {
      auto [it, fresh] =
          character_files.emplace(item.skeleton_json, "assets/" + stem + ".skeleton.json");
      if (fresh) {
        std::error_code ec;
        fs::create_directories((dir / it->second).parent_path(), ec);
        auto written = io::write_atomically((dir / it->second).string(), item.skeleton_json);
        if (!written) return written.error();
      }
      entry["skeleton"] = it->second;
    } else {
      entry["skeleton"] = nullptr;
      entry["skeleton_note"] = item.skeleton_note;
    }
    for (const auto& [from, to] : copies) {
      auto copied = copy_into(from, dir / to);
      if (!copied) return copied.error();
    }
    manifest["items"].push_back(entry);
  }
  return io::write_atomically((dir / "preview.json").string(), manifest.dump(2) + "\n");
}

}  // namespace

io::Result<std::string> find_viewer_dir() {
  if (const char* env = std::getenv("HOLOSTEP_VIEWER_DIR"); env != nullptr && *env != '\0') {
    if (!fs::is_regular_file(fs::path(env) / "files.txt")) {
      return io::ReadError{env, "", "HOLOSTEP_VIEWER_DIR has no staged viewer (no files.txt)"};
    }
    return std::string(env);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    return io::ReadError{"/proc/self/exe", "",
                         "cannot find the running executable: " + ec.message()};
  const fs::path dir =
      (exe.parent_path() / ".." / "share" / "holostep" / "viewer").lexically_normal();
  if (!fs::is_regular_file(dir / "files.txt")) {
    return io::ReadError{dir.string(), "", std::string("no staged viewer here: ") + kInstallHint};
  }
  return dir.string();
}

io::Result<std::string> find_module_dir(const std::string& viewer_dir) {
  const fs::path dir = (fs::path(viewer_dir) / ".." / "wasm").lexically_normal();
  for (const char* f : kModuleFiles) {
    if (!fs::is_regular_file(dir / f)) {
      return io::ReadError{(dir / f).string(), "",
                           "the WebAssembly module is not built (emscripten was missing when the "
                           "build ran: bash scripts/install-deps.sh, then build again); the page "
                           "has no interactive mode"};
    }
  }
  return dir.string();
}

io::Result<std::vector<std::string>> viewer_files(const std::string& viewer_dir) {
  const fs::path listing = fs::path(viewer_dir) / "files.txt";
  std::ifstream in(listing);
  if (!in) return io::ReadError{listing.string(), "", "cannot open the staged viewer's file list"};
  std::vector<std::string> files;
  std::string missing;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (line.find("..") != std::string::npos || line[0] == '/') {
      return io::ReadError{listing.string(), "", "lists a path outside the viewer: " + line};
    }
    if (!fs::is_regular_file(fs::path(viewer_dir) / line))
      missing += (missing.empty() ? "" : ", ") + line;
    files.push_back(line);
  }
  if (!missing.empty()) {
    return io::ReadError{viewer_dir, "",
                         "the staged viewer lacks " + missing + ": " + kInstallHint};
  }
  if (files.empty()) return io::ReadError{listing.string(), "", "is empty"};
  return files;
}

io::Result<bool> write_preview_folder(const std::string& viewer_dir,
                                      const std::vector<PreviewItem>& items,
                                      const std::string& out_dir) {
  auto files = viewer_files(viewer_dir);
  if (!files) return files.error();
  if (items.empty()) return io::ReadError{out_dir, "", "nothing to preview (no items)"};
  std::error_code ec;
  fs::path out = fs::absolute(fs::path(out_dir), ec).lexically_normal();
  if (out.has_filename() == false) out = out.parent_path();  // "dir/" -> "dir"
  const bool exists = fs::exists(out, ec);
  if (exists) {
    if (!fs::is_directory(out, ec)) return io::ReadError{out_dir, "", "exists and is not a folder"};
    if (!fs::is_empty(out, ec) && !is_preview_folder(out)) {
      return io::ReadError{out_dir, "",
                           "exists and is not a HoloStep preview folder (no preview.json): "
                           "refusing to replace it; choose another --out"};
    }
  }
  fs::create_directories(out.parent_path(), ec);
  if (ec) return io::ReadError{out.parent_path().string(), "", "cannot create: " + ec.message()};

  // Hidden siblings of DIR (same file system, so the renames are atomic).
  std::string tag = ".";
  tag += out.filename().string();
  tag += '.';
  tag += std::to_string(::getpid());
  const fs::path partial = out.parent_path() / (tag + ".partial");
  const fs::path old = out.parent_path() / (tag + ".old");
  fs::remove_all(partial, ec);
  if (!fs::create_directory(partial, ec)) {
    return io::ReadError{partial.string(), "", "cannot create: " + ec.message()};
  }
  auto filled = fill_folder(partial, viewer_dir, *files, items);
  if (!filled) {
    fs::remove_all(partial, ec);
    return filled.error();
  }
  // Swap in: an earlier preview moves aside first, and comes back if the new one cannot move in.
  if (exists) {
    fs::rename(out, old, ec);
    if (ec) {
      fs::remove_all(partial, ec);
      return io::ReadError{out_dir, "", "cannot move the earlier preview aside"};
    }
  }
  fs::rename(partial, out, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove_all(partial, ec);
    if (exists) fs::rename(old, out, ec);
    return io::ReadError{out_dir, "", "cannot move the new preview into place: " + why};
  }
  if (exists) fs::remove_all(old, ec);
  return true;
}

}  // namespace holostep::cli
