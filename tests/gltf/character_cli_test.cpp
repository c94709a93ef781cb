// `holostep character` on good and bad files: exit status 2 with the file and the reason on
// bad input, and no output file left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "runtime/gltf/mannequin.h"
#include "tests/cli/cli_run.h"
#include "tests/gltf/gltf_fixtures.h"

namespace holostep::test {
namespace {

void write(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(CharacterCli, MannequinIsWrittenAndReadBack) {
  const std::string dir = temp_dir("character_cli_ok");
  const std::string out = dir + "/mannequin.glb";
  const CliRun a = run_holostep({"character", "--out", out}, dir);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.out.find("pelvis pelvis"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("left  arm: clavicle clavicle_l (node 8), upper upperarm_l (node 9), "
                       "lower lowerarm_l (node 10), hand hand_l (node 11)"),
            std::string::npos)
      << a.out;
  EXPECT_NE(a.out.find("spine: spine_01 (node 3), spine_02 (node 4), spine_03 (node 5)"),
            std::string::npos)
      << a.out;
  EXPECT_NE(a.out.find("neck neck_01 (node 6), head head (node 7) (from joint names)"),
            std::string::npos)
      << a.out;
  const CliRun b = run_holostep({"character", out, "--json"}, dir);
  ASSERT_EQ(b.status, 0) << b.err;
  const nlohmann::json j = nlohmann::json::parse(b.out);
  EXPECT_EQ(j["schema"], "holostep.character/1");
  EXPECT_EQ(j["skin"]["joints"], 23);
  EXPECT_NEAR(j["rest_height_m"].get<double>(), 1.75, 1e-4);
  EXPECT_EQ(j["legs"]["left"]["ankle"]["name"], "foot_l");
  EXPECT_EQ(j["body"]["arms"]["right"]["upper"]["name"], "upperarm_r");
  EXPECT_EQ(j["body"]["arms"]["right"]["hand"]["node"], 15);
  EXPECT_EQ(j["body"]["spine"].size(), 3u);
  EXPECT_EQ(j["body"]["head"]["name"], "head");
  EXPECT_EQ(j["found_from"]["legs"], "joint names");
  EXPECT_EQ(j["found_from"]["arms"], "joint names");
}

TEST(CharacterCli, BadFilesExitTwoNamingTheFileAndLeaveNoOutput) {
  const std::string dir = temp_dir("character_cli_bad");
  tinygltf::Model no_skin = runtime::gltf::make_mannequin();
  no_skin.skins.clear();
  no_skin.nodes[0].skin = -1;
  tinygltf::Model no_leg = runtime::gltf::make_mannequin();
  // Renamed and folded up (turned 180 degrees): neither its name nor its shape reads as a leg.
  no_leg.nodes[static_cast<std::size_t>(node_named(no_leg, "thigh_r"))].name = "bone_7";
  no_leg.nodes[static_cast<std::size_t>(node_named(no_leg, "bone_7"))].rotation = {1, 0, 0, 0};
  const std::string good = to_glb_bytes(runtime::gltf::make_mannequin());
  struct Bad {
    std::string file;
    std::string bytes;
    std::string reason;
  };
  const std::vector<Bad> cases = {
      {"no_skin.glb", to_glb_bytes(no_skin), "no skin"},
      {"no_leg.glb", to_glb_bytes(no_leg), "no right leg"},
      {"truncated.glb", good.substr(0, good.size() / 2), "cannot read as glTF"},
      {"empty.glb", "", "empty"},
      {"cycle.gltf",
       R"({"asset": {"version": "2.0"}, "nodes": [{"name": "a", "children": [1]},
           {"name": "b", "children": [0]}], "skins": [{"joints": [0, 1]}]})",
       "cycle"},
      {"inf.gltf",
       R"({"asset": {"version": "2.0"}, "nodes": [{"name": "a", "translation": [0, 1e999, 0]}],
           "skins": [{"joints": [0]}]})",
       ""},
  };
  for (const Bad& b : cases) {
    const std::string path = dir + "/" + b.file;
    write(path, b.bytes);
    const std::string out = dir + "/" + b.file + ".out.glb";
    const CliRun r = run_holostep({"character", path, "--out", out}, dir);
    EXPECT_EQ(r.status, 2) << b.file << ": " << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(b.reason), std::string::npos) << b.file << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << b.file;
  }
  const CliRun missing = run_holostep({"character", dir + "/nowhere.glb"}, dir);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("cannot open"), std::string::npos) << missing.err;
}

TEST(CharacterCli, RobotWithItsUnits) {
  HOLOSTEP_SHARED_FILE(path, "gltf-quaternius-robot/robot.glb");
  const std::string dir = temp_dir("character_cli_robot");
  const CliRun bare = run_holostep({"character", path}, dir);
  EXPECT_EQ(bare.status, 2);
  EXPECT_NE(bare.err.find("--metres-per-unit"), std::string::npos) << bare.err;
  const CliRun r = run_holostep({"character", path, "--metres-per-unit", "0.4"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("foot not below the shin"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace holostep::test
