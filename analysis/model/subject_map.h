// `--subjects CSV`: which subject each take belongs to, whether its per-episode values may enter
// a model, and the credit line its licence asks for. Header row, then one row per rule:
//   pattern,subject[,aggregate_only[,attribution]]
// `pattern` is a shell wildcard (fnmatch) matched against the take name and against the take's
// `source` path; the first matching row wins. aggregate_only is 1/0 (true/false, yes/no).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/io/read_error.h"

namespace holostep::model {

struct SubjectRule {
  std::string pattern;
  std::string subject;
  bool aggregate_only = false;
  std::string attribution;
};

io::Result<std::vector<SubjectRule>> read_subject_map(const std::string& path);
// The first rule matching the take name or its source path.
const SubjectRule* match_subject(const std::vector<SubjectRule>& rules, const std::string& take,
                                 const std::string& source);

}  // namespace holostep::model
