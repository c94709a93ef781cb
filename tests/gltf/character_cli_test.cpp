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
  // Renamed and folded up (turned 180 degrees), without a bind pose to fall back on: neither its
  // name nor its shape reads as a leg.
  tinygltf::Model no_leg = mannequin_without_ibms();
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
  const CliRun bare = run_holostep({"character", path, "--json"}, dir);
  ASSERT_EQ(bare.status, 0) << bare.err;
  const nlohmann::json j = nlohmann::json::parse(bare.out);
  EXPECT_NEAR(j["metres_per_unit"].get<double>(), 1.75 / 4.5594, 1e-4);
  EXPECT_EQ(j["units_from"], "assumed body height 1.75 m");
  EXPECT_TRUE(j["scale_node"].is_null());
  const CliRun text = run_holostep({"character", path}, dir);
  EXPECT_NE(text.out.find("--body-height"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("--metres-per-unit"), std::string::npos) << text.out;
  const CliRun r = run_holostep({"character", path, "--metres-per-unit", "0.4"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("foot not below the shin"), std::string::npos) << r.out;
}

TEST(CharacterCli, TheIdleClipIsLayeredByDefaultAndNoneKeepsTheRestPose) {
  HOLOSTEP_SHARED_FILE(xbot, "gltf-rig-corpus/Xbot.glb");
  const std::string dir = temp_dir("character_cli_idle");
  const CliRun d = run_holostep({"character", xbot, "--json"}, dir);
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(nlohmann::json::parse(d.out)["layered_clip"], "idle");
  const CliRun none = run_holostep({"character", xbot, "--json", "--layer-clip", "none"}, dir);
  ASSERT_EQ(none.status, 0) << none.err;
  EXPECT_TRUE(nlohmann::json::parse(none.out)["layered_clip"].is_null());
  const CliRun walk = run_holostep({"character", xbot, "--layer-clip", "walk"}, dir);
  EXPECT_NE(walk.out.find("upper body: the clip 'walk' layered"), std::string::npos) << walk.out;
  // animate / step say it too.
  const CliRun step =
      run_holostep({"step", "--to", "0,0.3,0", "--character", xbot, "--out", dir + "/x.glb"}, dir);
  ASSERT_EQ(step.status, 0) << step.err;
  EXPECT_NE(step.out.find("the idle clip 'idle' is layered"), std::string::npos) << step.out;
}

TEST(CharacterCli, CorpusFilesToRefuseEachSayWhy) {
  // SOURCE.md: a quadruped, a Draco-only robot, a morph-only bird; and a folder, an empty file
  // and a text file given as characters. Exit status 2, the file named, nothing written.
  HOLOSTEP_SHARED_FILE(fox, "gltf-rig-corpus/Fox.glb");
  HOLOSTEP_SHARED_FILE(draco, "gltf-rig-corpus/BrainStem_draco.glb");
  HOLOSTEP_SHARED_FILE(bird, "gltf-rig-corpus/Flamingo.glb");
  HOLOSTEP_SHARED_FILE(text, "gltf-rig-corpus/SOURCE.md");
  const std::string dir = temp_dir("character_cli_refusals");
  const std::string folder = text.substr(0, text.find_last_of('/'));
  const std::string empty = dir + "/empty.glb";
  write(empty, "");
  const std::pair<std::string, std::string> cases[] = {
      {fox, "not a humanoid"},
      {draco, "the file requires the glTF extension KHR_draco_mesh_compression"},
      {bird, "the file has no skin: its meshes move by morph targets"},
      {text, "not a glTF file"},
      {folder, "is a directory"},
      {empty, "the file is empty"},
  };
  for (const auto& [path, reason] : cases) {
    const std::string out = dir + "/out.glb";
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"character", path, "--out", out},
          std::vector<std::string>{"step", "--to", "0.1,0.2,30", "--character", path, "--out",
                                   out}}) {
      const CliRun r = run_holostep(args, dir);
      EXPECT_EQ(r.status, 2) << path << ": " << r.err;
      EXPECT_NE(r.err.find(path + ": " + reason), std::string::npos) << r.err;
      EXPECT_FALSE(std::filesystem::exists(out)) << path;
    }
  }
}

}  // namespace
}  // namespace holostep::test
