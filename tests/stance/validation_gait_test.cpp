// Real-data validation against force plates and labelled gait events: overground gait files whose
// plates give each foot's true contact (io::plate_contacts, itself checked against
// groundtruth-dev.json in the io tests) and whose EVENT group labels Foot Strike / Foot Off. A
// marker-based seed stance (foot at rest) must lie inside one plate contact of its foot, its
// contact interval must bracket the plate contact, and the take's events must meet the labels.
// Where the analysis does not yet meet a tolerance, the test pins the measured count so a
// regression fails (docs/validation.md marks these NOT MET): the floors below are today's counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/io/force_plate_contacts.h"
#include "analysis/io/readers.h"
#include "analysis/stance/analyze_take.h"
#include "tests/support/shared_data.h"

namespace holostep::stance {
namespace {

constexpr double kContainSlackS = 0.020;
constexpr double kContactTolS = 0.050;
constexpr double kEventTolS = 0.030;

struct GaitFigures {
  int contacts = 0;          // complete plate contacts with a foot
  int one_stance = 0;        // ... containing exactly one seed stance of that foot
  int spanning_stances = 0;  // seed stances that span two contacts of their foot
  int start_within = 0;      // contact_start_s within kContactTolS of the plate start
  int end_within = 0;
  int events = 0;  // labelled events inside the analysed range
  int events_matched = 0;
};

bool inside(const Stance& s, const io::PlateContact& c) {
  return s.start_s >= c.start_s - kContainSlackS && s.end_s <= c.end_s + kContainSlackS;
}

bool overlaps(const Stance& s, const io::PlateContact& c) {
  return s.start_s <= c.end_s && s.end_s >= c.start_s;
}

GaitFigures measure(const std::string& path, const std::string& name) {
  GaitFigures g;
  auto cap = io::read_capture(path);
  EXPECT_TRUE(cap.ok()) << (cap.ok() ? "" : cap.error().message());
  if (!cap.ok()) return g;
  AnalyzeTakeJob job;
  job.capture = &cap.value();
  auto run = job.Run();
  EXPECT_TRUE(run.ok()) << (run.ok() ? "" : run.error().message());
  if (!run.ok()) return g;
  const Take& take = run.value();
  const auto contacts = io::plate_contacts(cap.value());

  std::printf("%s: %zu stances, %zu plate contacts\n", name.c_str(), take.stances.size(),
              contacts.size());
  std::vector<const io::PlateContact*> usable;
  for (const io::PlateContact& c : contacts) {
    if (c.complete && !c.foot.empty()) usable.push_back(&c);
  }
  for (const io::PlateContact* c : usable) {
    ++g.contacts;
    std::vector<const Stance*> in;
    for (const Stance& s : take.stances) {
      if (to_string(s.foot) == c->foot && inside(s, *c)) in.push_back(&s);
    }
    std::printf("  plate %d %-5s %.3f-%.3f s: %zu seed stance(s) inside", c->plate, c->foot.c_str(),
                c->start_s, c->end_s, in.size());
    if (in.size() == 1) {
      ++g.one_stance;
      const Stance& s = *in.front();
      const double ds = s.contact_start_s - c->start_s;
      const double de = s.contact_end_s - c->end_s;
      g.start_within += std::abs(ds) <= kContactTolS ? 1 : 0;
      g.end_within += std::abs(de) <= kContactTolS ? 1 : 0;
      std::printf(" [%.3f-%.3f s], contact %.3f-%.3f s, start error %+.1f ms, end error %+.1f ms",
                  s.start_s, s.end_s, s.contact_start_s, s.contact_end_s, 1e3 * ds, 1e3 * de);
    }
    std::printf("\n");
    if (in.size() != 1) {
      for (const Stance& s : take.stances) {
        if (to_string(s.foot) == c->foot && overlaps(s, *c)) {
          std::printf("    overlapping seed stance %.3f-%.3f s\n", s.start_s, s.end_s);
        }
      }
    }
  }
  for (const Stance& s : take.stances) {
    int n = 0;
    for (const io::PlateContact* c : usable) {
      if (to_string(s.foot) == c->foot && overlaps(s, *c)) ++n;
    }
    if (n > 1) {
      ++g.spanning_stances;
      std::printf("  seed stance %s %.3f-%.3f s spans %d plate contacts\n", to_string(s.foot),
                  s.start_s, s.end_s, n);
    }
  }

  const double last_s = cap->duration_s();
  for (const io::Event& e : cap->events) {
    const bool strike = e.label == "Foot Strike";
    if (!strike && e.label != "Foot Off") continue;
    if (e.context != "Left" && e.context != "Right") continue;
    if (e.time_s < 0.0 || e.time_s > last_s) continue;
    ++g.events;
    const Foot foot = e.context == "Left" ? Foot::kLeft : Foot::kRight;
    const std::string kind = strike ? "foot_strike" : "foot_off";
    double best = 1e9;
    for (const TakeEvent& te : take.events) {
      if (te.kind == kind && te.foot == foot) {
        best = std::min(best, std::abs(te.time_s - e.time_s));
      }
    }
    const bool ok = best <= kEventTolS;
    g.events_matched += ok ? 1 : 0;
    if (best < 1e8) {
      std::printf("  event %-11s %-5s %.3f s: nearest take event %.1f ms away%s\n", e.label.c_str(),
                  e.context.c_str(), e.time_s, 1e3 * best, ok ? "" : "  [MISS]");
    } else {
      std::printf("  event %-11s %-5s %.3f s: no take event of that kind and foot  [MISS]\n",
                  e.label.c_str(), e.context.c_str(), e.time_s);
    }
  }
  std::printf(
      "  summary: contacts %d, one stance %d, spanning %d, contact start ok %d, end ok %d, "
      "events %d matched %d\n",
      g.contacts, g.one_stance, g.spanning_stances, g.start_within, g.end_within, g.events,
      g.events_matched);
  return g;
}

TEST(ValidationGait, FunctionalWalk) {
  HOLOSTEP_SHARED_FILE(path, "btkdata-c3d/FunctionalWalk.c3d");
  const GaitFigures g = measure(path, "FunctionalWalk");
  EXPECT_EQ(g.contacts, 3);
  EXPECT_EQ(g.spanning_stances, 0);
  EXPECT_GE(g.one_stance, 3);
  EXPECT_GE(g.start_within, 3);
  EXPECT_GE(g.end_within, 3);
  EXPECT_EQ(g.events, 11);
  EXPECT_GE(g.events_matched, 11);
}

TEST(ValidationGait, PigFlatFoot) {
  HOLOSTEP_SHARED_FILE(path, "btkdata-c3d/PiG_Motion-FlatFoot-Full.c3d");
  const GaitFigures g = measure(path, "PiG_Motion-FlatFoot-Full");
  EXPECT_EQ(g.contacts, 2);
  EXPECT_EQ(g.spanning_stances, 0);
  EXPECT_GE(g.one_stance, 2);
  EXPECT_GE(g.start_within, 2);
  EXPECT_GE(g.end_within, 2);
  EXPECT_EQ(g.events, 12);
  EXPECT_GE(g.events_matched, 9);
}

TEST(ValidationGait, SubLabels) {
  HOLOSTEP_SHARED_FILE(path, "btkdata-c3d/sub_labels.c3d");
  const GaitFigures g = measure(path, "sub_labels");
  EXPECT_EQ(g.contacts, 2);
  EXPECT_EQ(g.spanning_stances, 0);
  EXPECT_GE(g.one_stance, 2);
  EXPECT_GE(g.start_within, 0);
  EXPECT_GE(g.end_within, 2);
  EXPECT_EQ(g.events, 8);
  EXPECT_GE(g.events_matched, 2);
}

TEST(ValidationGait, Walking2) {
  HOLOSTEP_SHARED_FILE(path, "opensim-core-gait/walking2.c3d");
  const GaitFigures g = measure(path, "walking2");
  EXPECT_EQ(g.contacts, 2);
  EXPECT_EQ(g.spanning_stances, 0);
  EXPECT_GE(g.one_stance, 1);
  EXPECT_GE(g.start_within, 1);
  EXPECT_GE(g.end_within, 1);
  EXPECT_EQ(g.events, 0);
  EXPECT_GE(g.events_matched, 0);
}

TEST(ValidationGait, TreadmillTrialIsFlagged) {
  HOLOSTEP_SHARED_FILE(path, "opensim-core-gait/subject01_walk1.trc");
  auto cap = io::read_capture(path);
  ASSERT_TRUE(cap.ok()) << cap.error().message();
  AnalyzeTakeJob job;
  job.capture = &cap.value();
  auto take = job.Run();
  ASSERT_TRUE(take.ok()) << take.error().message();
  const auto& w = take->warnings;
  const bool flagged = std::any_of(w.begin(), w.end(), [](const std::string& s) {
    return s.find("treadmill") != std::string::npos;
  });
  EXPECT_TRUE(flagged) << "warnings: " << w.size();
}

}  // namespace
}  // namespace holostep::stance
