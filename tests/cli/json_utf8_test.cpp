// Every JSON the CLI writes is valid UTF-8 whatever the input: labels and parameter names of a
// damaged file, and file names, may hold bytes that are not UTF-8 (before, `inspect --json`
// aborted on an error message holding them). nlohmann::json::parse refuses invalid UTF-8, so
// parsing the output is the check.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/io/writers.h"
#include "tests/cli/cli_run.h"
#include "tests/io/c3d_bytes.h"

namespace holostep::test {
namespace {

using nlohmann::json;

const std::string kReplacement = "\xEF\xBF\xBD";  // U+FFFD

io::Capture three_markers() {
  io::Capture c;
  c.rate_hz = 100;
  c.frames = 10;
  for (const char* label : {"MKA", "MKB", "MKC"}) {
    io::Trajectory t;
    t.label = label;
    for (std::size_t f = 0; f < c.frames; ++f) t.xyz.insert(t.xyz.end(), {0.1f, 0.2f, 0.3f});
    c.markers.push_back(std::move(t));
  }
  return c;
}

bool parses(const std::string& text, json& out) {
  try {
    out = json::parse(text);
    return true;
  } catch (const json::exception&) {
    return false;
  }
}

TEST(JsonUtf8, InspectJsonStaysValidOnLabelsErrorsAndFileNamesThatAreNotUtf8) {
  const std::string dir = temp_dir("json_utf8");
  const std::string good = dir + "/good.c3d";
  ASSERT_TRUE(io::write_c3d(three_markers(), good).ok());
  const Bytes bytes = read_bytes(good);
  const Record labels = find_record(bytes, "POINT", "LABELS");
  const Record used = find_record(bytes, "POINT", "USED");

  // 1. A readable file whose first label is Latin-1 "É\xFF" plus a lone continuation byte.
  Bytes label_bytes = bytes;
  label_bytes[labels.data] = 0xC9;
  label_bytes[labels.data + 1] = 0xFF;
  label_bytes[labels.data + 2] = 0x80;
  const std::string odd_label = dir + "/odd_label.c3d";
  write_bytes(odd_label, label_bytes);

  // 2. A damaged parameter whose name holds such bytes: the error message quotes it.
  Bytes damaged = bytes;
  damaged[used.start + 2] = 0xE9;  // "USED" -> "\xE9SED"
  damaged[used.type_byte] = 3;     // unknown element type: an error inside the declared section
  const std::string broken = dir + "/broken.c3d";
  write_bytes(broken, damaged);

  // 3. A Latin-1 file name.
  const std::string latin1_name = dir + "/caf\xE9.c3d";
  write_bytes(latin1_name, bytes);

  const CliRun run = run_holostep({"inspect", "--json", odd_label, broken, latin1_name}, dir);
  EXPECT_EQ(run.status, 1) << run.err;  // the damaged file is an error, the others are read
  json reports;
  ASSERT_TRUE(parses(run.out, reports)) << "inspect --json wrote invalid JSON/UTF-8:\n"
                                        << run.out << run.err;
  ASSERT_EQ(reports.size(), 3u);
  ASSERT_FALSE(reports[0].contains("error")) << reports[0];
  EXPECT_EQ(reports[0]["markers"][0], kReplacement + kReplacement + kReplacement);
  EXPECT_EQ(reports[0]["markers"][1], "MKB");
  ASSERT_TRUE(reports[1].contains("error"));
  const std::string error = reports[1]["error"];
  EXPECT_NE(error.find(kReplacement + "SED has unknown element type 3"), std::string::npos)
      << error;
  EXPECT_FALSE(reports[2].contains("error")) << reports[2];
  EXPECT_EQ(reports[2]["file"], dir + "/caf" + kReplacement + ".c3d");
}

TEST(JsonUtf8, AnalyzeWritesValidTakeJsonForALatin1FileName) {
  const std::string dir = temp_dir("json_utf8_analyze");
  const std::string take = dir + "/pas-c\xF4t\xE9.c3d";  // Latin-1 "pas-côté"
  const CliRun synth =
      run_holostep({"synth", "--out", take, "--scenario", "side-step-right", "--rate", "120"}, dir);
  ASSERT_EQ(synth.status, 0) << synth.err;
  const CliRun run = run_holostep({"analyze", take, "--out", dir + "/out", "--quiet"}, dir);
  ASSERT_EQ(run.status, 0) << run.err;
  std::vector<std::string> written;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/out")) {
    written.push_back(e.path().string());
  }
  ASSERT_EQ(written.size(), 1u);
  json j;
  ASSERT_TRUE(parses(slurp(written[0]), j)) << written[0];
  EXPECT_EQ(j["schema"], "holostep.take/1");
  EXPECT_NE(j.dump().find(kReplacement), std::string::npos);  // the name's two Latin-1 bytes
  EXPECT_GE(j["stances"].size(), 2u);
}

}  // namespace
}  // namespace holostep::test
