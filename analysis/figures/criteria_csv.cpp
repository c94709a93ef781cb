#include "analysis/figures/criteria_csv.h"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace holostep::figures {
namespace {

constexpr std::array<std::string_view, 8> kColumns = {
    "frame", "time_s", "v_left", "v_right", "c_left", "c_right", "state_left", "state_right"};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

bool parse_number(std::string_view cell, double& out) {
  if (cell == "nan" || cell == "-nan" || cell == "NaN") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const char* end = cell.data() + cell.size();
  const auto r = std::from_chars(cell.data(), end, out);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(out);
}

bool parse_state(std::string_view cell, stance::FootState& out) {
  if (cell == "stance") {
    out = stance::FootState::kStance;
  } else if (cell == "swing") {
    out = stance::FootState::kSwing;
  } else if (cell == "unknown") {
    out = stance::FootState::kUnknown;
  } else {
    return false;
  }
  return true;
}

}  // namespace

io::Result<CriteriaTable> parse_criteria_csv(std::string_view text, const std::string& path) {
  CriteriaTable t;
  std::array<std::size_t, kColumns.size()> index{};
  std::size_t line_no = 0;
  std::size_t pos = 0;
  std::size_t header_cells = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    const std::vector<std::string_view> cells = split(line);
    const std::string where = "line " + std::to_string(line_no);
    if (line_no == 1) {
      header_cells = cells.size();
      for (std::size_t c = 0; c < kColumns.size(); ++c) {
        std::size_t k = 0;
        while (k < cells.size() && cells[k] != kColumns[c]) ++k;
        if (k == cells.size()) {
          return io::ReadError{path, where,
                               "header lacks column '" + std::string(kColumns[c]) + "'"};
        }
        index[c] = k;
      }
      continue;
    }
    if (cells.size() != header_cells) {
      return io::ReadError{
          path, where,
          std::to_string(cells.size()) + " cells, the header has " + std::to_string(header_cells)};
    }
    std::array<double, 6> v{};
    for (std::size_t c = 0; c < 6; ++c) {
      if (!parse_number(cells[index[c]], v[c])) {
        return io::ReadError{path, where + ", column " + std::string(kColumns[c]),
                             "not a number: '" + std::string(cells[index[c]]) + "'"};
      }
    }
    if (std::isnan(v[1])) {
      return io::ReadError{path, where + ", column time_s", "time is missing"};
    }
    if (!t.time_s.empty() && !(v[1] > t.time_s.back())) {
      return io::ReadError{path, where + ", column time_s", "time does not increase"};
    }
    std::array<stance::FootState, 2> s{};
    for (std::size_t c = 6; c < 8; ++c) {
      if (!parse_state(cells[index[c]], s[c - 6])) {
        return io::ReadError{
            path, where + ", column " + std::string(kColumns[c]),
            "state is not stance, swing or unknown: '" + std::string(cells[index[c]]) + "'"};
      }
    }
    t.time_s.push_back(v[1]);
    t.v_left.push_back(v[2]);
    t.v_right.push_back(v[3]);
    t.c_left.push_back(v[4]);
    t.c_right.push_back(v[5]);
    t.state_left.push_back(s[0]);
    t.state_right.push_back(s[1]);
  }
  if (line_no == 0) return io::ReadError{path, "", "empty file"};
  if (t.rows() == 0) return io::ReadError{path, "", "no frame rows"};
  return t;
}

io::Result<CriteriaTable> read_criteria_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return io::ReadError{path, "", "cannot open"};
  std::ostringstream s;
  s << in.rdbuf();
  return parse_criteria_csv(s.str(), path);
}

namespace {

const char* state_name(stance::FootState s) {
  return s == stance::FootState::kStance  ? "stance"
         : s == stance::FootState::kSwing ? "swing"
                                          : "unknown";
}

}  // namespace

std::string criteria_csv_text(const stance::FrameCriteria& c, double rate_hz) {
  std::ostringstream o;
  o.precision(9);
  o << "frame,time_s,v_left,v_right,c_left,c_right,state_left,state_right\n";
  for (std::size_t f = 0; f < c.v_left.size(); ++f) {
    o << f << ',' << static_cast<double>(f) / rate_hz << ',' << c.v_left[f] << ',' << c.v_right[f]
      << ',' << c.c_left[f] << ',' << c.c_right[f] << ',' << state_name(c.state_left[f]) << ','
      << state_name(c.state_right[f]) << '\n';
  }
  return o.str();
}

}  // namespace holostep::figures
