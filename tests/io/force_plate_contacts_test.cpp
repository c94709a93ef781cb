// Force-plate contacts: a hand-made record with known answers, then the shared
// gait files against their EVENT labels and against the independent reference
// contacts of groundtruth-dev.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/io/force_plate_contacts.h"
#include "analysis/io/readers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

// --- Hand-made records
// -------------------------------------------------------------------------

constexpr double kAnalogHz = 1000.0;
constexpr std::size_t kSamples = 2000;
constexpr float kUnloadedN = 18.0f;  // a plate reading +18 N with nothing on it

// Unloaded noise of +-4 N around +18 N: above 20 N in absolute terms a quarter
// of the time, so only a subtracted baseline keeps it from becoming contacts.
float unloaded(std::size_t k) {
  static constexpr float kNoise[4] = {4.0f, 0.0f, -4.0f, 0.0f};
  return kUnloadedN + kNoise[k % 4];
}

Capture plate_capture(const std::vector<float>& fz) {
  Capture c;
  c.format = "synthetic";
  c.rate_hz = 100.0;
  c.frames = fz.size() / 10;
  c.analog_rate_hz = kAnalogHz;
  static const char* const kLabels[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  for (int ch = 0; ch < 6; ++ch) {
    c.analogs.push_back(
        AnalogChannel{kLabels[ch], "N", ch == 2 ? fz : std::vector<float>(fz.size())});
  }
  ForcePlate p;
  p.type = 2;
  p.channels = {0, 1, 2, 3, 4, 5};
  p.vertical_channel = 2;
  p.corners = {0.6f, 0.0f, 0.0f, 0.6f, 0.4f, 0.0f, 0.0f, 0.4f, 0.0f, 0.0f, 0.0f, 0.0f};
  c.force_plates.push_back(p);
  return c;
}

// Sets samples [begin, end) to a load of `newtons` (pressing down reads
// negative, as on C3D plates).
void load(std::vector<float>& fz, std::size_t begin, std::size_t end, float newtons) {
  for (std::size_t k = begin; k < end; ++k) fz[k] = unloaded(k) - newtons;
}

std::vector<float> unloaded_record() {
  std::vector<float> fz(kSamples);
  for (std::size_t k = 0; k < kSamples; ++k) fz[k] = unloaded(k);
  return fz;
}

TEST(PlateContactsSynthetic, StepWithOffsetGivesOneContactAndIgnoresSpike) {
  auto fz = unloaded_record();
  load(fz, 500, 1200, 650.0f);   // 0.500-1.199 s stance
  load(fz, 1500, 1530, 300.0f);  // 30 ms knock
  const auto contacts = plate_contacts(plate_capture(fz));
  ASSERT_EQ(contacts.size(), 1u);
  const PlateContact& c = contacts[0];
  EXPECT_EQ(c.plate, 0);
  EXPECT_DOUBLE_EQ(c.start_s, 0.5);
  EXPECT_DOUBLE_EQ(c.end_s, 1.199);
  EXPECT_TRUE(c.complete);
  // The median lies inside the unloaded noise band, whatever sample it lands
  // on.
  EXPECT_GE(c.baseline_n, kUnloadedN - 4.0);
  EXPECT_LE(c.baseline_n, kUnloadedN + 4.0);
  EXPECT_NEAR(c.peak_n, 650.0 + (c.baseline_n - (kUnloadedN - 4.0)), 1e-3);
  EXPECT_EQ(c.foot, "");  // no events, no markers: nothing to name the foot by
}

TEST(PlateContactsSynthetic, MinimumDurationCountsSamples) {
  auto fz = unloaded_record();
  load(fz, 300, 350, 400.0f);  // 50 samples = 50 ms: kept
  load(fz, 900, 949, 400.0f);  // 49 ms: dropped
  const auto contacts = plate_contacts(plate_capture(fz));
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_DOUBLE_EQ(contacts[0].start_s, 0.3);
  EXPECT_DOUBLE_EQ(contacts[0].end_s, 0.349);
}

TEST(PlateContactsSynthetic, ContactsCutByTheRecordAreIncomplete) {
  auto fz = unloaded_record();
  load(fz, 0, 200, 500.0f);
  load(fz, 800, 1000, 500.0f);
  load(fz, 1800, kSamples, 500.0f);
  const auto contacts = plate_contacts(plate_capture(fz));
  ASSERT_EQ(contacts.size(), 3u);
  EXPECT_FALSE(contacts[0].complete);
  EXPECT_DOUBLE_EQ(contacts[0].start_s, 0.0);
  EXPECT_TRUE(contacts[1].complete);
  EXPECT_FALSE(contacts[2].complete);
  EXPECT_DOUBLE_EQ(contacts[2].end_s, (kSamples - 1) / kAnalogHz);
}

TEST(PlateContactsSynthetic, ThresholdAndDurationAreSettings) {
  auto fz = unloaded_record();
  load(fz, 500, 530, 300.0f);
  PlateContactSettings s;
  s.min_duration_s = 0.02;
  EXPECT_EQ(plate_contacts(plate_capture(fz), s).size(), 1u);
  s.threshold_n = 400.0;
  EXPECT_TRUE(plate_contacts(plate_capture(fz), s).empty());
}

Trajectory still_marker(const std::string& label, std::size_t frames, float x, float y, float z) {
  Trajectory t;
  t.label = label;
  for (std::size_t f = 0; f < frames; ++f) t.xyz.insert(t.xyz.end(), {x, y, z});
  return t;
}

TEST(PlateContactsSynthetic, FootFromEventsElseFromMarkers) {
  auto fz = unloaded_record();
  load(fz, 500, 1200, 650.0f);
  Capture c = plate_capture(fz);
  // Left heel over the plate but high, right heel beside it but lower: the
  // outline decides.
  c.markers.push_back(still_marker("Sub:LHEE", c.frames, 0.3f, 0.2f, 0.15f));
  c.markers.push_back(still_marker("Sub:RHEE", c.frames, 0.9f, 0.2f, 0.05f));
  c.events.push_back({"Foot Strike", "Right", 0.53});

  auto contacts = plate_contacts(c);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].foot, "right");
  EXPECT_EQ(contacts[0].foot_rule, "events");

  PlateContactSettings markers_only;
  markers_only.use_events = false;
  contacts = plate_contacts(c, markers_only);
  EXPECT_EQ(contacts[0].foot, "left");
  EXPECT_EQ(contacts[0].foot_rule, "markers over plate");

  c.events[0].time_s = 0.57;  // 70 ms after the start: does not bracket this contact
  EXPECT_EQ(plate_contacts(c)[0].foot, "left");

  c.force_plates[0].corners.clear();  // no outline: the lower heel is the stance heel
  contacts = plate_contacts(c);
  EXPECT_EQ(contacts[0].foot, "right");
  EXPECT_EQ(contacts[0].foot_rule, "lowest heel");
}

