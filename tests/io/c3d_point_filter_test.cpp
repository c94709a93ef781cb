// Reading only some points (C3dReadOptions::keep_point, as the stance analysis does through
// marker_set_label_filter): the kept points are exactly those of a full read, the others are
// absent, and analog data is skipped on request.
#include <gtest/gtest.h>

#include <string>

#include "analysis/io/marker_set.h"
#include "analysis/io/readers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

void expect_subset_of_full_read(const std::string& path, std::size_t expect_fewer_than) {
  auto full = read_c3d(path);
  ASSERT_TRUE(full.ok()) << full.error().message();
  C3dReadOptions options;
  options.read_analog = false;
  options.keep_point = marker_set_label_filter("auto");
  auto part = read_c3d(path, options);
  ASSERT_TRUE(part.ok()) << part.error().message();
  EXPECT_LT(part->markers.size() + part->computed.size(), expect_fewer_than);
  EXPECT_GT(part->markers.size(), 0u);
  EXPECT_TRUE(part->analogs.empty());
  EXPECT_TRUE(part->force_plates.empty());
  EXPECT_EQ(part->frames, full->frames);
  EXPECT_EQ(part->rate_hz, full->rate_hz);
  for (const Trajectory& t : part->markers) {
    const Trajectory* f = full->find_marker(t.label);
    ASSERT_NE(f, nullptr) << t.label;
    ASSERT_EQ(t.xyz.size(), f->xyz.size()) << t.label;
    for (std::size_t i = 0; i < t.xyz.size(); ++i) {
      // Same bits, NaN included.
      ASSERT_TRUE(t.xyz[i] == f->xyz[i] || (std::isnan(t.xyz[i]) && std::isnan(f->xyz[i])))
          << t.label << " sample " << i;
    }
    EXPECT_EQ(t.residual, f->residual) << t.label;
  }
  // Every marker a preset could match is still there, so matching sees the same set.
  auto m_full = match_marker_set(*full);
  auto m_part = match_marker_set(*part);
  ASSERT_EQ(m_full.ok(), m_part.ok());
  if (m_full.ok()) {
    EXPECT_EQ(m_full->preset, m_part->preset);
    EXPECT_EQ(marker_labels(*full, m_full->left_foot), marker_labels(*part, m_part->left_foot));
    EXPECT_EQ(marker_labels(*full, m_full->right_foot), marker_labels(*part, m_part->right_foot));
    EXPECT_EQ(marker_labels(*full, m_full->pelvis), marker_labels(*part, m_part->pelvis));
  }
}

TEST(C3dPointFilter, GaitLabFileKeepsOnlyMarkerSetPoints) {
  HOLOSTEP_SHARED_FILE(path, "btkdata-c3d/FunctionalWalk.c3d");
  expect_subset_of_full_read(path, 40);  // of 146 points
}

TEST(C3dPointFilter, SeedTakeKeepsItsFeetPelvisAndHead) {
  HOLOSTEP_SHARED_FILE(path, "epfl-stepping-subject12/101.c3d");
  expect_subset_of_full_read(path, 19);
}

TEST(C3dPointFilter, SubjectPrefixedLabelsAreKept) {
  const auto keep = marker_set_label_filter("vicon-pig");
  EXPECT_TRUE(keep("LHEE"));
  EXPECT_TRUE(keep("Matt:lhee"));
  EXPECT_FALSE(keep("Matt:LKNE_virtual"));
  EXPECT_FALSE(keep("M003"));
}

// Skeleton reads leave the head group out (their body height comes from the leg bones): only the
// head's labels go.
TEST(C3dPointFilter, WithoutTheHeadOnlyTheHeadGroupGoes) {
  const auto all = marker_set_label_filter("auto");
  const auto headless = marker_set_label_filter("auto", /*with_head=*/false);
  for (const char* foot_or_pelvis : {"LeftAnkle", "RightToe", "Hips", "LHEE", "RASI"}) {
    EXPECT_TRUE(all(foot_or_pelvis)) << foot_or_pelvis;
    EXPECT_TRUE(headless(foot_or_pelvis)) << foot_or_pelvis;
  }
  for (const char* head : {"Head", "LFHD"}) {
    EXPECT_TRUE(all(head)) << head;
    EXPECT_FALSE(headless(head)) << head;
  }
}

}  // namespace
}  // namespace holostep::io
