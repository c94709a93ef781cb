#include "runtime/planner/plan_json.h"

#include <cmath>
#include <cstdint>
#include <exception>
#include <string>

#include <nlohmann/json.hpp>

#include "runtime/planner/json_number.h"
#include "runtime/planner/obstacle_fields.h"

namespace holostep::runtime {
namespace {

constexpr double kPiD = 3.14159265358979323846;
float to_rad(double deg) { return static_cast<float>(deg * (kPiD / 180.0)); }

// ---- writer ----------------------------------------------------------------------------------

struct Writer {
  std::string out;
  bool first = true;  // no comma before the first member of an object or array

  void open(char c) {
    out += c;
    first = true;
  }
  void close(char c) {
    out += c;
    first = false;
  }
  void key(const char* k) {
    if (!first) out += ',';
    first = false;
    out += '"';
    out += k;
    out += "\":";
  }
  void element() {
    if (!first) out += ',';
    first = false;
  }
  void number(const char* k, float v) {
    key(k);
    detail::append_number(out, v);
  }
  void degrees(const char* k, float radians) {
    key(k);
    detail::append_degrees(out, radians);
  }
  void integer(const char* k, std::uint64_t v) {
    key(k);
    out += std::to_string(v);
  }
  void text(const char* k, const char* v) {
    key(k);
    out += '"';
    out += v;  // only the planner's own identifiers: nothing to escape
    out += '"';
  }
  void boolean(const char* k, bool v) {
    key(k);
    out += v ? "true" : "false";
  }
  void pose(const char* k, const GroundPose& p) {
    key(k);
    open('{');
    number("x_m", p.position.x);
    number("y_m", p.position.y);
    degrees("heading_deg", p.heading_rad);
    close('}');
  }
  void rest(const char* k, const RestPose& r) {
    key(k);
    open('{');
    pose("pelvis", r.pelvis);
    pose("left", r.left);
    pose("right", r.right);
    close('}');
  }
};

const char* override_value(Override what, int v) {
  if (what == Override::kStartingFootChanged) return to_string(static_cast<Foot>(v & 1));
  return to_string(static_cast<Strategy>(v < 0 || v >= kStrategyCount ? 2 : v));
}

}  // namespace

std::string plan_to_json(const Plan& plan) {
  Writer w;
  w.out.reserve(1024 + 160 * plan.footprint_count + 150 * plan.pelvis.key_count);
  w.open('{');
  w.text("schema", kPlanSchema);
  w.number("body_height_m", plan.body_height_m);
  w.boolean("model_used", plan.model_used);
  w.text("placement", to_string(plan.placement));
  w.text("starting_foot", to_string(plan.starting_foot));
  w.integer("step_count", static_cast<std::uint64_t>(plan.step_count < 0 ? 0 : plan.step_count));
  w.text("strategy", to_string(plan.strategy));
  w.boolean("strategy_from_exemplar", plan.strategy_from_exemplar);
  w.key("probabilities");
  w.open('{');
  w.key("starting_foot");
  w.open('{');
  w.number("left", plan.p_left);
  w.number("right", 1.0f - plan.p_left);
  w.close('}');
  w.key("step_count");
  w.open('[');
  for (const float p : plan.p_step_count) {
    w.element();
    detail::append_number(w.out, p);
  }
  w.close(']');
  w.key("strategy");
  w.open('{');
  for (int s = 0; s < kStrategyCount; ++s) {
    w.number(to_string(static_cast<Strategy>(s)), plan.p_strategy[s]);
  }
  w.close('}');
  w.close('}');
  w.boolean("extrapolated", plan.extrapolated);
  w.rest("start", plan.start);
  w.rest("final", plan.final_pose);
  w.key("footprints");
  w.open('[');
  const int n = plan.footprint_count < 0 ? 0 : std::min(plan.footprint_count, kMaxFootprints);
  for (int j = 0; j < n; ++j) {
    const Footprint& f = plan.footprints[j];
    w.element();
    w.open('{');
    w.text("foot", to_string(f.foot));
    w.text("kind", to_string(f.kind));
    w.text("pivot", to_string(f.pivot));
    w.number("x_m", f.pose.position.x);
    w.number("y_m", f.pose.position.y);
    w.degrees("heading_deg", f.pose.heading_rad);
    w.number("lift_s", f.lift_s);
    w.number("land_s", f.land_s);
    w.close('}');
  }
  w.close(']');
  w.key("pelvis_curve");
  w.open('[');
  const int keys = plan.pelvis.key_count < 0 ? 0 : std::min(plan.pelvis.key_count, kMaxPelvisKeys);
  for (int k = 0; k < keys; ++k) {
    const PelvisKey& key = plan.pelvis.keys[k];
    w.element();
    w.open('{');
    w.number("t_s", key.t_s);
    w.number("x_m", key.pose.position.x);
    w.number("y_m", key.pose.position.y);
    w.degrees("heading_deg", key.pose.heading_rad);
    w.number("vx_mps", key.velocity_mps.x);
    w.number("vy_mps", key.velocity_mps.y);
    w.degrees("yaw_rate_degps", key.yaw_rate_radps);
    w.close('}');
  }
  w.close(']');
  w.number("duration_s", plan.duration_s);
  w.key("overrides");
  w.open('[');
  const int m = plan.override_count < 0 ? 0 : std::min(plan.override_count, kMaxOverrides);
  for (int i = 0; i < m; ++i) {
    const OverrideNote& o = plan.overrides[i];
    w.element();
    w.open('{');
    w.text("what", to_string(o.what));
    if (o.what == Override::kStepCountRaised || o.what == Override::kObstacleDetour) {
      w.integer("requested", static_cast<std::uint64_t>(o.requested < 0 ? 0 : o.requested));
      w.integer("used", static_cast<std::uint64_t>(o.used < 0 ? 0 : o.used));
    } else {
      w.text("requested", override_value(o.what, o.requested));
      w.text("used", override_value(o.what, o.used));
    }
    w.text("limit", o.limit != nullptr ? o.limit : "");
    w.close('}');
  }
  w.close(']');
  w.integer("seed", plan.seed);
  w.number("variability", plan.variability);
  // Optional (a plan executed in parts, docs/formats.md): absent for a plan planned in one go.
  const int segs = plan.segment_count < 0 ? 0 : std::min(plan.segment_count, kMaxPlanSegments);
  if (segs > 0) {
    w.key("segments");
    w.open('[');
    for (int i = 0; i < segs; ++i) {
      const PlanSegment& g = plan.segments[i];
      w.element();
      w.open('{');
      w.number("start_s", g.start_s);
      w.integer("first_footprint",
                static_cast<std::uint64_t>(g.first_footprint < 0 ? 0 : g.first_footprint));
      w.text("start_state", g.at_rest ? "rest" : "moving");
      w.pose("start_pelvis", g.start_pelvis);
      w.number("start_vx_mps", g.start_velocity_mps.x);
      w.number("start_vy_mps", g.start_velocity_mps.y);
      w.degrees("start_yaw_rate_degps", g.start_yaw_rate_radps);
      w.pose("goal", g.goal);
      w.close('}');
    }
    w.close(']');
  }
  w.close('}');
  w.out += '\n';
  return w.out;
}

// ---- parser ----------------------------------------------------------------------------------

namespace {

using nlohmann::json;

// The limits a plan may name (static strings, so that a parsed OverrideNote can point at them).
constexpr const char* kLimitNames[] = {
    "",
    "alternation",
    "max_step_bh",
    "max_step_length_bh",
    "max_back_step_length_bh",
    "max_step_width_bh",
    "max_step_turn_deg",
    "min_move_m",
    "max_feet_yaw_deg",
    "max_feet_toe_in_deg",
    "max_feet_distance_bh",
    "no_crossing",  // the names of plans written before the limits came from the model
    "min_feet_gap_m",
    "no_exemplar_near",
    "max_feet_crossing_bh",
    "min_feet_gap_bh",
    "no_placement_model",
};

struct Parse {
  std::string error;

