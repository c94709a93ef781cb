// Errors as values at the library boundary: every failure names the file, where, and why.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace holostep::io {

struct ReadError {
  std::string file;    // path as given by the caller
  std::string where;   // "byte 1234", "line 17", "parameter POINT:LABELS", or empty
  std::string reason;  // human sentence, e.g. "truncated: data section needs 40960 bytes, has 512"

  std::string message() const {
    std::string m = file;
    if (!where.empty()) m += ": " + where;
    return m + ": " + reason;
  }
};

// Minimal expected<T, ReadError> (std::expected is C++23).
template <typename T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}          // NOLINT(google-explicit-constructor)
  Result(ReadError error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T* operator->() { return &std::get<0>(v_); }
  const T* operator->() const { return &std::get<0>(v_); }
  T& operator*() & { return std::get<0>(v_); }
  const ReadError& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, ReadError> v_;
};

}  // namespace holostep::io
