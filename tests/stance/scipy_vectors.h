// Shared access to tests/fixtures/scipy_vectors.json (written by tests/tools/make_scipy_vectors.py
// with Debian's scipy 1.10.1 / numpy 1.24.2) for the stance parity tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/shared_data.h"

namespace holostep::test {

inline const nlohmann::json& scipy_vectors() {
  static const nlohmann::json doc = [] {
    const std::string path = source_path("tests/fixtures/scipy_vectors.json");
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    return nlohmann::json::parse(in);
  }();
  return doc;
}

// A JSON array of numbers; null (a missing sample) becomes NaN.
inline std::vector<double> doubles(const nlohmann::json& array) {
  std::vector<double> out;
  out.reserve(array.size());
  for (const auto& v : array) {
    out.push_back(v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>());
  }
  return out;
}

// |a - b| / max(|b|, floor): relative error that stays meaningful near zero crossings.
inline double relative_error(double a, double b, double floor = 1e-300) {
  return std::abs(a - b) / std::max(std::abs(b), floor);
}

// Scientific notation for RecordProperty (std::to_string prints tiny errors as 0.000000).
inline std::string format_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace holostep::test