  bool fail(const std::string& path, const std::string& why) {
    if (error.empty()) error = path + ": " + why;
    return false;
  }
  const json* member(const json& obj, const std::string& path, const char* k) {
    if (!obj.is_object()) {
      fail(path, "expected an object");
      return nullptr;
    }
    const auto it = obj.find(k);
    if (it == obj.end()) {
      fail(path.empty() ? k : path + "." + k, "missing");
      return nullptr;
    }
    return &*it;
  }
  static std::string at(const std::string& path, const char* k) {
    return path.empty() ? std::string(k) : path + "." + k;
  }
  bool number(const json& obj, const std::string& path, const char* k, double& v) {
    const json* j = member(obj, path, k);
    if (j == nullptr) return false;
    if (!j->is_number()) return fail(at(path, k), "expected a number");
    v = j->get<double>();
    if (!std::isfinite(v) || std::abs(v) > 3.0e38) return fail(at(path, k), "not a finite number");
    return true;
  }
  bool number(const json& obj, const std::string& path, const char* k, float& v) {
    double d = 0.0;
    if (!number(obj, path, k, d)) return false;
    v = static_cast<float>(d);
    return true;
  }
  bool angle(const json& obj, const std::string& path, const char* k, float& rad) {
    double d = 0.0;
    if (!number(obj, path, k, d)) return false;
    rad = to_rad(d);
    return true;
  }
  bool integer(const json& obj, const std::string& path, const char* k, std::uint64_t& v,
               std::uint64_t max) {
    const json* j = member(obj, path, k);
    if (j == nullptr) return false;
    if (!j->is_number_integer() ||
        (j->is_number_integer() && !j->is_number_unsigned() && j->get<std::int64_t>() < 0)) {
      return fail(at(path, k), "expected a non-negative integer");
    }
    v = j->get<std::uint64_t>();
    if (v > max) return fail(at(path, k), "larger than " + std::to_string(max));
    return true;
  }
  bool boolean(const json& obj, const std::string& path, const char* k, bool& v) {
    const json* j = member(obj, path, k);
    if (j == nullptr) return false;
    if (!j->is_boolean()) return fail(at(path, k), "expected true or false");
    v = j->get<bool>();
    return true;
  }
  // One of `names` (index into it).
  template <std::size_t N>
  bool choice(const json& obj, const std::string& path, const char* k,
              const char* const (&names)[N], int& v) {
    const json* j = member(obj, path, k);
    if (j == nullptr) return false;
    if (j->is_string()) {
      const std::string s = j->get<std::string>();
      for (std::size_t i = 0; i < N; ++i) {
        if (s == names[i]) {
          v = static_cast<int>(i);
          return true;
        }
      }
    }
    std::string known;
    for (std::size_t i = 0; i < N; ++i) known += std::string(i ? ", " : "") + names[i];
    return fail(at(path, k), "expected one of " + known);
  }
  bool pose(const json& obj, const std::string& path, const char* k, GroundPose& p) {
    const json* j = member(obj, path, k);
    if (j == nullptr) return false;
    const std::string here = at(path, k);
    return number(*j, here, "x_m", p.position.x) && number(*j, here, "y_m", p.position.y) &&
           angle(*j, here, "heading_deg", p.heading_rad);
  }
  bool rest(const json& obj, const char* k, RestPose& r) {
    const json* j = member(obj, "", k);
    if (j == nullptr) return false;
    return pose(*j, k, "pelvis", r.pelvis) && pose(*j, k, "left", r.left) &&
           pose(*j, k, "right", r.right);
  }
  const json* array(const json& obj, const char* k, std::size_t max) {
    const json* j = member(obj, "", k);
    if (j == nullptr) return nullptr;
    if (!j->is_array()) {
      fail(k, "expected an array");
      return nullptr;
    }
    if (j->size() > max) {
      fail(k, "more than " + std::to_string(max) + " entries");
      return nullptr;
    }
    return j;
  }
};

constexpr const char* kFeet[] = {"left", "right"};
constexpr const char* kStrategies[] = {"line_of_sight", "shortest_path", "other"};
constexpr const char* kKinds[] = {"forward", "side", "back", "pivot"};
constexpr const char* kPivots[] = {"none", "heel", "toe"};
constexpr const char* kPlacements[] = {"none", "exemplar", "rule", "aggregate"};
constexpr const char* kOverrides[] = {"step_count_raised", "starting_foot_changed",
                                      "strategy_changed", "obstacle_detour"};
// A detour's shift in millimetres is at most the goal's distance bound many times over.
constexpr std::uint64_t kMaxDetourMm = 100000;

// The optional "segments" of a plan executed in parts (absent: planned in one go).
bool parse_segments(const json& doc, Parse& p, Plan& plan) {
  plan.segment_count = 0;
  if (!doc.contains("segments")) return true;
  const json* segs = p.array(doc, "segments", kMaxPlanSegments);
  if (segs == nullptr) return false;
  static constexpr const char* kStartStates[] = {"rest", "moving"};
  std::uint64_t u = 0;
  int v = 0;
  for (std::size_t i = 0; i < segs->size(); ++i) {
    const std::string path = "segments[" + std::to_string(i) + "]";
    const json& j = (*segs)[i];
    PlanSegment& g = plan.segments[i];
    if (!p.number(j, path, "start_s", g.start_s)) return false;
    if (!(g.start_s >= 0.0f)) return p.fail(path + ".start_s", "negative");
    if (i > 0 && !(g.start_s >= plan.segments[i - 1].start_s)) {
      return p.fail(path + ".start_s", "earlier than the previous segment's");
    }
    if (!p.integer(j, path, "first_footprint", u, static_cast<std::uint64_t>(plan.step_count))) {
      return false;
    }
    g.first_footprint = static_cast<int>(u);
    if (!p.choice(j, path, "start_state", kStartStates, v)) return false;
    g.at_rest = v == 0;
    if (!p.pose(j, path, "start_pelvis", g.start_pelvis) ||
        !p.number(j, path, "start_vx_mps", g.start_velocity_mps.x) ||
        !p.number(j, path, "start_vy_mps", g.start_velocity_mps.y) ||
        !p.angle(j, path, "start_yaw_rate_degps", g.start_yaw_rate_radps) ||
        !p.pose(j, path, "goal", g.goal)) {
      return false;
    }
  }
  plan.segment_count = static_cast<int>(segs->size());
  return true;
}

bool parse_into(const json& doc, Parse& p, Plan& plan) {
  if (!doc.is_object()) return p.fail("plan", "expected a JSON object");
  const json* schema = p.member(doc, "", "schema");
  if (schema == nullptr) return false;
  if (!schema->is_string() || schema->get<std::string>() != kPlanSchema) {
    return p.fail("schema", std::string("expected \"") + kPlanSchema + "\"");
  }
  int v = 0;
  std::uint64_t u = 0;
  if (!p.number(doc, "", "body_height_m", plan.body_height_m)) return false;
  if (!(plan.body_height_m > 0.0f)) return p.fail("body_height_m", "must be positive");
  if (!p.boolean(doc, "", "model_used", plan.model_used)) return false;
  if (!p.choice(doc, "", "placement", kPlacements, v)) return false;
  plan.placement = static_cast<Placement>(v);
  if (!p.choice(doc, "", "starting_foot", kFeet, v)) return false;
  plan.starting_foot = static_cast<Foot>(v);
  if (!p.integer(doc, "", "step_count", u, kMaxFootprints)) return false;
  plan.step_count = static_cast<int>(u);
  if (!p.choice(doc, "", "strategy", kStrategies, v)) return false;
  plan.strategy = static_cast<Strategy>(v);
  if (!p.boolean(doc, "", "strategy_from_exemplar", plan.strategy_from_exemplar)) return false;

  const json* probs = p.member(doc, "", "probabilities");
  if (probs == nullptr) return false;
  const json* foot_p = p.member(*probs, "probabilities", "starting_foot");
  if (foot_p == nullptr || !p.number(*foot_p, "probabilities.starting_foot", "left", plan.p_left)) {
    return false;
  }
  const json* counts = p.member(*probs, "probabilities", "step_count");
  if (counts == nullptr) return false;
  if (!counts->is_array() || counts->size() != plan.p_step_count.size()) {
    return p.fail("probabilities.step_count",
                  "expected an array of " + std::to_string(plan.p_step_count.size()) + " numbers");
  }
  for (std::size_t c = 0; c < plan.p_step_count.size(); ++c) {
    const json& x = (*counts)[c];
    if (!x.is_number() || !std::isfinite(x.get<double>())) {
      return p.fail("probabilities.step_count[" + std::to_string(c) + "]", "not a finite number");
    }
    plan.p_step_count[c] = x.get<float>();
  }
  const json* strat_p = p.member(*probs, "probabilities", "strategy");
  if (strat_p == nullptr) return false;
  for (int s = 0; s < kStrategyCount; ++s) {
    if (!p.number(*strat_p, "probabilities.strategy", kStrategies[s], plan.p_strategy[s])) {
      return false;
    }
  }
  if (!p.boolean(doc, "", "extrapolated", plan.extrapolated)) return false;
  if (!p.rest(doc, "start", plan.start) || !p.rest(doc, "final", plan.final_pose)) return false;

  const json* fps = p.array(doc, "footprints", kMaxFootprints);
  if (fps == nullptr) return false;
  if (fps->size() != static_cast<std::size_t>(plan.step_count)) {
    return p.fail("footprints", "holds " + std::to_string(fps->size()) +
                                    " moves but step_count is " + std::to_string(plan.step_count));
  }
  plan.footprint_count = static_cast<int>(fps->size());
  for (std::size_t j = 0; j < fps->size(); ++j) {
    const std::string path = "footprints[" + std::to_string(j) + "]";
    const json& f = (*fps)[j];
    Footprint& fp = plan.footprints[j];
    if (!p.choice(f, path, "foot", kFeet, v)) return false;
    fp.foot = static_cast<Foot>(v);
    if (!p.choice(f, path, "kind", kKinds, v)) return false;
    fp.kind = static_cast<StepKind>(v);
    if (!p.choice(f, path, "pivot", kPivots, v)) return false;
    fp.pivot = static_cast<Pivot>(v);
    if (!p.number(f, path, "x_m", fp.pose.position.x) ||
        !p.number(f, path, "y_m", fp.pose.position.y) ||
        !p.angle(f, path, "heading_deg", fp.pose.heading_rad) ||
        !p.number(f, path, "lift_s", fp.lift_s) || !p.number(f, path, "land_s", fp.land_s)) {
      return false;
    }
    if (!(fp.land_s >= fp.lift_s)) return p.fail(path + ".land_s", "before lift_s");
  }
  for (std::size_t j = fps->size(); j < kMaxFootprints; ++j) plan.footprints[j] = Footprint{};

  const json* keys = p.array(doc, "pelvis_curve", kMaxPelvisKeys);
  if (keys == nullptr) return false;
  plan.pelvis.key_count = static_cast<int>(keys->size());
  for (std::size_t k = 0; k < keys->size(); ++k) {
    const std::string path = "pelvis_curve[" + std::to_string(k) + "]";
    const json& j = (*keys)[k];
    PelvisKey& key = plan.pelvis.keys[k];
    if (!p.number(j, path, "t_s", key.t_s) || !p.number(j, path, "x_m", key.pose.position.x) ||
        !p.number(j, path, "y_m", key.pose.position.y) ||
        !p.angle(j, path, "heading_deg", key.pose.heading_rad) ||
        !p.number(j, path, "vx_mps", key.velocity_mps.x) ||
        !p.number(j, path, "vy_mps", key.velocity_mps.y) ||
        !p.angle(j, path, "yaw_rate_degps", key.yaw_rate_radps)) {
      return false;
    }
    if (k > 0 && !(key.t_s >= plan.pelvis.keys[k - 1].t_s)) {
      return p.fail(path + ".t_s", "earlier than the previous key");
    }
  }
  for (std::size_t k = keys->size(); k < kMaxPelvisKeys; ++k) plan.pelvis.keys[k] = PelvisKey{};
  if (!p.number(doc, "", "duration_s", plan.duration_s)) return false;
  if (!(plan.duration_s >= 0.0f)) return p.fail("duration_s", "negative");

  const json* ovs = p.array(doc, "overrides", kMaxOverrides);
  if (ovs == nullptr) return false;
  plan.override_count = static_cast<int>(ovs->size());
  for (std::size_t i = 0; i < ovs->size(); ++i) {
    const std::string path = "overrides[" + std::to_string(i) + "]";
    const json& o = (*ovs)[i];
    OverrideNote& note = plan.overrides[i];
    if (!p.choice(o, path, "what", kOverrides, v)) return false;
    note.what = static_cast<Override>(v);
    if (note.what == Override::kStepCountRaised) {
      if (!p.integer(o, path, "requested", u, kMaxFootprints)) return false;
      note.requested = static_cast<int>(u);
      if (!p.integer(o, path, "used", u, kMaxFootprints)) return false;
      note.used = static_cast<int>(u);
    } else if (note.what == Override::kObstacleDetour) {
      if (!p.integer(o, path, "requested", u, 0)) return false;
      note.requested = 0;
      if (!p.integer(o, path, "used", u, kMaxDetourMm)) return false;
      note.used = static_cast<int>(u);
    } else if (note.what == Override::kStartingFootChanged) {
      if (!p.choice(o, path, "requested", kFeet, note.requested)) return false;
      if (!p.choice(o, path, "used", kFeet, note.used)) return false;
    } else {
      if (!p.choice(o, path, "requested", kStrategies, note.requested)) return false;
      if (!p.choice(o, path, "used", kStrategies, note.used)) return false;
    }
    // An obstacle's field ("obstacles[2].pelvis") or one of the limits.
    const auto lim = o.is_object() ? o.find("limit") : o.end();
    const char* obstacle = lim != o.end() && lim->is_string()
                               ? detail::find_obstacle_field(lim->get<std::string>())
                               : nullptr;
    if (obstacle != nullptr) {
      note.limit = obstacle;
    } else {
      if (!p.choice(o, path, "limit", kLimitNames, v)) return false;
      note.limit = kLimitNames[v];
    }
  }
  if (!p.integer(doc, "", "seed", plan.seed, UINT64_MAX)) return false;
  if (!p.number(doc, "", "variability", plan.variability)) return false;
  return parse_segments(doc, p, plan);
}

}  // namespace

PlanParseResult parse_plan_json(std::string_view text, Plan& plan) {
  PlanParseResult r;
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const std::exception& e) {
    r.error = std::string("not JSON: ") + e.what();
    return r;
  }
  Parse p;
  Plan parsed;
  if (!parse_into(doc, p, parsed)) {
    r.error = p.error;
    return r;
  }
  plan = parsed;
  r.ok = true;
  return r;
}

}  // namespace holostep::runtime
