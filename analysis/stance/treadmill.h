// Treadmill trials: the stance foot moves with the belt, so a lab-frame speed criterion finds no
// stance. Rather than invent stances, the analysis says so: while a foot is at its lowest, it
// should be still; if it moves at a steady velocity in one direction instead, a belt carries it.
#pragma once

#include <string>

#include "analysis/stance/body_markers.h"
#include "analysis/stance/registration.h"

namespace holostep::stance {

struct TreadmillCheck {
  bool suspected = false;
  double belt_a_mps = 0.0;  // estimated belt velocity in lab ground axes
  double belt_b_mps = 0.0;
  std::string message;
};

TreadmillCheck check_treadmill(const BodyMarkers& body, const RegisteredBody& reg, double rate_hz);

}  // namespace holostep::stance
