// The takes a fit or an evaluation uses: every `*.take.json` of the inputs read, bad files
// reported (path, field, reason) and the rest kept, episodes outside the stepping range counted
// per reason, subjects assigned (--subjects).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "analysis/model/episode_sample.h"
#include "analysis/model/subject_map.h"

namespace holostep::model {

struct CorpusOptions {
  SampleSettings sample;
  std::vector<SubjectRule> subjects;
  bool aggregate_only = false;  // every episode aggregate-only (--aggregate-only)
};

struct Corpus {
  std::vector<EpisodeSample> samples;  // in file order
  std::vector<std::string> errors;     // unreadable or invalid take files, one message each
  std::vector<std::string> skipped;    // "take (path): reason" of episodes not fitted
  std::map<std::string, int> skipped_by_reason;    // reason category -> count
  std::map<std::string, std::string> attribution;  // subject -> credit line
  int files = 0;
  int unassigned = 0;  // takes no --subjects rule matched
};

Corpus load_corpus(const std::vector<std::string>& inputs, const CorpusOptions& options);

}  // namespace holostep::model
