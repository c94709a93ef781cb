// An output folder that appears whole or not at all: it is filled in a hidden sibling
// (`.NAME.<pid>.partial`, same file system) and renamed into place by commit(); until then the
// target is untouched, and a StagedFolder destroyed uncommitted removes what it had written. An
// existing target is replaced only when it is empty or holds `marker` (an earlier output of the
// same kind), so a mistyped --out never deletes someone's files.
#pragma once

#include <string>

#include "analysis/io/read_error.h"

namespace holostep::io {

class StagedFolder {
 public:
  // Checks `target` (a folder that may be replaced, or absent) and creates the hidden sibling.
  static Result<StagedFolder> begin(const std::string& target, const std::string& marker);

  StagedFolder(StagedFolder&& other) noexcept;
  StagedFolder& operator=(StagedFolder&& other) noexcept;
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  ~StagedFolder();

  // Where to write (the hidden sibling), and where it will be.
  const std::string& path() const { return partial_; }
  const std::string& target() const { return target_; }

  // Swaps the folder in: an earlier one moves aside first, and comes back if the new one cannot
  // move in; then the earlier one is removed.
  Result<bool> commit();

 private:
  StagedFolder(std::string target, std::string shown, std::string partial, std::string marker);
  void discard();

  std::string target_;  // absolute
  std::string shown_;   // as the caller gave it, for messages
  std::string partial_;
  std::string marker_;
  bool committed_ = false;
};

}  // namespace holostep::io
