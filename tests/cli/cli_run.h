// Runs the built `holostep` binary for the CLI tests and captures what it prints.
#pragma once

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "tests/support/shared_data.h"

namespace holostep::test {

struct CliRun {
  int status = -1;  // exit status, or -1 if the program did not exit normally
  std::string out;
  std::string err;
};

// $HOLOSTEP_BIN (set by tests/CMakeLists.txt for ctest) or the build tree's bin/ folder.
inline std::string holostep_binary() {
  const char* bin = std::getenv("HOLOSTEP_BIN");
  return std::string(bin != nullptr ? bin : HOLOSTEP_BINARY_DIR "/bin") + "/holostep";
}

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline CliRun run_holostep(const std::vector<std::string>& args, const std::string& scratch_dir) {
  const std::string out = scratch_dir + "/stdout.txt";
  const std::string err = scratch_dir + "/stderr.txt";
  // Built with a stream: GCC 12 flags `" " + std::string` chains with a false -Wrestrict.
  std::ostringstream cmd;
  cmd << shell_quote(holostep_binary());
  for (const auto& a : args) cmd << ' ' << shell_quote(a);
  cmd << " >" << shell_quote(out) << " 2>" << shell_quote(err) << " </dev/null";
  const int raw = std::system(cmd.str().c_str());
  CliRun r;
  r.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace holostep::test
