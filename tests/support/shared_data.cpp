#include "tests/support/shared_data.h"

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace holostep::test {

std::string shared_path(const std::string& relative) {
  const std::filesystem::path p = std::filesystem::path(HOLOSTEP_SHARED_DATA) / relative;
  std::error_code ec;
  return std::filesystem::exists(p, ec) ? p.string() : std::string();
}

bool shared_data_required() {
  const char* v = std::getenv("HOLOSTEP_REQUIRE_SHARED_DATA");
  return v != nullptr && std::string(v) == "1";
}

std::string temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = tag;
  if (info != nullptr) name += std::string("_") + info->test_suite_name() + "_" + info->name();
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("holostep_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string source_path(const std::string& relative) {
  return (std::filesystem::path(HOLOSTEP_SOURCE_DIR) / relative).string();
}

}  // namespace holostep::test
