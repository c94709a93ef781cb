// holostep.take/1 -> stance::Take (docs/formats.md §6): what `holostep fit`, `predict`,
// `evaluate` and `figures` read. Every field the model uses is checked (type, finite, range);
// a bad file is an error naming the path, the field and the reason, so a batch reports it and
// goes on with the others.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/stance/take.h"

namespace holostep::model {

// The `episode` block `holostep analyze --episodes` adds (docs/formats.md §6.1); absent in takes
// analysed without it.
struct EpisodeInfo {
  bool present = false;
  int index = 1;                // 1-based within its session
  int count = 1;                // episodes found in the session take
  std::string session;          // the session take's name
  double motion_start_s = 0.0;  // end of the rest before (the weight shift starts here)
  double motion_end_s = 0.0;    // start of the rest after
  bool in_range = true;
  std::string out_of_range_reason;  // "" when in range
};

struct TakeRecord {
  std::string path;  // the file read
  stance::Take take;
  EpisodeInfo episode;
};

io::Result<TakeRecord> parse_take_json(std::string_view text, const std::string& path);
io::Result<TakeRecord> read_take_json(const std::string& path);

// The take files of `inputs`: a folder stands for every `*.take.json` in it (not recursive), a
// file for itself. Sorted by path and without duplicates, so the order of the inputs does not
// matter. Inputs that do not exist are reported in `errors`.
std::vector<std::string> list_take_files(const std::vector<std::string>& inputs,
                                         std::vector<std::string>& errors);

}  // namespace holostep::model
