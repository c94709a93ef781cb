#include "analysis/synth/body_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace holostep::synth {
namespace {

// Heights below are for a 1.80 m body and scale with its height. Lateral coordinates are given
// for the left side (x right, y forward, z up); the right side mirrors x.
constexpr double kReferenceHeightM = 1.80;

// Seed layout, left foot: lateral front, toe tip, medial front, back of the ankle. The three
// front markers sit 0.21 m ahead of the back one and the four average to (0, 0) on the ground.
constexpr Vec3 kSeedFoot[4] = {
    {-0.030, 0.0325, 0.055}, {0.004, 0.0975, 0.050}, {0.026, 0.0275, 0.068}, {0.0, -0.1575, 0.040}};
// Plug-in Gait left foot: heel, toe (2nd metatarsal head), lateral malleolus; centroid (0, 0).
constexpr Vec3 kPigFoot[3] = {{0.0, -0.10, 0.030}, {0.035, 0.14, 0.030}, {-0.035, -0.04, 0.080}};

constexpr Vec3 kAnkleJoint{0.0, -0.11, 0.08};  // foot frame
constexpr double kHipHalfWidthM = 0.09;
constexpr double kHipHeightBh = 0.51;  // hip joint height / body height
constexpr double kShankAlongLeg = 0.25;
constexpr double kThighAlongLeg = 0.58;
constexpr double kShankLateralM = 0.045;
constexpr double kThighLateralM = 0.06;

struct BodyPoint {
  double x, y, z_bh;  // pelvis frame, height as a fraction of body height
};
constexpr BodyPoint kSeedPelvis[2] = {{-0.06, 0.0, 0.615}, {0.06, 0.0, 0.607}};
constexpr BodyPoint kSeedTrunk[2] = {{-0.09, -0.02, 0.809}, {0.09, 0.01, 0.814}};
constexpr BodyPoint kSeedHead[3] = {{-0.03, 0.07, 1.75 / kReferenceHeightM},
                                    {-0.05, -0.04, 1.735 / kReferenceHeightM},
                                    {0.06, -0.03, 1.72 / kReferenceHeightM}};
// BTS left foot: 5th metatarsal head and lateral malleolus, on the foot's axis so that their
// ground centroid is the foot's ground pose and the malleolus (back) points at the metatarsal.
constexpr Vec3 kBtsFoot[2] = {{0.0, 0.10, 0.025}, {0.0, -0.10, 0.075}};
// ASIS in front, sacrum behind, on published anatomy for the 1.80 m body: the hip joint at 0.530
// of the body height (Winter's table) and 0.30 of the 0.24 m inter-ASIS distance below the ASIS
// (Bell, Pedersen and Brand 1990), so the ASIS at 0.530 + 0.072 / 1.80 = 0.570.
constexpr BodyPoint kBtsPelvis[3] = {
    {-0.12, 0.09, 0.570}, {0.12, 0.09, 0.570}, {0.0, -0.10, 0.590}};
// ASIS in front, PSIS behind, centred on the pelvis ground point.
constexpr BodyPoint kPigPelvis[4] = {
    {-0.12, 0.09, 0.530}, {0.12, 0.09, 0.530}, {-0.05, -0.09, 0.556}, {0.05, -0.09, 0.556}};

Vec3 mirror(Vec3 v, Foot foot) { return foot == Foot::kLeft ? v : Vec3{-v.x, v.y, v.z}; }

// Foot frame -> world: pitch about the foot's lateral axis (positive = toe down), lift, heading.
Vec3 foot_to_world(const FootState& s, Vec3 local) {
  const double c = std::cos(s.pitch_rad);
  const double sn = std::sin(s.pitch_rad);
  const double y = local.y * c + local.z * sn;
  const double z = local.z * c - local.y * sn;
  const Vec2 d = rotate({local.x, y}, s.ground.heading_rad);
  return {s.ground.x_m + d.x, s.ground.y_m + d.y, z + s.lift_m};
}

Vec3 body_to_world(const PlanarPose& pelvis, BodyPoint p, double body_height_m) {
  const Vec2 d = rotate({p.x, p.y}, pelvis.heading_rad);
  return {pelvis.x_m + d.x, pelvis.y_m + d.y, p.z_bh * body_height_m};
}

Vec3 lerp(Vec3 a, Vec3 b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t};
}

Vec3 add_planar(Vec3 a, Vec2 d) { return {a.x + d.x, a.y + d.y, a.z}; }

// Shank and thigh markers on the straight line from ankle to hip, pushed outwards: the legs
// are not rigid, which the analysis never relies on.
void place_leg(const FootState& foot, const PlanarPose& pelvis, Foot side, double body_height_m,
               Vec3& shank, Vec3& thigh) {
  const double outward = side == Foot::kLeft ? -1.0 : 1.0;
  const Vec3 ankle = foot_to_world(foot, kAnkleJoint);
  const Vec3 hip =
      body_to_world(pelvis, {outward * kHipHalfWidthM, 0.0, kHipHeightBh}, body_height_m);
  shank = add_planar(lerp(ankle, hip, kShankAlongLeg),
                     rotate({outward * kShankLateralM, 0.0}, foot.ground.heading_rad));
  thigh = add_planar(lerp(ankle, hip, kThighAlongLeg),
                     rotate({outward * kThighLateralM, 0.0}, pelvis.heading_rad));
}

}  // namespace

