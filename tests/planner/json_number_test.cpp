// The planner's own number printer (runtime/planner/json_number.h) against the C++ library's
// std::to_chars, which the plan JSON used before: the same bytes on a grid of floats (every
// 1999th bit pattern, both signs, and every 97th float of the span plan values live in), on
// doubles with three decimals (random bit patterns, thousandths, exact binary ties), and on the
// numbers of real plans. tests/tools/json_number_exhaustive.cpp checks every positive float.
#include "runtime/planner/json_number.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "runtime/model/model_loader.h"
#include "runtime/planner/plan_service.h"

namespace holostep::runtime {
namespace {

std::string library_float(float v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return {buf, r.ptr};
}
std::string own_float(float v) {
  char buf[detail::kShortestFloatCharsMax];
  return {buf, static_cast<std::size_t>(detail::shortest_float_chars(v, buf))};
}
std::string library_fixed3(double v) {
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
  return {buf, r.ptr};
}
std::string own_fixed3(double v) {
  char buf[detail::kFixed3CharsMax];
  return {buf, static_cast<std::size_t>(detail::fixed3_chars(v, buf))};
}
float float_of(std::uint32_t bits) {
  float v = 0.0f;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// Counts the values of [first, last) (bit patterns, `stride` apart) printed differently.
long float_mismatches(std::uint32_t first, std::uint32_t last, std::uint32_t stride, long* count) {
  long bad = 0;
  for (std::uint64_t b = first; b < last; b += stride) {
    const float v = float_of(static_cast<std::uint32_t>(b));
    ++*count;
    if (own_float(v) != library_float(v)) {
      if (bad < 5)
        ADD_FAILURE() << std::hexfloat << v << ": " << own_float(v) << " vs " << library_float(v);
      ++bad;
    }
  }
  return bad;
}

TEST(JsonNumber, ShortestFloatIsTheLibrarysToCharsOnAGridOfFloats) {
  long count = 0;
  // Every 1999th positive finite float, and the negatives.
  EXPECT_EQ(float_mismatches(1, 0x7f800000u, 1999, &count), 0);
  EXPECT_EQ(float_mismatches(0x80000001u, 0xff800000u, 9973, &count), 0);
  // Every 97th float of [1e-4, 100): metres, seconds and probabilities of a plan.
  const auto bits_of = [](float v) {
    std::uint32_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  EXPECT_EQ(float_mismatches(bits_of(1e-4f), bits_of(100.0f), 97, &count), 0);
  // Edges: the smallest and largest denormals and normals, powers of two and of ten.
  std::vector<float> edges = {float_of(1),
                              float_of(0x007fffffu),
                              float_of(0x00800000u),
                              float_of(0x7f7fffffu),
                              0.0f,
                              -0.0f,
                              1.0f,
                              0.1f,
                              1e-5f,
                              123456792.0f};
  for (int p = -149; p <= 127; ++p) edges.push_back(std::ldexp(1.0f, p));
  for (int p = -45; p <= 38; ++p) edges.push_back(std::pow(10.0f, static_cast<float>(p)));
  for (const float v : edges) {
    ++count;
    EXPECT_EQ(own_float(v), library_float(v)) << std::hexfloat << v;
  }
  std::printf("%ld floats printed as std::to_chars prints them\n", count);
}

TEST(JsonNumber, Fixed3IsTheLibrarysToCharsOnAGridOfDoubles) {
  long count = 0, bad = 0;
  std::uint64_t x = 0x9e3779b97f4a7c15ull;  // xorshift64: a fixed, reproducible sequence
  const auto next = [&x] {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  };
  const auto check = [&](double v) {
    ++count;
    if (own_fixed3(v) != library_fixed3(v) && ++bad <= 5) {
      ADD_FAILURE() << std::hexfloat << v << ": " << own_fixed3(v) << " vs " << library_fixed3(v);
    }
  };
  for (int i = 0; i < 300000; ++i) {
    const std::uint64_t r = next();
    double v = 0.0;
    std::memcpy(&v, &r, sizeof v);
    if (std::isfinite(v)) check(v);  // any magnitude, 309-digit integers included
    check(static_cast<double>(static_cast<std::int64_t>(r % 2000000001u) - 1000000000) / 1000.0);
    check(std::ldexp(static_cast<double>(r >> 11), -static_cast<int>(r % 80)) * ((r & 1) ? -1 : 1));
  }
  for (int j = -4000; j <= 4000; ++j) check((2.0 * j + 1.0) / 16.0 / 1000.0 * 125.0);  // ties
  for (const double v : {0.0, -0.0, 0.0005, 0.0015, 0.0625, 1.0625, -0.0001, 1e22, 1e300}) check(v);
  EXPECT_EQ(bad, 0);
  std::printf("%ld doubles printed with three decimals as std::to_chars prints them\n", count);
}

// Every number of every plan of a request grid reads back as the float (or, for _deg keys, the
// double) it denotes and is what std::to_chars writes for that value: the plan JSON's bytes are
// what the library printer gave.
TEST(JsonNumber, EveryNumberOfAGridOfPlansIsTheLibrarysText) {
  const auto model = load_default_model();
  ASSERT_TRUE(model.ok()) << model.error().message();
  long plans = 0, numbers = 0;
  for (int i = 0; i < 12; ++i) {
    for (const int gamma : {-170, -90, -30, 0, 45, 120, 180}) {
      for (const char* foot : {"auto", "left", "right"}) {
        const double bearing = i * 30.0 * 3.14159265358979 / 180.0;
        const double d = 0.05 + 0.06 * i;
        char request[256];
        std::snprintf(request, sizeof request,
                      R"({"to": [%.4f, %.4f, %d], "foot": "%s", "seed": %d, "variability": %.2f})",
                      d * std::sin(bearing), d * std::cos(bearing), gamma, foot, i, 0.1 * (i % 4));
        const JsonPlanOutcome out = plan_json_for_request(request, model.value().get());
        ASSERT_TRUE(out.ok) << request << ": " << out.error;
        ++plans;
        const std::string& text = out.json;
        std::string key;
        for (std::size_t p = 0; p < text.size();) {
          if (text[p] == '"') {  // a key or a string value: remember the last one
            const std::size_t end = text.find('"', p + 1);
            key = text.substr(p + 1, end - p - 1);
            p = end + 1;
            continue;
          }
          if (text[p] != '-' && (text[p] < '0' || text[p] > '9')) {
            ++p;
            continue;
          }
          std::size_t end = p;
          while (end < text.size() && std::strchr("-+.eE0123456789", text[end]) != nullptr) ++end;
          const std::string token = text.substr(p, end - p);
          p = end;
          ++numbers;
          if (key.size() > 4 && key.compare(key.size() - 4, 4, "_deg") == 0) {
            std::string expected = library_fixed3(std::strtod(token.c_str(), nullptr));
            while (expected.back() == '0') expected.pop_back();
            if (expected.back() == '.') expected.pop_back();
            ASSERT_EQ(token, expected) << key << " in " << request;
          } else if (token.find_first_of(".eE") != std::string::npos || key != "step_count") {
            ASSERT_EQ(token, library_float(std::strtof(token.c_str(), nullptr)))
                << key << " in " << request;
          }
        }
      }
    }
  }
  std::printf("%ld numbers of %ld plans are the library's text\n", numbers, plans);
  EXPECT_GT(numbers, 100 * plans);
}

}  // namespace
}  // namespace holostep::runtime
