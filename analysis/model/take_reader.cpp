#include "analysis/model/take_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace holostep::model {
namespace {

using nlohmann::json;

struct FieldError {
  std::string field;
  std::string reason;
};

[[noreturn]] void fail(const std::string& field, std::string reason) {
  throw FieldError{field, std::move(reason)};
}

std::string at(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}
std::string at(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

const json& member(const json& obj, std::string_view key, const std::string& path) {
  if (!obj.is_object()) fail(path.empty() ? "(document)" : path, "not an object");
  const auto it = obj.find(key);
  if (it == obj.end()) fail(at(path, key), "missing");
  return *it;
}

double number(const json& obj, std::string_view key, const std::string& path, double lo,
              double hi) {
  const json& j = member(obj, key, path);
  const std::string p = at(path, key);
  // holostep writes a NaN as null (JSON has no NaN).
  if (j.is_null()) fail(p, "null (a NaN when it was written)");
  if (!j.is_number()) fail(p, "not a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(p, "not finite");
  if (v < lo || v > hi) {
    std::ostringstream o;
    o << v << " is outside " << lo << " .. " << hi;
    fail(p, o.str());
  }
  return v;
}

long integer(const json& obj, std::string_view key, const std::string& path, long lo, long hi) {
  const json& j = member(obj, key, path);
  const std::string p = at(path, key);
  if (!j.is_number_integer()) fail(p, "not an integer");
  if (j.is_number_unsigned() && j.get<unsigned long long>() > static_cast<unsigned long long>(hi)) {
    fail(p, "too large");
  }
  const long long v = j.get<long long>();
  if (v < lo || v > hi) {
    fail(p, std::to_string(v) + " is outside " + std::to_string(lo) + " .. " + std::to_string(hi));
  }
  return static_cast<long>(v);
}

bool boolean(const json& obj, std::string_view key, const std::string& path) {
  const json& j = member(obj, key, path);
  if (!j.is_boolean()) fail(at(path, key), "not true or false");
  return j.get<bool>();
}

std::string text(const json& obj, std::string_view key, const std::string& path) {
  const json& j = member(obj, key, path);
  if (!j.is_string()) fail(at(path, key), "not a string");
  return j.get<std::string>();
}

stance::Foot foot(const json& obj, std::string_view key, const std::string& path) {
  const std::string f = text(obj, key, path);
  if (f == "left") return stance::Foot::kLeft;
  if (f == "right") return stance::Foot::kRight;
  fail(at(path, key), "'" + f + "' is not left or right");
}

constexpr double kMaxPosition_m = 1e4;
constexpr double kMaxTime_s = 1e7;
constexpr double kMaxHeading_rad = 1e3;  // unwrapped headings may leave (-pi, pi]

stance::GroundPose pose(const json& obj, std::string_view key, const std::string& path) {
  const json& p = member(obj, key, path);
  const std::string pp = at(path, key);
  return {number(p, "x_m", pp, -kMaxPosition_m, kMaxPosition_m),
          number(p, "y_m", pp, -kMaxPosition_m, kMaxPosition_m),
          number(p, "heading_rad", pp, -kMaxHeading_rad, kMaxHeading_rad)};
}

stance::Strategy strategy(const json& obj, const std::string& path) {
  const std::string s = text(obj, "strategy", path);
  if (s == "line_of_sight") return stance::Strategy::kLineOfSight;
  if (s == "shortest_path") return stance::Strategy::kShortestPath;
  if (s == "other") return stance::Strategy::kOther;
  fail("strategy", "'" + s + "' is not line_of_sight, shortest_path or other");
}

TakeRecord read_document(const json& d) {
  if (!d.is_object()) fail("(document)", "not a JSON object");
  const std::string schema = text(d, "schema", "");
  if (schema != "holostep.take/1") fail("schema", "'" + schema + "' is not holostep.take/1");
  TakeRecord r;
  stance::Take& t = r.take;
  t.name = text(d, "take", "");
  if (t.name.empty()) fail("take", "empty");
  if (d.contains("source") && d["source"].is_string())
    t.source_path = d["source"].get<std::string>();
  t.rate_hz = number(d, "rate_hz", "", 1e-3, 1e6);
  t.frames = static_cast<std::size_t>(integer(d, "frames", "", 0, 2000000000L));
  t.body_height_m = number(d, "body_height_m", "", 0.3, 3.0);
  t.starts_at_rest = boolean(d, "starts_at_rest", "");
  t.ends_at_rest = boolean(d, "ends_at_rest", "");
  const json& stances = member(d, "stances", "");
  if (!stances.is_array()) fail("stances", "not an array");
  for (std::size_t i = 0; i < stances.size(); ++i) {
    const std::string p = at("stances", i);
    const json& s = stances[i];
    stance::Stance st;
    st.foot = foot(s, "foot", p);
    st.start_frame = static_cast<std::size_t>(integer(s, "start_frame", p, 0, 2000000000L));
    st.end_frame = static_cast<std::size_t>(integer(s, "end_frame", p, 0, 2000000000L));
    st.start_s = number(s, "start_s", p, -kMaxTime_s, kMaxTime_s);
    st.end_s = number(s, "end_s", p, -kMaxTime_s, kMaxTime_s);
    if (st.end_s < st.start_s) fail(at(p, "end_s"), "before start_s");
    st.pose = {number(s, "x_m", p, -kMaxPosition_m, kMaxPosition_m),
               number(s, "y_m", p, -kMaxPosition_m, kMaxPosition_m),
               number(s, "heading_rad", p, -kMaxHeading_rad, kMaxHeading_rad)};
    // Contacts and pinned parts are not used by the model; read when present and sound.
    if (s.contains("contact_start_s") && s["contact_start_s"].is_number()) {
      st.contact_start_s = s["contact_start_s"].get<double>();
    }
    if (s.contains("contact_end_s") && s["contact_end_s"].is_number()) {
      st.contact_end_s = s["contact_end_s"].get<double>();
    }
    if (s.contains("pinned_start_s") && s["pinned_start_s"].is_number() &&
        s.contains("pinned_end_s") && s["pinned_end_s"].is_number()) {
      st.pinned = true;
      st.pinned_start_s = s["pinned_start_s"].get<double>();
      st.pinned_end_s = s["pinned_end_s"].get<double>();
    }
    if (s.contains("merged_micro_steps") && s["merged_micro_steps"].is_number_unsigned()) {
      st.merged = s["merged_micro_steps"].get<std::size_t>();
    }
    t.stances.push_back(st);
  }
  const json& sf = member(d, "starting_foot", "");
  if (sf.is_null()) {
    t.starting_foot.reset();
  } else {
    t.starting_foot = foot(d, "starting_foot", "");
  }
  t.step_count = static_cast<int>(integer(d, "step_count", "", -2, 100000));
  t.initial_pelvis = pose(d, "initial_pelvis", "");
  t.final_pelvis = pose(d, "final_pelvis", "");
  const json& target = member(d, "target", "");
  t.dx_m = number(target, "dx_m", "target", -kMaxPosition_m, kMaxPosition_m);
  t.dy_m = number(target, "dy_m", "target", -kMaxPosition_m, kMaxPosition_m);
  t.dx_bh = number(target, "dx_bh", "target", -kMaxPosition_m, kMaxPosition_m);
  t.dy_bh = number(target, "dy_bh", "target", -kMaxPosition_m, kMaxPosition_m);
  t.gamma_deg = number(d, "gamma_deg", "", -180.0, 180.0);
  t.strategy = strategy(d, "");
  if (d.contains("strategy_reason") && d["strategy_reason"].is_string()) {
    t.strategy_reason = d["strategy_reason"].get<std::string>();
  }
  if (d.contains("events") && d["events"].is_array()) {
    for (const json& e : d["events"]) {
      if (!e.is_object() || !e.contains("kind") || !e["kind"].is_string() || !e.contains("foot") ||
          !e["foot"].is_string() || !e.contains("time_s") || !e["time_s"].is_number()) {
        continue;
      }
      stance::TakeEvent ev;
      ev.kind = e["kind"].get<std::string>();
      ev.foot = e["foot"].get<std::string>() == "left" ? stance::Foot::kLeft : stance::Foot::kRight;
      ev.time_s = e["time_s"].get<double>();
      t.events.push_back(ev);
    }
  }
  if (d.contains("calibration") && d["calibration"].is_object()) {
    const json& c = d["calibration"];
    t.calibration_first =
        static_cast<std::size_t>(integer(c, "first_frame", "calibration", 0, 2000000000L));
    t.calibration_last =
        static_cast<std::size_t>(integer(c, "last_frame", "calibration", 0, 2000000000L));
    t.calibration_still = c.contains("still") && c["still"].is_boolean() && c["still"].get<bool>();
  }
  // The analysed range (where both feet are tracked; the rows of <take>.criteria.csv). Take files
  // written before the field existed count as analysed whole.
  t.analysed_first_frame = 0;
  t.analysed_last_frame = t.frames > 0 ? t.frames - 1 : 0;
  if (d.contains("analysed_frames")) {
    const json& a = member(d, "analysed_frames", "");
    t.analysed_first_frame =
        static_cast<std::size_t>(integer(a, "first", "analysed_frames", 0, 2000000000L));
    t.analysed_last_frame =
        static_cast<std::size_t>(integer(a, "last", "analysed_frames", 0, 2000000000L));
    if (t.analysed_last_frame < t.analysed_first_frame)
      fail("analysed_frames.last", "before first");
  }
  if (d.contains("warnings") && d["warnings"].is_array()) {
    for (const json& w : d["warnings"]) {
      if (w.is_string()) t.warnings.push_back(w.get<std::string>());
    }
  }
  if (d.contains("episode")) {
    const json& e = d["episode"];
    EpisodeInfo& ep = r.episode;
    ep.present = true;
    ep.index = static_cast<int>(integer(e, "index", "episode", 1, 1000000));
    ep.count = static_cast<int>(integer(e, "count", "episode", 1, 1000000));
    if (ep.index > ep.count) fail("episode.index", "above episode.count");
    ep.session = text(e, "session", "episode");
    ep.motion_start_s = number(e, "motion_start_s", "episode", -kMaxTime_s, kMaxTime_s);
    ep.motion_end_s = number(e, "motion_end_s", "episode", -kMaxTime_s, kMaxTime_s);
    if (ep.motion_end_s < ep.motion_start_s) fail("episode.motion_end_s", "before motion_start_s");
    ep.in_range = boolean(e, "in_range", "episode");
    const json& why = member(e, "out_of_range", "episode");
    if (why.is_string()) {
      ep.out_of_range_reason = why.get<std::string>();
    } else if (!why.is_null()) {
      fail("episode.out_of_range", "not a string or null");
    }
    if (!ep.in_range && ep.out_of_range_reason.empty()) {
      fail("episode.out_of_range", "an out-of-range episode must say why");
    }
  }
  return r;
}

}  // namespace

io::Result<TakeRecord> parse_take_json(std::string_view text, const std::string& path) {
  try {
    json d;
    try {
      d = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
      return io::ReadError{path, "", std::string("not valid JSON: ") + e.what()};
    }
    TakeRecord r = read_document(d);
    r.path = path;
    return r;
  } catch (const FieldError& e) {
    return io::ReadError{path, "field " + e.field, e.reason};
  } catch (const std::exception& e) {
    return io::ReadError{path, "", std::string("cannot be read: ") + e.what()};
  }
}

io::Result<TakeRecord> read_take_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return io::ReadError{path, "", "cannot be opened"};
  std::ostringstream buf;
  buf << in.rdbuf();
  if (!in.good() && !in.eof()) return io::ReadError{path, "", "cannot be read"};
  return parse_take_json(buf.str(), path);
}

std::vector<std::string> list_take_files(const std::vector<std::string>& inputs,
                                         std::vector<std::string>& errors) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      for (const auto& entry : fs::directory_iterator(in, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.size() > 10 && name.compare(name.size() - 10, 10, ".take.json") == 0 &&
            !entry.is_directory()) {
          files.push_back(entry.path().lexically_normal().string());
        }
      }
      if (ec) errors.push_back(in + ": cannot list the folder: " + ec.message());
    } else if (fs::exists(in, ec)) {
      files.push_back(fs::path(in).lexically_normal().string());
    } else {
      errors.push_back(in + ": no such file or folder");
    }
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}

}  // namespace holostep::model
