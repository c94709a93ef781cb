#include "analysis/io/marker_label_classifier.h"

#include <string>
#include <unordered_map>
#include <utility>

#include "analysis/io/ascii_case.h"

namespace holostep::io {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_upper(char c) { return c >= 'A' && c <= 'Z'; }
bool is_lower(char c) { return c >= 'a' && c <= 'z'; }
bool is_alnum(char c) { return is_digit(c) || is_upper(c) || is_lower(c); }

// Landmark tokens of the protocols HoloStep has met, with where each spelling comes from.
const std::unordered_map<std::string, Landmark>& landmark_tokens() {
  static const std::unordered_map<std::string, Landmark> table = {
      // Heel: PiG/Helen Hayes HEE, OpenSim Heel, ISB/CAST calcaneus (CAL, CA), Qualisys FCC,
      // French talon.
      {"hee", Landmark::kHeel},
      {"heel", Landmark::kHeel},
      {"heels", Landmark::kHeel},
      {"cal", Landmark::kHeel},
      {"calc", Landmark::kHeel},
      {"calcaneus", Landmark::kHeel},
      {"calcaneum", Landmark::kHeel},
      {"ca", Landmark::kHeel},
      {"fcc", Landmark::kHeel},
      {"talon", Landmark::kHeel},
      // Toe: TOE, Toe.Tip, hallux (HAL), French orteil.
      {"toe", Landmark::kToe},
      {"toes", Landmark::kToe},
      {"hallux", Landmark::kToe},
      {"hal", Landmark::kToe},
      {"orteil", Landmark::kToe},
      // Ankle: ANK, Ankle, malleoli (MAL, MALL, MMAL/LMAL, ISB MM/LM, French ML), Qualisys
      // FAL (lateral) / TAM (medial), French cheville / malleole.
      {"ank", Landmark::kAnkle},
      {"ankle", Landmark::kAnkle},
      {"mal", Landmark::kAnkle},
      {"mall", Landmark::kAnkle},
      {"malleolus", Landmark::kAnkle},
      {"malleoli", Landmark::kAnkle},
      {"malleole", Landmark::kAnkle},
      {"mmal", Landmark::kAnkle},
      {"lmal", Landmark::kAnkle},
      {"mm", Landmark::kAnkle},
      {"lm", Landmark::kAnkle},
      {"ml", Landmark::kAnkle},
      {"fal", Landmark::kAnkle},
      {"tam", Landmark::kAnkle},
      {"cheville", Landmark::kAnkle},
      // Metatarsal heads: MT1/MT2/MT5, MET (BTS), MH, CAST FM/VM (first/fifth), Qualisys FM1,
      // forefoot.
      {"mt", Landmark::kMetatarsal},
      {"met", Landmark::kMetatarsal},
      {"meta", Landmark::kMetatarsal},
      {"metatarsal", Landmark::kMetatarsal},
      {"metatarsus", Landmark::kMetatarsal},
      {"metatarse", Landmark::kMetatarsal},
      {"mh", Landmark::kMetatarsal},
      {"mth", Landmark::kMetatarsal},
      {"fm", Landmark::kMetatarsal},
      {"vm", Landmark::kMetatarsal},
      {"forefoot", Landmark::kMetatarsal},
      // Midfoot: OpenSim Midfoot, navicular, instep.
      {"midfoot", Landmark::kMidfoot},
      {"navicular", Landmark::kMidfoot},
      {"nav", Landmark::kMidfoot},
      {"instep", Landmark::kMidfoot},
      // Foot clusters (c3d.org Sample01/02: RFT1..3 "foot triad").
      {"ft", Landmark::kFoot},
      // Pelvis: ASIS/PSIS (ASI/PSI), Visual3D/Qualisys IAS/IPS, French EAS/EPS (epine antero/
      // postero-superieure) and EIAS/EIPS, sacrum (SACR, V.Sacral, VSAC, S2), pelvis clusters
      // (PV1..), OptiTrack/Qualisys Waist*.
      {"asis", Landmark::kPelvis},
      {"asi", Landmark::kPelvis},
      {"psis", Landmark::kPelvis},
      {"psi", Landmark::kPelvis},
      {"ias", Landmark::kPelvis},
      {"ips", Landmark::kPelvis},
      {"eas", Landmark::kPelvis},
      {"eps", Landmark::kPelvis},
      {"eias", Landmark::kPelvis},
      {"eips", Landmark::kPelvis},
      {"iliac", Landmark::kPelvis},
      {"sacr", Landmark::kPelvis},
      {"sacrum", Landmark::kPelvis},
      {"sacral", Landmark::kPelvis},
      {"sac", Landmark::kPelvis},
      {"vsac", Landmark::kPelvis},
      {"s2", Landmark::kPelvis},
      {"pv", Landmark::kPelvis},
      {"pelvis", Landmark::kPelvis},
      {"waist", Landmark::kPelvis},
      // Head: PiG FHD/BHD, Head, Top.Head, temple, French tete.
      {"head", Landmark::kHead},
      {"fhd", Landmark::kHead},
      {"bhd", Landmark::kHead},
      {"temple", Landmark::kHead},
      {"tete", Landmark::kHead},
      {"tet", Landmark::kHead},
  };
  return table;
}

// Tokens that make a label something other than a skin marker on that landmark.
bool not_a_marker(const std::string& token) {
  static const char* const kWords[] = {"angle", "angles", "moment", "moments", "power",  "powers",
                                       "force", "forces", "com",    "cog",     "centre", "center",
                                       "jc",    "hjc",    "kjc",    "ajc",     "joint",  "origin"};
  for (const char* w : kWords) {
    if (token == w) return true;
  }
  return false;
}

LabelSide side_word(const std::string& token) {
  static const char* const kLeft[] = {"l", "left", "lt", "g", "gauche", "links"};
  static const char* const kRight[] = {"r", "right", "rt", "d", "droit", "droite", "rechts"};
  for (const char* w : kLeft) {
    if (token == w) return LabelSide::kLeft;
  }
  for (const char* w : kRight) {
    if (token == w) return LabelSide::kRight;
  }
  return LabelSide::kNone;
}

// French landmark words, the only ones a glued G/D side letter may precede ("GTalon"): a glued
// "d" or "g" before an abbreviation would be read too eagerly.
bool french_word(const std::string& token) {
  return token == "talon" || token == "orteil" || token == "cheville" || token == "malleole" ||
         token == "metatarse" || token == "tete";
}

const Landmark* find_landmark(const std::string& token) {
  const auto& table = landmark_tokens();
  const auto it = table.find(token);
  return it == table.end() ? nullptr : &it->second;
}

}  // namespace

