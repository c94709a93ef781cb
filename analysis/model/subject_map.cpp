#include "analysis/model/subject_map.h"

#include <fnmatch.h>

#include <fstream>
#include <sstream>

namespace holostep::model {
namespace {

// One CSV line: fields split at commas, double quotes group (and "" escapes a quote).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  for (std::string& f : out) {
    const auto a = f.find_first_not_of(" \t");
    const auto b = f.find_last_not_of(" \t");
    f = a == std::string::npos ? "" : f.substr(a, b - a + 1);
  }
  return out;
}

}  // namespace

io::Result<std::vector<SubjectRule>> read_subject_map(const std::string& path) {
  std::ifstream in(path);
  if (!in) return io::ReadError{path, "", "cannot be opened"};
  std::string line;
  if (!std::getline(in, line)) return io::ReadError{path, "line 1", "empty: needs a header row"};
  const std::vector<std::string> header = split_csv(line);
  if (header.size() < 2 || header[0] != "pattern" || header[1] != "subject") {
    return io::ReadError{path, "line 1",
                         "header must start with pattern,subject (then aggregate_only, "
                         "attribution)"};
  }
  std::vector<SubjectRule> rules;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> f = split_csv(line);
    const std::string where = "line " + std::to_string(number);
    if (f.size() < 2 || f.size() > 4) {
      return io::ReadError{path, where, "needs 2 to 4 fields, has " + std::to_string(f.size())};
    }
    SubjectRule r;
    r.pattern = f[0];
    r.subject = f[1];
    if (r.pattern.empty() || r.subject.empty()) {
      return io::ReadError{path, where, "pattern and subject must not be empty"};
    }
    if (f.size() > 2) {
      const std::string& a = f[2];
      if (a == "1" || a == "true" || a == "yes") {
        r.aggregate_only = true;
      } else if (a == "0" || a == "false" || a == "no" || a.empty()) {
        r.aggregate_only = false;
      } else {
        return io::ReadError{path, where, "aggregate_only '" + a + "' is not 1/0, true/false"};
      }
    }
    if (f.size() > 3) r.attribution = f[3];
    rules.push_back(r);
  }
  return rules;
}

const SubjectRule* match_subject(const std::vector<SubjectRule>& rules, const std::string& take,
                                 const std::string& source) {
  for (const SubjectRule& r : rules) {
    if (fnmatch(r.pattern.c_str(), take.c_str(), 0) == 0) return &r;
    if (!source.empty() && fnmatch(r.pattern.c_str(), source.c_str(), 0) == 0) return &r;
  }
  return nullptr;
}

}  // namespace holostep::model
