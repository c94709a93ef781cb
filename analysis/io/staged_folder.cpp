#include "analysis/io/staged_folder.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>
#include <utility>

namespace holostep::io {
namespace {

namespace fs = std::filesystem;

// What may be replaced: nothing there, an empty folder, or a folder holding the marker file.
Result<bool> check_replaceable(const fs::path& out, const std::string& shown,
                               const std::string& marker) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return false;
  if (!fs::is_directory(out, ec)) return ReadError{shown, "", "exists and is not a folder"};
  if (fs::is_empty(out, ec) || fs::is_regular_file(out / marker, ec)) return true;
  return ReadError{shown, "",
                   "exists and is not an earlier output of this command (no " + marker +
                       "): refusing to replace it; choose another --out"};
}

}  // namespace

StagedFolder::StagedFolder(std::string target, std::string shown, std::string partial,
                           std::string marker)
    : target_(std::move(target)),
      shown_(std::move(shown)),
      partial_(std::move(partial)),
      marker_(std::move(marker)) {}

StagedFolder::StagedFolder(StagedFolder&& other) noexcept
    : target_(std::move(other.target_)),
      shown_(std::move(other.shown_)),
      partial_(std::move(other.partial_)),
      marker_(std::move(other.marker_)),
      committed_(other.committed_) {
  other.partial_.clear();
}

StagedFolder& StagedFolder::operator=(StagedFolder&& other) noexcept {
  if (this != &other) {
    discard();
    target_ = std::move(other.target_);
    shown_ = std::move(other.shown_);
    partial_ = std::move(other.partial_);
    marker_ = std::move(other.marker_);
    committed_ = other.committed_;
    other.partial_.clear();
  }
  return *this;
}

StagedFolder::~StagedFolder() { discard(); }

void StagedFolder::discard() {
  if (committed_ || partial_.empty()) return;
  std::error_code ec;
  fs::remove_all(partial_, ec);
  partial_.clear();
}

namespace {

// ".<name>.<pid>.<what>" beside `out`: hidden, and this process's own. Appended piece by piece:
// GCC 12 warns (-Wrestrict, a known false positive) on "." + std::string + ... chains.
fs::path hidden_sibling(const fs::path& out, const char* what) {
  std::string name = ".";
  name += out.filename().string();
  name += '.';
  name += std::to_string(::getpid());
  name += '.';
  name += what;
  return out.parent_path() / name;
}

}  // namespace

Result<StagedFolder> StagedFolder::begin(const std::string& target, const std::string& marker) {
  if (target.empty()) return ReadError{target, "", "no output folder given"};
  std::error_code ec;
  fs::path out = fs::absolute(fs::path(target), ec).lexically_normal();
  if (ec) return ReadError{target, "", "cannot resolve: " + ec.message()};
  if (!out.has_filename()) out = out.parent_path();  // "dir/" -> "dir"
  if (out == out.root_path()) return ReadError{target, "", "is the root folder"};
  auto replaceable = check_replaceable(out, target, marker);
  if (!replaceable) return replaceable.error();
  fs::create_directories(out.parent_path(), ec);
  if (ec) return ReadError{out.parent_path().string(), "", "cannot create: " + ec.message()};
  const fs::path partial = hidden_sibling(out, "partial");
  fs::remove_all(partial, ec);
  if (!fs::create_directory(partial, ec)) {
    return ReadError{partial.string(), "", "cannot create: " + ec.message()};
  }
  return StagedFolder(out.string(), target, partial.string(), marker);
}

Result<bool> StagedFolder::commit() {
  if (committed_) return true;
  const fs::path out(target_);
  // Checked again: the target may have appeared since begin().
  auto replaceable = check_replaceable(out, shown_, marker_);
  if (!replaceable) return replaceable.error();
  const bool exists = *replaceable;
  std::error_code ec;
  const fs::path old = hidden_sibling(out, "old");
  if (exists) {
    fs::remove_all(old, ec);
    fs::rename(out, old, ec);
    if (ec) return ReadError{shown_, "", "cannot move the earlier folder aside: " + ec.message()};
  }
  fs::rename(partial_, out, ec);
  if (ec) {
    const std::string why = ec.message();
    if (exists) fs::rename(old, out, ec);
    return ReadError{shown_, "", "cannot move the new folder into place: " + why};
  }
  committed_ = true;
  partial_.clear();
  if (exists) fs::remove_all(old, ec);
  return true;
}

}  // namespace holostep::io
