// Errors of the model loader as values: which file, which JSON field (a path such as
// `population.step_count.predictor.coef[2][5]`), and why. Nothing the loader does throws past
// its functions.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace holostep::runtime {

struct ModelError {
  std::string file;    // path, or the name given to a memory buffer
  std::string field;   // "" when the problem is the file itself (unreadable, not JSON)
  std::string reason;  // "missing", "not a number", "-3 is below 0", ...
  std::string message() const {
    std::string m = file;
    if (!field.empty()) m += ": field " + field;
    return m + ": " + reason;
  }
};

template <class T>
class ModelResult {
 public:
  ModelResult(T value) : value_(std::move(value)) {}  // NOLINT: implicit, like std::expected
  ModelResult(ModelError error) : error_(std::move(error)) {}  // NOLINT
  bool ok() const { return value_.has_value(); }
  const T& value() const { return *value_; }
  T& value() { return *value_; }
  const ModelError& error() const { return error_; }

 private:
  std::optional<T> value_;
  ModelError error_;
};

}  // namespace holostep::runtime