const char* to_string(MarkerLayout layout) {
  switch (layout) {
    case MarkerLayout::kPhasespace19:
      return "phasespace19";
    case MarkerLayout::kPlugInGait:
      return "plug-in-gait";
    case MarkerLayout::kBtsGait:
      return "bts-gait";
  }
  return "?";
}

std::optional<MarkerLayout> parse_layout(const std::string& name) {
  if (name == "phasespace19") return MarkerLayout::kPhasespace19;
  if (name == "plug-in-gait") return MarkerLayout::kPlugInGait;
  if (name == "bts-gait") return MarkerLayout::kBtsGait;
  return std::nullopt;
}

std::vector<std::string> marker_labels(MarkerLayout layout) {
  if (layout == MarkerLayout::kPlugInGait) {
    return {"LHEE", "LTOE", "LANK", "RHEE", "RTOE", "RANK", "LASI", "RASI", "LPSI", "RPSI"};
  }
  if (layout == MarkerLayout::kBtsGait) {
    return {"l met", "l mall", "r met", "r mall", "l asis", "r asis", "sacrum"};
  }
  std::vector<std::string> labels;
  for (int i = 0; i < 19; ++i) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "M%03d", i);
    labels.emplace_back(buf);
  }
  return labels;
}

std::vector<std::size_t> foot_marker_indices(MarkerLayout layout, Foot foot) {
  if (layout == MarkerLayout::kPlugInGait) {
    return foot == Foot::kLeft ? std::vector<std::size_t>{0, 1, 2}
                               : std::vector<std::size_t>{3, 4, 5};
  }
  if (layout == MarkerLayout::kBtsGait) {
    return foot == Foot::kLeft ? std::vector<std::size_t>{0, 1} : std::vector<std::size_t>{2, 3};
  }
  return foot == Foot::kLeft ? std::vector<std::size_t>{0, 1, 2, 3}
                             : std::vector<std::size_t>{6, 7, 8, 9};
}

std::vector<std::size_t> pelvis_marker_indices(MarkerLayout layout) {
  if (layout == MarkerLayout::kPlugInGait) return {6, 7, 8, 9};
  if (layout == MarkerLayout::kBtsGait) return {4, 5, 6};
  return {12, 13};
}

double head_top_m(MarkerLayout layout, double body_height_m) {
  if (layout != MarkerLayout::kPhasespace19) return 0.0;
  double top = 0.0;
  for (const BodyPoint& p : kSeedHead) top = std::max(top, p.z_bh * body_height_m);
  return top;
}

void place_markers(MarkerLayout layout, const BodyState& body, double body_height_m,
                   std::vector<Vec3>& out) {
  if (layout == MarkerLayout::kPlugInGait) {
    out.resize(10);
    for (int i = 0; i < 3; ++i) {
      out[i] = foot_to_world(body.left, kPigFoot[i]);
      out[3 + i] = foot_to_world(body.right, mirror(kPigFoot[i], Foot::kRight));
    }
    for (int i = 0; i < 4; ++i)
      out[6 + i] = body_to_world(body.pelvis, kPigPelvis[i], body_height_m);
    return;
  }
  if (layout == MarkerLayout::kBtsGait) {
    out.resize(7);
    for (int i = 0; i < 2; ++i) {
      out[i] = foot_to_world(body.left, kBtsFoot[i]);
      out[2 + i] = foot_to_world(body.right, mirror(kBtsFoot[i], Foot::kRight));
    }
    for (int i = 0; i < 3; ++i) {
      out[4 + i] = body_to_world(body.pelvis, kBtsPelvis[i], body_height_m);
    }
    return;
  }
  out.resize(19);
  // The right foot lists medial, tip, lateral, back: the seed's order (M006 is medial).
  constexpr int kRightOrder[4] = {2, 1, 0, 3};
  for (int i = 0; i < 4; ++i) {
    out[i] = foot_to_world(body.left, kSeedFoot[i]);
    out[6 + i] = foot_to_world(body.right, mirror(kSeedFoot[kRightOrder[i]], Foot::kRight));
  }
  place_leg(body.left, body.pelvis, Foot::kLeft, body_height_m, out[4], out[5]);
  place_leg(body.right, body.pelvis, Foot::kRight, body_height_m, out[10], out[11]);
  for (int i = 0; i < 2; ++i) {
    out[12 + i] = body_to_world(body.pelvis, kSeedPelvis[i], body_height_m);
    out[14 + i] = body_to_world(body.pelvis, kSeedTrunk[i], body_height_m);
  }
  for (int i = 0; i < 3; ++i) out[16 + i] = body_to_world(body.pelvis, kSeedHead[i], body_height_m);
}

}  // namespace holostep::synth