BodySegment segment_of(Landmark landmark) {
  switch (landmark) {
    case Landmark::kHeel:
    case Landmark::kToe:
    case Landmark::kAnkle:
    case Landmark::kMetatarsal:
    case Landmark::kMidfoot:
    case Landmark::kFoot:
      return BodySegment::kFoot;
    case Landmark::kPelvis:
      return BodySegment::kPelvis;
    case Landmark::kHead:
      return BodySegment::kHead;
    case Landmark::kNone:
      break;
  }
  return BodySegment::kNone;
}

const char* to_string(Landmark landmark) {
  switch (landmark) {
    case Landmark::kHeel:
      return "heel";
    case Landmark::kToe:
      return "toe";
    case Landmark::kAnkle:
      return "ankle";
    case Landmark::kMetatarsal:
      return "metatarsal";
    case Landmark::kMidfoot:
      return "midfoot";
    case Landmark::kFoot:
      return "foot";
    case Landmark::kPelvis:
      return "pelvis";
    case Landmark::kHead:
      return "head";
    case Landmark::kNone:
      break;
  }
  return "";
}

const char* to_string(LabelSide side) {
  return side == LabelSide::kLeft ? "left" : side == LabelSide::kRight ? "right" : "";
}

std::vector<std::string> marker_label_tokens(std::string_view label) {
  const auto colon = label.rfind(':');
  if (colon != std::string_view::npos) label.remove_prefix(colon + 1);
  std::vector<std::string> tokens;
  std::string current;
  const auto flush = [&] {
    if (!current.empty()) tokens.push_back(ascii_lower(current));
    current.clear();
  };
  for (std::size_t i = 0; i < label.size(); ++i) {
    const char c = label[i];
    if (!is_alnum(c)) {
      flush();
      continue;
    }
    if (!current.empty()) {
      const char prev = current.back();
      const bool digit_edge = is_digit(prev) != is_digit(c);
      const bool camel_edge = is_lower(prev) && is_upper(c);
      if (digit_edge || camel_edge) flush();
    }
    current += c;
  }
  flush();
  return tokens;
}

LabelClass classify_marker_label(std::string_view label) {
  const std::vector<std::string> tokens = marker_label_tokens(label);
  LabelClass out;
  LabelSide word_side = LabelSide::kNone;
  bool conflicting_sides = false;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    if (not_a_marker(t)) return {};
    if (const LabelSide s = side_word(t); s != LabelSide::kNone) {
      if (word_side != LabelSide::kNone && word_side != s) conflicting_sides = true;
      if (word_side == LabelSide::kNone) {
        word_side = s;
        out.side_token = t;
      }
      continue;
    }
    if (out.landmark != Landmark::kNone) continue;  // the first landmark token decides
    // A side letter glued to the landmark first ("lmal" is the left malleolus), then the token
    // itself, then with the digits that follow it ("s" + "2": the S2 sacral marker).
    if (t.size() > 1) {
      const char first = t[0];
      const std::string rest = t.substr(1);
      const bool lr = first == 'l' || first == 'r';
      const bool gd = (first == 'g' || first == 'd') && french_word(rest);
      if (lr || gd) {
        if (const Landmark* l = find_landmark(rest)) {
          out.landmark = *l;
          out.landmark_token = rest;
          if (word_side == LabelSide::kNone) {
            word_side = first == 'l' || first == 'g' ? LabelSide::kLeft : LabelSide::kRight;
            out.side_token = std::string(1, first);
          }
          continue;
        }
      }
    }
    if (const Landmark* l = find_landmark(t)) {
      out.landmark = *l;
      out.landmark_token = t;
      continue;
    }
    if (i + 1 < tokens.size() && is_digit(tokens[i + 1][0])) {
      if (const Landmark* l = find_landmark(t + tokens[i + 1])) {
        out.landmark = *l;
        out.landmark_token = t + tokens[i + 1];
      }
    }
  }
  if (out.landmark == Landmark::kNone) return {};
  out.side = conflicting_sides ? LabelSide::kNone : word_side;
  if (conflicting_sides) out.side_token.clear();
  return out;
}

}  // namespace holostep::io