TEST(PlateContactsSynthetic, BaselineOfAMostlyLoadedRecordIsItsUnloadedLevel) {
  // A treadmill plate: loaded 70% of the time (the median is a loaded value),
  // exactly 0 otherwise.
  std::vector<float> fz(1000, 0.0f);
  for (std::size_t k = 0; k < 700; ++k) {
    fz[k] = 700.0f + 100.0f * static_cast<float>(std::sin(0.05 * static_cast<double>(k)));
  }
  EXPECT_EQ(plate_baseline(fz, 20.0), 0.0);
  const auto contacts = plate_contacts(plate_capture(fz));
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_DOUBLE_EQ(contacts[0].end_s, 0.699);
  EXPECT_FALSE(contacts[0].complete);
}

TEST(PlateContactsSynthetic, NoPlatesOrBadChannelGiveNoContacts) {
  Capture none;
  EXPECT_TRUE(plate_contacts(none).empty());
  auto fz = unloaded_record();
  load(fz, 500, 1200, 650.0f);
  Capture c = plate_capture(fz);
  c.force_plates[0].vertical_channel = 17;
  EXPECT_TRUE(plate_contacts(c).empty());
}

// --- Shared gait files
// -------------------------------------------------------------------------

using nlohmann::json;

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double max_of(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
}

std::string side_of(const std::string& context) {
  if (context == "Left") return "left";
  if (context == "Right") return "right";
  return "";
}

