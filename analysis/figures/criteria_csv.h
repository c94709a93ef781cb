// `<take>.criteria.csv` (`holostep analyze --dump-criteria`, docs/formats.md §6): the per-frame
// criterion of each foot and the automaton's state, for the per-take figure; written by `analyze`
// and `demo`, read by `figures` and `demo`. Rows are the frames of the take's analysed range;
// `time_s` counts from the first of them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/stance/analyze_take.h"
#include "analysis/stance/stance_automaton.h"

namespace holostep::figures {

struct CriteriaTable {
  std::vector<double> time_s;  // as written: from the analysed range's first frame
  std::vector<double> v_left, v_right;
  std::vector<double> c_left, c_right;  // NaN where the file says nan (foot not tracked)
  std::vector<stance::FootState> state_left, state_right;
  std::size_t rows() const { return time_s.size(); }
};

// Columns are found by name (frame, time_s, v_left, v_right, c_left, c_right, state_left,
// state_right); errors name the file, the line and the column.
io::Result<CriteriaTable> parse_criteria_csv(std::string_view text, const std::string& path);
io::Result<CriteriaTable> read_criteria_csv(const std::string& path);

// The file's text for an analysis's criteria (`rate_hz`: the take's frame rate).
std::string criteria_csv_text(const stance::FrameCriteria& criteria, double rate_hz);

}  // namespace holostep::figures
