// Real-data validation against force plates and labelled gait events: overground gait files whose
// plates give each foot's true contact (io::plate_contacts, itself checked against
// groundtruth-dev.json in the io tests) and whose EVENT group labels Foot Strike / Foot Off. A
// marker-based seed stance (foot at rest) must lie inside one plate contact of its foot, its
// contact interval must match the plate contact, and the take's events must meet the labels.
// Where a tolerance is met the test asserts it for every contact or event; where it is not, it
// pins the measured count so a regression fails (docs/validation.md marks these NOT MET and says
// why). Labelled events count only inside the analysable range (analysable() below).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/io/force_plate_contacts.h"
#include "analysis/io/marker_set.h"
#include "analysis/io/readers.h"
#include "analysis/stance/analyze_take.h"
#include "analysis/stance/ground_frame.h"
#include "tests/support/shared_data.h"

namespace holostep::stance {
namespace {

constexpr double kContainSlackS = 0.020;
constexpr double kContactTolS = 0.050;
constexpr double kEventTolS = 0.030;
// A skin or shoe marker's centre sits about 2 cm outside the surface it is stuck to (7 mm radius
// plus base and soft tissue), so a foot marker more than 25 mm outside the plate means that part
// of the foot stands off it.
constexpr double kMarkerOffPlateM = 0.025;

// A labelled event can be observed only when the stance it bounds can: a foot strike needs the
// stance after it, a foot off the stance before it, and a stance is confirmed only after lasting
// one stance confirmation window (0.104 s, StanceSettings::stance_confirm_s). So an event is
// analysable when it lies inside the analysed range (both feet tracked) and, for a strike, at
// least one confirmation window before its end; for an off, at least one after its start.
bool analysable(const io::Event& e, bool strike, const Take& take) {
  const double first_s = static_cast<double>(take.analysed_first_frame) / take.rate_hz;
  const double last_s = static_cast<double>(take.analysed_last_frame) / take.rate_hz;
  const double window_s = StanceSettings{}.stance_confirm_s;
  if (e.time_s < first_s || e.time_s > last_s) return false;
  return strike ? e.time_s + window_s <= last_s : e.time_s - window_s >= first_s;
}

struct GaitFigures {
  int contacts = 0;          // complete plate contacts with a foot
  int partial = 0;           // ... whose plate holds only part of the foot (marker_off_plate)
  int clean_misses = 0;      // contacts with the whole foot on the plate that fail (i)
  int one_stance = 0;        // ... containing exactly one seed stance of that foot
  int spanning_stances = 0;  // seed stances that span two contacts of their foot
  int start_within = 0;      // contact_start_s within kContactTolS of the plate start
  int end_within = 0;
  int events = 0;  // labelled Foot Strike / Foot Off events in the analysable range
  int events_matched = 0;
  int events_outside = 0;  // labelled events outside it (not counted in `events`)
};

// A plate measures a foot's whole contact only when the whole foot stands on it (gait labs keep
// only such "clean" strikes): the first foot marker found outside the plate's rectangle on the
// ground during the foot's seed stances over the contact, or empty when every marker is on it
// (or the plate has no corners).
std::string marker_off_plate(const io::Capture& cap, const Take& take, const io::PlateContact& c) {
  const io::ForcePlate& plate = cap.force_plates[static_cast<std::size_t>(c.plate)];
  if (plate.corners.size() != 12) return {};
  const GroundAxes ax = ground_axes(cap.up);
  double lo[2] = {1e9, 1e9};
  double hi[2] = {-1e9, -1e9};
  for (std::size_t k = 0; k < 4; ++k) {
    for (int d = 0; d < 2; ++d) {
      const double v = plate.corners[3 * k + static_cast<std::size_t>(d == 0 ? ax.a : ax.b)];
      lo[d] = std::min(lo[d], v);
      hi[d] = std::max(hi[d], v);
    }
  }
  auto match = io::match_marker_set(cap);
  if (!match.ok()) return {};
  const auto& foot = c.foot == "left" ? match->left_foot : match->right_foot;
  double worst = 0.0;
  std::string worst_label;
  for (const Stance& s : take.stances) {
    if (to_string(s.foot) != c.foot || s.end_s < c.start_s || s.start_s > c.end_s) continue;
    const double t0 = std::max(s.start_s, c.start_s);
    const double t1 = std::min(s.end_s, c.end_s);
    const auto f0 = static_cast<std::size_t>(std::lround(t0 * cap.rate_hz));
    const auto f1 = static_cast<std::size_t>(std::lround(t1 * cap.rate_hz));
    for (int index : foot) {
      const io::Trajectory& t = cap.markers[static_cast<std::size_t>(index)];
      for (std::size_t f = f0; f <= f1 && f < t.frames(); ++f) {
        if (!t.valid(f)) continue;
        const double p[2] = {t.xyz[3 * f + static_cast<std::size_t>(ax.a)],
                             t.xyz[3 * f + static_cast<std::size_t>(ax.b)]};
        const double out = std::max({lo[0] - p[0], p[0] - hi[0], lo[1] - p[1], p[1] - hi[1]});
        if (out > worst) {
          worst = out;
          worst_label = t.label;
        }
      }
    }
  }
  std::printf("    plate %d: foot markers up to %.1f mm off the plate (%s)\n", c.plate, 1e3 * worst,
              worst_label.c_str());
  return worst > kMarkerOffPlateM ? worst_label : std::string();
}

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
    const std::string off = marker_off_plate(cap.value(), take, *c);
    if (!off.empty()) {
      ++g.partial;
      std::printf("  plate %d %-5s: partial contact, %s stands off the plate during the stance\n",
                  c->plate, c->foot.c_str(), off.c_str());
    }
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
    if (in.size() != 1 && off.empty()) ++g.clean_misses;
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

