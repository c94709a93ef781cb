// Shared helpers of the synth tests: generate a named scenario or fail the test.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "analysis/synth/scenarios.h"
#include "analysis/synth/synthetic_take.h"

namespace holostep::synth::test {

inline StepScript scenario_or_die(const std::string& name) {
  auto s = make_scenario(name);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message());
  return s.ok() ? s.value() : StepScript{};
}

inline StepMotion motion_or_die(const std::string& name) {
  auto m = StepMotion::resolve(scenario_or_die(name));
  if (!m.ok()) {
    ADD_FAILURE() << m.error().message();
    std::abort();
  }
  return std::move(m).value();
}

inline SyntheticTake take_or_die(const StepScript& script, const TakeOptions& options = {}) {
  auto t = generate_take(script, options);
  if (!t.ok()) {
    ADD_FAILURE() << t.error().message();
    std::abort();
  }
  return std::move(t).value();
}

inline SyntheticTake take_or_die(const std::string& name, const TakeOptions& options = {}) {
  return take_or_die(scenario_or_die(name), options);
}

inline double distance3(const io::Trajectory& m, std::size_t f, std::size_t g) {
  return std::hypot(m.x(f) - m.x(g), m.y(f) - m.y(g), m.z(f) - m.z(g));
}

inline double marker_distance(const io::Trajectory& a, const io::Trajectory& b, std::size_t f) {
  return std::hypot(a.x(f) - b.x(f), a.y(f) - b.y(f), a.z(f) - b.z(f));
}

// Frame of time t at `rate` when t is (near) a sample time.
inline std::size_t frame_at(double t, double rate) {
  return static_cast<std::size_t>(std::llround(t * rate));
}

}  // namespace holostep::synth::test