// Signed gap from `t` to the nearest event `label` of `foot`; NAN when there is
// none.
double nearest_event(const Capture& cap, const std::string& label, const std::string& foot,
                     double t) {
  double best = NAN;
  for (const auto& e : cap.events) {
    if (e.label != label || side_of(e.context) != foot) continue;
    if (std::isnan(best) || std::abs(e.time_s - t) < std::abs(best)) best = e.time_s - t;
  }
  return best;
}

struct ContactRow {
  std::string file;
  PlateContact contact;
  double start_error_ms = NAN, end_error_ms = NAN;
};

void print_contacts(const std::vector<ContactRow>& rows) {
  std::printf(
      "\n| file | plate | foot | foot rule | start s | end s | "
      "complete | baseline N |"
      " peak N | start error ms | end error ms "
      "|\n|---|---|---|---|---|---|---|---|---|---|"
      "---|\n");
  for (const auto& r : rows) {
    const PlateContact& c = r.contact;
    std::printf(
        "| %s | %d | %s | %s | %.4f | %.4f | %s | %.2f | %.1f | %.2f | "
        "%.2f |\n",
        r.file.c_str(), c.plate + 1, c.foot.c_str(), c.foot_rule.c_str(), c.start_s, c.end_s,
        c.complete ? "yes" : "no", c.baseline_n, c.peak_n, r.start_error_ms, r.end_error_ms);
  }
}

struct ErrorRow {
  std::string file, reference;
  std::size_t contacts = 0;
  std::vector<double> start_ms, end_ms;
};

void print_table(const std::string& title, const std::vector<ErrorRow>& rows) {
  std::printf("\n%s\n\n", title.c_str());
  std::printf(
      "| file | reference | contacts | start median ms | start max ms "
      "| end median ms |"
      " end max ms |\n|---|---|---|---|---|---|---|\n");
  for (const auto& r : rows) {
    std::printf("| %s | %s | %zu | %.2f | %.2f | %.2f | %.2f |\n", r.file.c_str(),
                r.reference.c_str(), r.contacts, median(r.start_ms), max_of(r.start_ms),
                median(r.end_ms), max_of(r.end_ms));
  }
}

constexpr double kEventWindowS = 0.060;
constexpr double kGroundTruthS = 0.010;

TEST(PlateContactsEvents, ContactsAgreeWithFootStrikeAndFootOffLabels) {
  std::vector<ErrorRow> rows;
  for (const char* rel :
       {"btkdata-c3d/FunctionalWalk.c3d", "btkdata-c3d/PiG_Motion-FlatFoot-Full.c3d",
        "btkdata-c3d/sub_labels.c3d"}) {
    HOLOSTEP_SHARED_FILE(path, rel);
    auto cap = read_c3d(path);
    ASSERT_TRUE(cap.ok()) << cap.error().message();
    ASSERT_FALSE(cap->events.empty()) << rel;
    ASSERT_GE(cap->force_plates.size(), 2u) << rel;
    const auto contacts = plate_contacts(*cap);
    PlateContactSettings markers_only;
    markers_only.use_events = false;
    const auto by_markers = plate_contacts(*cap, markers_only);
    ASSERT_FALSE(contacts.empty()) << rel;
    ASSERT_EQ(by_markers.size(), contacts.size()) << rel;
    // Events sit on video frames, so "within 60 ms" of one is only known to
    // half a frame: the 60 Hz sub_labels.c3d has its right strike 60.8 ms after
    // the plate onset.
    const double window = kEventWindowS + 0.5 / cap->rate_hz;
    ErrorRow row{
        std::filesystem::path(rel).stem().string(), "EVENT labels", contacts.size(), {}, {}};
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      const PlateContact& c = contacts[i];
      ASSERT_FALSE(c.foot.empty()) << rel << " contact at " << c.start_s;
      // The markers alone must name the same foot, or the events rule is only
      // agreeing with itself.
      EXPECT_EQ(by_markers[i].foot, c.foot)
          << rel << " contact at " << c.start_s << " (" << by_markers[i].foot_rule << ")";
      if (!c.complete) continue;
      const double strike = nearest_event(*cap, "Foot Strike", c.foot, c.start_s);
      const double off = nearest_event(*cap, "Foot Off", c.foot, c.end_s);
      ASSERT_FALSE(std::isnan(strike) || std::isnan(off)) << rel << " " << c.foot;
      EXPECT_LE(std::abs(strike), window) << rel << " start " << c.start_s;
      EXPECT_LE(std::abs(off), window) << rel << " end " << c.end_s;
      row.start_ms.push_back(1e3 * std::abs(strike));
      row.end_ms.push_back(1e3 * std::abs(off));
    }
    rows.push_back(row);
  }
  print_table("Plate contacts vs EVENT labels (|error|, ms):", rows);
}

