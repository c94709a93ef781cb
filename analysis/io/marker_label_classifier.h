// What a marker label says, for labs whose protocol no preset names: a side token (L/R, Left/
// Right, French G/D) and a landmark token (heel, toe, ankle, metatarsal heads, iliac spines...),
// in the spellings of the common protocols: Vicon's LHEE, Codamotion's L.Heel, BTS' spaced
// lower-case "l heel", ISB-style anatomical names (calcaneus, malleolus), Qualisys' L_FCC,
// subject-prefixed "Subj:LHEE". Labels are split into tokens at separators, letter/digit and
// camel-case boundaries; a side letter glued to a landmark ("lhee", "rmt") counts as a side token.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace holostep::io {

enum class LabelSide { kNone, kLeft, kRight };

// Landmarks in the order a foot lists them (heel first: it is the back of the foot).
enum class Landmark {
  kNone,
  kHeel,        // heel, calcaneus, talon
  kToe,         // toe, hallux, toe tip
  kAnkle,       // ankle, malleoli
  kMetatarsal,  // metatarsal heads, forefoot
  kMidfoot,     // midfoot, navicular, instep
  kFoot,        // a foot marker of no named landmark (foot triads: RFT1..3)
  kPelvis,      // iliac spines, sacrum, pelvis clusters
  kHead,        // head markers
};

enum class BodySegment { kNone, kFoot, kPelvis, kHead };

struct LabelClass {
  LabelSide side = LabelSide::kNone;
  Landmark landmark = Landmark::kNone;
  std::string side_token;      // as found, lower case ("l", "left", "g"); empty when none
  std::string landmark_token;  // as found, lower case ("hee", "calcaneus", "asis")
};

BodySegment segment_of(Landmark landmark);
const char* to_string(Landmark landmark);  // "heel", "toe", ...
const char* to_string(LabelSide side);     // "left", "right", ""

// The label's tokens: the subject prefix (up to the last ':') dropped, split at any character
// that is not a letter or digit, between letters and digits, and before an upper-case letter
// that follows a lower-case one; lower case.
std::vector<std::string> marker_label_tokens(std::string_view label);

// Side and landmark of one label; landmark kNone when no token names a foot, pelvis or head
// landmark, or when a token says the point is not a skin marker (joint centres, angles...).
LabelClass classify_marker_label(std::string_view label);

}  // namespace holostep::io
