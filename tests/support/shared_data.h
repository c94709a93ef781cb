// Access to ../shared/data for tests: skip with a clear message when absent (a user's clone), fail
// when HOLOSTEP_REQUIRE_SHARED_DATA=1 (CI).
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace holostep::test {

// Absolute path of a file or folder under ../shared/data, or "" if it does not exist.
std::string shared_path(const std::string& relative);
bool shared_data_required();
// A fresh, empty temporary directory for one test (removed by the OS's tmp cleaning, not by us).
std::string temp_dir(const std::string& tag);
std::string source_path(const std::string& relative);  // file in the project tree

}  // namespace holostep::test

// Declares `var` as the path of shared data file `rel`, or skips / fails the test.
#define HOLOSTEP_SHARED_FILE(var, rel)                                                       \
  const std::string var = ::holostep::test::shared_path(rel);                                \
  if (var.empty()) {                                                                         \
    if (::holostep::test::shared_data_required()) {                                          \
      FAIL() << "missing shared data file " << (rel) << " (HOLOSTEP_REQUIRE_SHARED_DATA=1)"; \
    } else {                                                                                 \
      GTEST_SKIP() << "shared data not present: " << (rel)                                   \
                   << " (place ../shared/data beside the project to run this test)";         \
    }                                                                                        \
  }
