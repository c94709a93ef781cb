// ModelFit -> holostep.model/1 (docs/model-format.md). The text depends only on the fit (keys in
// a fixed order, numbers in their shortest round-trip form, exemplars as integers in the file's
// units), so the same takes give the same bytes; the file is written atomically.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/model/model_fit.h"

namespace holostep::model {

struct FitProvenance {
  std::string holostep_version;
  std::string note;  // what the data is (e.g. only one subject of the seed study is public)
  std::map<std::string, int> skipped;              // reason -> takes
  std::map<std::string, std::string> attribution;  // subject -> credit line
  int duplicates = 0;                              // identical episodes given twice
};

std::string model_to_json(const ModelFit& fit, const FitProvenance& provenance);
io::Result<bool> write_model(const std::string& path, const ModelFit& fit,
                             const FitProvenance& provenance);

}  // namespace holostep::model
