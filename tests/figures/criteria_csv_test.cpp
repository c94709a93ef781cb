// <take>.criteria.csv as `holostep analyze --dump-criteria` writes it, and bad files named by
// line and column.
#include "analysis/figures/criteria_csv.h"

#include <gtest/gtest.h>

#include <cmath>

namespace holostep::figures {
namespace {

const char* kGood =
    "frame,time_s,v_left,v_right,c_left,c_right,state_left,state_right\n"
    "0,0,3.25e-06,9.12e-06,-1.31e-06,7.49e-06,stance,stance\n"
    "1,0.00208333333,nan,9.1e-06,nan,7.5e-06,unknown,swing\r\n"
    "2,0.00416666667,3.2e-06,9.1e-06,-1.3e-06,7.4e-06,stance,swing\n";

TEST(CriteriaCsv, ReadsWhatAnalyzeWrites) {
  auto t = parse_criteria_csv(kGood, "a.criteria.csv");
  ASSERT_TRUE(t.ok()) << t.error().message();
  ASSERT_EQ(t->rows(), 3u);
  EXPECT_DOUBLE_EQ(t->time_s[2], 0.00416666667);
  EXPECT_DOUBLE_EQ(t->c_left[0], -1.31e-06);
  EXPECT_TRUE(std::isnan(t->c_left[1]));
  EXPECT_DOUBLE_EQ(t->c_right[1], 7.5e-06);
  EXPECT_EQ(t->state_left[1], stance::FootState::kUnknown);
  EXPECT_EQ(t->state_right[2], stance::FootState::kSwing);
  EXPECT_EQ(t->state_left[2], stance::FootState::kStance);
}

TEST(CriteriaCsv, ColumnsAreFoundByName) {
  auto t = parse_criteria_csv(
      "time_s,frame,c_right,c_left,v_right,v_left,state_right,state_left,extra\n"
      "0.5,0,2,1,4,3,swing,stance,x\n",
      "b.csv");
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(t->c_left[0], 1.0);
  EXPECT_EQ(t->c_right[0], 2.0);
  EXPECT_EQ(t->v_left[0], 3.0);
  EXPECT_EQ(t->state_left[0], stance::FootState::kStance);
}

TEST(CriteriaCsv, BadFilesNameLineAndColumn) {
  auto no_col = parse_criteria_csv("frame,time_s,v_left\n0,0,1\n", "c.csv");
  ASSERT_FALSE(no_col.ok());
  EXPECT_EQ(no_col.error().where, "line 1");
  EXPECT_NE(no_col.error().reason.find("v_right"), std::string::npos);

  std::string bad = kGood;
  bad.replace(bad.find("3.2e-06"), 7, "3.2e-0x");
  auto num = parse_criteria_csv(bad, "d.csv");
  ASSERT_FALSE(num.ok());
  EXPECT_EQ(num.error().message(), "d.csv: line 4, column v_left: not a number: '3.2e-0x'");

  std::string state = kGood;
  state.replace(state.rfind("swing"), 5, "flying");
  auto st = parse_criteria_csv(state, "e.csv");
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().where, "line 4, column state_right");

  auto cells = parse_criteria_csv(std::string(kGood) + "3,0.1,1,2\n", "f.csv");
  ASSERT_FALSE(cells.ok());
  EXPECT_EQ(cells.error().where, "line 5");

  auto order = parse_criteria_csv(std::string(kGood) + "3,0.001,1,1,1,1,stance,stance\n", "g.csv");
  ASSERT_FALSE(order.ok());
  EXPECT_NE(order.error().reason.find("does not increase"), std::string::npos);

  EXPECT_FALSE(parse_criteria_csv("", "h.csv").ok());
  EXPECT_FALSE(parse_criteria_csv(
                   "frame,time_s,v_left,v_right,c_left,c_right,state_left,state_right\n", "i.csv")
                   .ok());
  EXPECT_FALSE(read_criteria_csv("/nonexistent/x.criteria.csv").ok());
}

}  // namespace
}  // namespace holostep::figures