  for (const io::Event& e : cap->events) {
    const bool strike = e.label == "Foot Strike";
    if (!strike && e.label != "Foot Off") continue;
    if (e.context != "Left" && e.context != "Right") continue;
    if (!analysable(e, strike, take)) {
      ++g.events_outside;
      std::printf("  event %-11s %-5s %.3f s: outside the analysable range\n", e.label.c_str(),
                  e.context.c_str(), e.time_s);
      continue;
    }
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
      "  summary: contacts %d (partial %d, clean misses %d), one stance %d, spanning %d, contact "
      "start ok %d, end ok %d, events %d matched %d (outside the analysable range %d)\n",
      g.contacts, g.partial, g.clean_misses, g.one_stance, g.spanning_stances, g.start_within,
      g.end_within, g.events, g.events_matched, g.events_outside);
  return g;
}

// (ii) met: every contact holding one seed stance matches its plate within 50 ms at both ends.
void expect_contacts_within_tolerance(const GaitFigures& g) {
  EXPECT_EQ(g.start_within, g.one_stance);
  EXPECT_EQ(g.end_within, g.one_stance);
}

TEST(ValidationGait, FunctionalWalk) {
  HOLOSTEP_SHARED_FILE(path, "btkdata-c3d/FunctionalWalk.c3d");
  const GaitFigures g = measure(path, "FunctionalWalk");
  EXPECT_EQ(g.partial, 0);
  EXPECT_EQ(g.clean_misses, 0);
  EXPECT_EQ(g.contacts, 3);
  EXPECT_EQ(g.spanning_stances, 0);
  EXPECT_EQ(g.one_stance, g.contacts);
  expect_contacts_within_tolerance(g);
  EXPECT_EQ(g.events, 11);
  EXPECT_EQ(g.events_matched, g.events);
}

TEST(ValidationGait, PigFlatFoot) {
  HOLOSTEP_SHARED_FILE(path, "btkdata-c3d/PiG_Motion-FlatFoot-Full.c3d");
  const GaitFigures g = measure(path, "PiG_Motion-FlatFoot-Full");
  EXPECT_EQ(g.partial, 1);  // RHEE 50 mm off plate 0, yet (i) and (ii) hold there
  EXPECT_EQ(g.clean_misses, 0);
  EXPECT_EQ(g.contacts, 2);
  EXPECT_EQ(g.spanning_stances, 0);
  EXPECT_EQ(g.one_stance, g.contacts);
  expect_contacts_within_tolerance(g);
  // Foot Strike Right 3.120 s lies 0.02 s before the end of the record: outside.
  EXPECT_EQ(g.events_outside, 1);
  EXPECT_EQ(g.events, 11);
  // (iii) NOT MET: Foot Off Left 1.180 s (no plate) is labelled when the toe marker is already
  // 48 mm up; at the two plate-confirmed offs of this file it is 8.5 and 19 mm up. Floor.
  EXPECT_GE(g.events_matched, 10);
}

TEST(ValidationGait, SubLabels) {
  HOLOSTEP_SHARED_FILE(path, "btkdata-c3d/sub_labels.c3d");
  const GaitFigures g = measure(path, "sub_labels");
  EXPECT_EQ(g.partial, 0);
  EXPECT_EQ(g.clean_misses, 0);
  EXPECT_EQ(g.contacts, 2);
  EXPECT_EQ(g.spanning_stances, 0);
  EXPECT_EQ(g.one_stance, g.contacts);
  expect_contacts_within_tolerance(g);
  EXPECT_EQ(g.events, 8);
  // (iii) met, narrowly: Foot Strike Right 1.883 s is 60 ms after its plate's load (1.823 s), so
  // a strike meets both (ii) and (iii) only inside [1.853, 1.873] s; the take's is at 1.867 s
  // (docs/validation.md gives the settings range where this holds).
  EXPECT_EQ(g.events_matched, g.events);
}

TEST(ValidationGait, Walking2) {
  HOLOSTEP_SHARED_FILE(path, "opensim-core-gait/walking2.c3d");
  const GaitFigures g = measure(path, "walking2");
  // Both contacts are partial: LCAL stands 166 mm off plate 1 (its plate sees only the forefoot,
  // Walking2LeftHeelOffPlate), RCAL 29 mm off plate 0. (i) fails only on the left one, so no
  // contact with the whole foot on its plate misses.
  EXPECT_EQ(g.contacts, 2);
  EXPECT_EQ(g.partial, 2);
  EXPECT_EQ(g.clean_misses, 0);
  EXPECT_EQ(g.spanning_stances, 0);
  EXPECT_GE(g.one_stance, 1);
  expect_contacts_within_tolerance(g);
  EXPECT_EQ(g.events, 0);
}

// The cause of walking2's (i) miss: the left heel lands on the floor before plate 2's edge, so the
// plate loads only when the forefoot comes down. Its left seed stance (foot flat and fixed,
// 2.200 s) starts before the plate's load (2.248 s) by more than the 20 ms slack, not because the
// stance is early but because the plate's contact starts late. Shown from the file itself: over
// the seed stance, the heel marker LCAL lies outside the plate's rectangle (FORCE_PLATFORM:
// CORNERS) and the metatarsal markers inside it.
TEST(ValidationGait, Walking2LeftHeelOffPlate) {
  HOLOSTEP_SHARED_FILE(path, "opensim-core-gait/walking2.c3d");
  auto cap = io::read_capture(path);
  ASSERT_TRUE(cap.ok()) << cap.error().message();
  const auto contacts = io::plate_contacts(cap.value());
  const io::PlateContact* left = nullptr;
  for (const io::PlateContact& c : contacts) {
    if (c.complete && c.foot == "left") left = &c;
  }
  ASSERT_NE(left, nullptr);
  const io::ForcePlate& plate = cap->force_plates[static_cast<std::size_t>(left->plate)];
  ASSERT_EQ(plate.corners.size(), 12u);
  float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
  for (std::size_t k = 0; k < 4; ++k) {
    x0 = std::min(x0, plate.corners[3 * k]);
    x1 = std::max(x1, plate.corners[3 * k]);
    y0 = std::min(y0, plate.corners[3 * k + 1]);
    y1 = std::max(y1, plate.corners[3 * k + 1]);
  }
  // Signed distance outside the rectangle on the ground (negative = inside).
  const auto outside_m = [&](float x, float y) {
    return std::max({x0 - x, x - x1, y0 - y, y - y1});
  };
  AnalyzeTakeJob job;
  job.capture = &cap.value();
  auto take = job.Run();
  ASSERT_TRUE(take.ok()) << take.error().message();
  const Stance* stance = nullptr;
  for (const Stance& s : take->stances) {
    if (s.foot == Foot::kLeft && s.end_s > left->start_s && s.start_s < left->end_s) stance = &s;
  }
  ASSERT_NE(stance, nullptr);
  EXPECT_LT(stance->start_s, left->start_s - kContainSlackS);
  const auto marker = [&](const std::string& label) -> const io::Trajectory* {
    for (const io::Trajectory& t : cap->markers) {
      if (t.label == label) return &t;
    }
    return nullptr;
  };
  const io::Trajectory* heel = marker("LCAL");
  ASSERT_NE(heel, nullptr);
  int seen = 0;
  for (std::size_t f = stance->start_frame; f <= stance->end_frame; ++f) {
    if (!heel->valid(f)) continue;
    ++seen;
    EXPECT_GT(outside_m(heel->x(f), heel->y(f)), 0.10f) << "frame " << f;
    for (const char* front : {"LMT1", "LMT2"}) {
      const io::Trajectory* m = marker(front);
      ASSERT_NE(m, nullptr);
      if (m->valid(f)) {
        EXPECT_LT(outside_m(m->x(f), m->y(f)), 0.0f) << front << " frame " << f;
      }
    }
  }
  EXPECT_GT(seen, 0);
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
