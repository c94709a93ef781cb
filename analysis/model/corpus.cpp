#include "analysis/model/corpus.h"

#include <utility>

#include "analysis/model/take_reader.h"

namespace holostep::model {

Corpus load_corpus(const std::vector<std::string>& inputs, const CorpusOptions& options) {
  Corpus c;
  const std::vector<std::string> files = list_take_files(inputs, c.errors);
  c.files = static_cast<int>(files.size());
  for (const std::string& f : files) {
    auto record = read_take_json(f);
    if (!record.ok()) {
      c.errors.push_back(record.error().message());
      continue;
    }
    std::string why;
    auto sample = make_sample(record.value(), options.sample, why);
    if (!sample) {
      std::string note = record->take.name;
      note.append(" (").append(f).append("): ").append(why);
      c.skipped.push_back(std::move(note));
      ++c.skipped_by_reason[why.substr(0, why.find(':'))];
      continue;
    }
    sample->aggregate_only = options.aggregate_only;
    if (!options.subjects.empty()) {
      const SubjectRule* r =
          match_subject(options.subjects, record->take.name, record->take.source_path);
      if (r == nullptr) {
        ++c.unassigned;
      } else {
        sample->subject = r->subject;
        sample->aggregate_only = sample->aggregate_only || r->aggregate_only;
        if (!r->attribution.empty()) c.attribution[r->subject] = r->attribution;
      }
    }
    c.samples.push_back(std::move(*sample));
  }
  return c;
}

}  // namespace holostep::model
