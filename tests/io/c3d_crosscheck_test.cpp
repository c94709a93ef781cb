// Cross-check of read_c3d against an independent reader: tests/fixtures/c3d_reference.json holds
// values decoded by tests/tools/c3d_numpy.py (pure numpy, written separately from the C++ code)
// for every C3D file of the shared data. Regenerate with tests/tools/make_c3d_reference.py.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/io/readers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

using nlohmann::json;

constexpr double kMetreTolerance = 1e-6;
constexpr double kAnalogTolerance = 1e-4;
constexpr double kTimeTolerance = 1e-6;

const json& reference() {
  static const json doc = [] {
    std::ifstream in(test::source_path("tests/fixtures/c3d_reference.json"));
    return in ? json::parse(in) : json::object();
  }();
  return doc;
}

std::vector<std::string> reference_paths() {
  std::vector<std::string> paths;
  if (reference().contains("files")) {
    for (const auto& f : reference()["files"]) paths.push_back(f["path"].get<std::string>());
  }
  return paths;
}

const json& entry_for(const std::string& rel) {
  for (const auto& f : reference()["files"]) {
    if (f["path"] == rel) return f;
  }
  static const json none;
  return none;
}

// Largest deviations seen in one file, printed so docs/validation.md can quote them.
struct Deviation {
  double xyz = 0.0, analog = 0.0, time = 0.0;
  std::size_t samples = 0;
};

// Capture stores samples as float: allow its rounding on top of the absolute tolerance.
double float_tolerance(double absolute, double value) {
  return absolute + std::abs(value) * 1.2e-7;
}

bool has_warning(const Capture& c, const std::string& fragment) {
  return std::any_of(c.warnings.begin(), c.warnings.end(),
                     [&](const std::string& w) { return w.find(fragment) != std::string::npos; });
}

void expect_samples(const std::vector<Trajectory>& tracks, const json& samples, double tolerance,
                    double residual_factor, const std::string& what, Deviation& dev) {
  for (const auto& s : samples) {
    const std::size_t index = s["index"].get<std::size_t>();
    ASSERT_LT(index, tracks.size()) << what << " " << s["label"];
    const Trajectory& t = tracks[index];
    EXPECT_EQ(t.label, s["label"].get<std::string>()) << what << " #" << index;
    if (s.contains("kind")) {
      EXPECT_EQ(t.kind, s["kind"].get<std::string>()) << t.label;
    }
    const auto& frames = s["frames"];
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const std::size_t f = frames[i].get<std::size_t>();
      ASSERT_LT(f, t.frames()) << t.label;
      const json& xyz = s["xyz"][i];
      if (xyz.is_null()) {
        EXPECT_FALSE(t.valid(f)) << t.label << " frame " << f << " should be missing";
        continue;
      }
      ASSERT_TRUE(t.valid(f)) << t.label << " frame " << f << " should be valid";
      for (int k = 0; k < 3; ++k) {
        const double want = xyz[k].get<double>();
        dev.xyz = std::max(dev.xyz, std::abs(t.xyz[3 * f + k] - want));
        ++dev.samples;
        EXPECT_NEAR(t.xyz[3 * f + k], want, float_tolerance(tolerance, want))
            << what << " " << t.label << " frame " << f << " axis " << k;
      }
      if (!t.residual.empty()) {
        const double want = s["residual"][i].get<double>() * residual_factor;
        EXPECT_NEAR(t.residual[f], want, float_tolerance(tolerance, want))
            << "residual of " << t.label << " frame " << f;
      }
    }
  }
}

class C3dCrossCheck : public ::testing::TestWithParam<std::string> {};