// The reference contacts of one file: "plate" entries of C3D files, "grf"
// entries of GRF tables.
std::vector<json> reference_contacts(const json& file, const std::string& source) {
  std::vector<json> out;
  for (const auto& s : file["stances"]) {
    if (s.value("source", "") == source) out.push_back(s);
  }
  return out;
}

// subject01_walk1_grf.xml applies ground_force_* to the right calcaneus and
// 1_ground_force_* to the left (opensim-core-gait/SOURCE.md): the GRF table's
// own plate-to-foot map.
std::string grf_foot(const Capture& cap, const PlateContact& c) {
  const int vy = cap.force_plates[c.plate].vertical_channel;
  return cap.analogs[vy].label.rfind("1_", 0) == 0 ? "left" : "right";
}

TEST(PlateContactsGroundTruth, EveryContactWithin10msOfReference) {
  HOLOSTEP_SHARED_FILE(gt_path, "groundtruth-dev.json");
  std::ifstream in(gt_path);
  const json gt = json::parse(in);
  ASSERT_EQ(gt["schema"], "holostep.groundtruth/1");
  const auto folder = std::filesystem::path(gt_path).parent_path();
  std::vector<ErrorRow> rows;
  std::vector<ContactRow> details;
  std::size_t checked = 0;
  for (const auto& [name, file] : gt["files"].items()) {
    const bool is_c3d = file["format"] == "c3d";
    if (!is_c3d && !file.contains("grf_file")) continue;
    const auto rel = std::filesystem::path(file["path"].get<std::string>());
    const auto path =
        is_c3d ? folder / rel : folder / rel.parent_path() / file["grf_file"].get<std::string>();
    auto cap = is_c3d ? read_c3d(path.string()) : read_mot(path.string());
    if (!cap.ok()) {
      ADD_FAILURE() << cap.error().message();
      continue;
    }
    const auto expected = reference_contacts(file, is_c3d ? "plate" : "grf");
    const auto contacts = plate_contacts(*cap);
    EXPECT_EQ(contacts.size(), expected.size()) << name;
    ErrorRow row{name, is_c3d ? "groundtruth plate" : "groundtruth grf", contacts.size(), {}, {}};
    for (const auto& e : expected) {
      const double start = e["start_s"].get<double>(), end = e["end_s"].get<double>();
      const std::string foot = e["foot"].get<std::string>();
      const PlateContact* match = nullptr;
      for (const auto& c : contacts) {
        const bool same_plate =
            is_c3d ? c.plate == e["plate"].get<int>() - 1 : grf_foot(*cap, c) == foot;
        if (same_plate && c.start_s <= end && c.end_s >= start) match = &c;
      }
      ASSERT_NE(match, nullptr) << name << " " << foot << " " << start << "-" << end;
      ++checked;
      EXPECT_NEAR(match->start_s, start, kGroundTruthS) << name << " " << foot;
      EXPECT_NEAR(match->end_s, end, kGroundTruthS) << name << " " << foot;
      EXPECT_EQ(match->complete, e["complete"].get<bool>()) << name << " " << start;
      if (is_c3d) {
        EXPECT_EQ(match->foot, foot) << name << " " << start << " (" << match->foot_rule << ")";
        EXPECT_NEAR(match->baseline_n, e["baseline_n"].get<double>(), 0.01) << name;
      }
      row.start_ms.push_back(1e3 * std::abs(match->start_s - start));
      row.end_ms.push_back(1e3 * std::abs(match->end_s - end));
      details.push_back({name, *match, 1e3 * (match->start_s - start), 1e3 * (match->end_s - end)});
    }
    rows.push_back(row);
  }
  EXPECT_GE(checked, 14u) << "groundtruth-dev.json should hold 9 plate and 5 GRF contacts";
  print_table("Plate contacts vs groundtruth-dev.json (|error|, ms):", rows);
  print_contacts(details);
}

}  // namespace
}  // namespace holostep::io