TEST_P(C3dCrossCheck, MatchesIndependentNumpyReader) {
  const std::string rel = GetParam();
  HOLOSTEP_SHARED_FILE(path, rel);
  const json& ref = entry_for(rel);
  ASSERT_FALSE(ref.is_null());
  auto cap = read_c3d(path);
  if (ref.contains("refused")) {
    // Broken beyond repair (SOURCE.md): both readers refuse it, the C++ one naming the file.
    ASSERT_FALSE(cap.ok()) << rel << " read, but the numpy reader refuses it: " << ref["refused"];
    EXPECT_EQ(cap.error().file, path);
    std::printf("crosscheck %s: refused by both (%s)\n", rel.c_str(),
                cap.error().message().c_str());
    return;
  }
  ASSERT_TRUE(cap.ok()) << cap.error().message();

  EXPECT_EQ(cap->format, "c3d");
  EXPECT_EQ(cap->processor, ref["processor"].get<std::string>());
  EXPECT_EQ(cap->point_storage, ref["point_storage"].get<std::string>());
  EXPECT_EQ(cap->source_units, ref["units"].get<std::string>());
  EXPECT_NEAR(cap->rate_hz, ref["rate_hz"].get<double>(), 1e-9);
  EXPECT_EQ(cap->frames, ref["frames"].get<std::size_t>());
  EXPECT_EQ(cap->first_frame, ref["first_frame"].get<long>());

  std::vector<std::string> labels;
  for (const auto& m : cap->markers) labels.push_back(m.label);
  EXPECT_EQ(labels, ref["marker_labels"].get<std::vector<std::string>>());
  ASSERT_EQ(cap->computed.size(), ref["computed"].size());
  for (std::size_t i = 0; i < cap->computed.size(); ++i) {
    EXPECT_EQ(cap->computed[i].label, ref["computed"][i]["label"].get<std::string>());
    EXPECT_EQ(cap->computed[i].kind, ref["computed"][i]["kind"].get<std::string>());
  }
  for (const auto& m : cap->markers) ASSERT_EQ(m.frames(), cap->frames) << m.label;

  const double unit = ref["metres_per_unit"].get<double>();
  // Where the file disagrees with itself, the C++ reader says what it read instead.
  if (!ref["notes"]["parameter_section"].empty()) {
    EXPECT_TRUE(has_warning(*cap, "parameter section ends at byte")) << rel;
  }
  if (!ref["notes"]["frames"].get<std::string>().empty()) {
    EXPECT_TRUE(has_warning(*cap, "frames but the data section holds")) << rel;
  }
  Deviation dev;
  expect_samples(cap->markers, ref["marker_samples"], kMetreTolerance, unit, rel + " marker", dev);
  const double marker_dev = dev.xyz;
  // Computed points keep the file's values (degrees, newtons...): no unit scaling.
  expect_samples(cap->computed, ref["computed_samples"], kMetreTolerance, 1.0, rel + " computed",
                 dev);
  dev.xyz = marker_dev;  // computed points are not in metres; report the markers' deviation

  EXPECT_NEAR(cap->analog_rate_hz, ref["analog_rate_hz"].get<double>(), 1e-9);
  ASSERT_EQ(cap->analogs.size(), ref["analog_labels"].size());
  for (std::size_t c = 0; c < cap->analogs.size(); ++c) {
    EXPECT_EQ(cap->analogs[c].label, ref["analog_labels"][c].get<std::string>());
  }
  for (const auto& s : ref["analog_samples"]) {
    const auto ch = s["channel"].get<std::size_t>();
    const auto k = s["sample"].get<std::size_t>();
    ASSERT_LT(ch, cap->analogs.size());
    ASSERT_LT(k, cap->analogs[ch].values.size());
    const double want = s["value"].get<double>();
    dev.analog = std::max(dev.analog, std::abs(cap->analogs[ch].values[k] - want));
    EXPECT_NEAR(cap->analogs[ch].values[k], want, float_tolerance(kAnalogTolerance, want))
        << rel << " analog " << cap->analogs[ch].label << " sample " << k;
  }

  ASSERT_EQ(cap->force_plates.size(), ref["plates"].size());
  for (std::size_t p = 0; p < cap->force_plates.size(); ++p) {
    const auto& want = ref["plates"][p];
    EXPECT_EQ(cap->force_plates[p].type, want["type"].get<int>());
    EXPECT_EQ(cap->force_plates[p].channels, want["channels"].get<std::vector<int>>());
    EXPECT_EQ(cap->force_plates[p].vertical_channel, want["vertical_channel"].get<int>());
    EXPECT_EQ(cap->force_plates[p].vertical_sum_channels,
              want["vertical_sum_channels"].get<std::vector<int>>());
  }

  // EVENT-group events are required; a reader may add header events only for files without them.
  const json& events =
      !ref["events"].empty() || cap->events.empty() ? ref["events"] : ref["header_events"];
  ASSERT_EQ(cap->events.size(), events.size()) << rel;
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(cap->events[i].label, events[i]["label"].get<std::string>());
    if (events[i].contains("context")) {
      EXPECT_EQ(cap->events[i].context, events[i]["context"].get<std::string>());
    }
    EXPECT_NEAR(cap->events[i].time_s, events[i]["time_s"].get<double>(), kTimeTolerance)
        << rel << " event " << i;
    dev.time =
        std::max(dev.time, std::abs(cap->events[i].time_s - events[i]["time_s"].get<double>()));
  }
  // One scale step: the resolution of the stored coordinates (|POINT:SCALE| in the file's unit).
  const double step_m = std::abs(ref["point_scale"].get<double>()) * unit;
  std::printf(
      "crosscheck %s: %zu coordinates, max |dxyz| %.2g m (%.2g scale steps); max |danalog| %.2g; "
      "max |dt| %.2g s\n",
      rel.c_str(), dev.samples, dev.xyz, step_m > 0 ? dev.xyz / step_m : 0.0, dev.analog, dev.time);
}

INSTANTIATE_TEST_SUITE_P(SharedData, C3dCrossCheck, ::testing::ValuesIn(reference_paths()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name;
                           for (char c : info.param) {
                             name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           }
                           return name;
                         });

TEST(C3dCrossCheckFixture, CoversEveryReferenceFolder) {
  // The fixture must exist and span every format variant, or the cross-check proves little.
  const auto paths = reference_paths();
  ASSERT_GE(paths.size(), 20u) << "tests/fixtures/c3d_reference.json missing or short";
  std::vector<std::string> seen;
  for (const auto& f : reference()["files"]) {
    if (f.contains("refused")) continue;
    seen.push_back(f["processor"].get<std::string>() + "/" + f["point_storage"].get<std::string>());
  }
  for (const char* variant :
       {"intel/float", "intel/integer", "dec/float", "dec/integer", "mips/float", "mips/integer"}) {
    EXPECT_NE(std::find(seen.begin(), seen.end(), variant), seen.end()) << variant;
  }
}

TEST(C3dCrossCheckFixture, CoversEveryFileOfTheVendorCorpus) {
  // A file added to the corpus without regenerating the fixture would go unchecked.
  HOLOSTEP_SHARED_FILE(source, "c3d-vendor-corpus/SOURCE.md");
  const auto paths = reference_paths();
  std::size_t files = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(source).parent_path())) {
    std::string ext = e.path().extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".c3d") continue;
    ++files;
    const std::string rel = "c3d-vendor-corpus/" + e.path().filename().string();
    EXPECT_NE(std::find(paths.begin(), paths.end(), rel), paths.end())
        << rel << " is not in tests/fixtures/c3d_reference.json (run make_c3d_reference.py)";
  }
  EXPECT_EQ(files, 27u) << "SOURCE.md lists 27 C3D files";
}

}  // namespace
}  // namespace holostep::io
