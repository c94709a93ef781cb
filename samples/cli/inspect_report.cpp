#include "samples/cli/inspect_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "analysis/io/readers.h"

namespace holostep::cli {
namespace {

using nlohmann::json;

json string_or_null(const std::string& s) { return s.empty() ? json(nullptr) : json(s); }

double valid_percent(const io::Trajectory& t) {
  if (t.frames() == 0) {
    return 0.0;
  }
  std::size_t n = 0;
  for (std::size_t f = 0; f < t.frames(); ++f) {
    n += t.valid(f) ? 1 : 0;
  }
  // Two decimals keep the report readable; a single missing sample in 100 000 still shows.
  return std::round(10000.0 * static_cast<double>(n) / static_cast<double>(t.frames())) / 100.0;
}

json labels_json(const io::Capture& c, const std::vector<int>& indices) {
  return json(io::marker_labels(c, indices));
}

json back_json(const io::Capture& c, int index) {
  return index < 0 ? json(nullptr) : json(c.markers[index].label);
}

void add_match(json& r, const io::Capture& c, const io::MarkerMatch& m) {
  r["preset"] = m.preset;
  r["marker_prefix"] = m.prefix;
  r["feet"] = {{"left", labels_json(c, m.left_foot)}, {"right", labels_json(c, m.right_foot)}};
  r["feet_back"] = {{"left", back_json(c, m.left_back)}, {"right", back_json(c, m.right_back)}};
  r["pelvis"] = labels_json(c, m.pelvis);
  r["head"] = labels_json(c, m.head);
  json pct = json::object();
  for (const auto* group : {&m.left_foot, &m.right_foot, &m.pelvis, &m.head}) {
    for (int i : *group) {
      pct[c.markers[i].label] = valid_percent(c.markers[i]);
    }
  }
  r["valid_percent"] = pct;
  // Which rule found each segment: a preset, the label tokens, or position.
  r["segment_rules"] = {{"left_foot", m.rules.left_foot},
                        {"right_foot", m.rules.right_foot},
                        {"pelvis", m.rules.pelvis},
                        {"head", m.rules.head}};
  for (const auto& w : m.warnings) {
    r["warnings"].push_back(w);
  }
}

void add_no_match(json& r) {
  r["preset"] = nullptr;
  r["marker_prefix"] = nullptr;
  r["feet"] = {{"left", json::array()}, {"right", json::array()}};
  r["feet_back"] = {{"left", nullptr}, {"right", nullptr}};
  r["pelvis"] = json::array();
  r["head"] = json::array();
  r["valid_percent"] = json::object();
  r["segment_rules"] = nullptr;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Streams the parts: default formatting prints rates such as 120 or 59.94 without trailing zeros.
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::ostringstream s;
  (s << ... << parts);
  return s.str();
}

std::string segment_line(const json& r, const json& labels, const json& back) {
  if (labels.empty()) {
    return "-";
  }
  std::string out;
  for (const auto& l : labels) {
    const std::string label = l.get<std::string>();
    if (!out.empty()) {
      out += ", ";
    }
    out += label;
    if (back.is_string() && back.get<std::string>() == label) {
      out += " (back)";
    }
    if (r["valid_percent"].contains(label)) {
      out += cat(" ", fixed(r["valid_percent"][label].get<double>(), 1), "%");
    }
  }
  return out;
}

}  // namespace

io::Result<MarkerChoice> parse_marker_choice(const std::string& arg) {
  MarkerChoice choice;
  if (arg.empty() || arg == "auto") {
    return choice;
  }
  choice.automatic = false;
  if (arg.size() >= 5 &&
      (arg.substr(arg.size() - 5) == ".json" || arg.substr(arg.size() - 5) == ".JSON")) {
    auto set = io::load_marker_set_json(arg);
    if (!set) {
      return set.error();
    }
    choice.set = std::move(*set);
    return choice;
  }
  if (const io::MarkerSet* preset = io::find_marker_preset(arg)) {
    choice.set = *preset;
    return choice;
  }
  if (arg == "labels" || arg == "position") {  // one rule of the automatic choice alone
    choice.rule = arg;
    return choice;
  }
  return io::ReadError{arg, "",
                       "unknown marker set: expected auto, labels, position, one of " +
                           io::marker_preset_names() + ", or a path ending in .json"};
}

json inspect_report(const io::Capture& c, const MarkerChoice& choice) {
  json r;
  r["file"] = c.source_path;
  r["format"] = c.format;
  r["processor"] = c.format == "c3d" ? string_or_null(c.processor) : json(nullptr);
  r["point_storage"] = string_or_null(c.point_storage);
  r["rate_hz"] = c.rate_hz;
  r["frames"] = c.frames;
  r["first_frame"] = c.first_frame;
  r["duration_s"] = c.duration_s();
  r["up"] = io::to_string(c.up);
  r["units"] = string_or_null(c.source_units);
  json labels = json::array();
  for (const auto& m : c.markers) {
    labels.push_back(m.label);
  }
  r["markers"] = labels;
  r["computed_points"] = c.computed.size();
  r["joints"] = c.skeleton ? json(c.skeleton->joints()) : json(nullptr);
  r["warnings"] = json::array();
  for (const auto& w : c.warnings) {
    r["warnings"].push_back(w);
  }

  const auto match = choice.automatic       ? io::match_marker_set(c)
                     : !choice.rule.empty() ? io::match_marker_set(c, choice.rule)
                                            : io::apply_marker_set(c, choice.set);
  if (match) {
    add_match(r, c, match.value());
  } else {
    add_no_match(r);
    if (choice.automatic) {
      r["warnings"].push_back(match.error().reason);
    } else {
      r["error"] = match.error().message();
    }
  }

  json events = json::array();
  for (const auto& e : c.events) {
    events.push_back({{"label", e.label}, {"context", e.context}, {"time_s", e.time_s}});
  }
  r["events"] = events;
  r["force_plates"] = c.force_plates.size();
  r["analog_channels"] = c.analogs.size();
  r["analog_rate_hz"] = c.analog_rate_hz;
  return r;
}

json inspect_error(const std::string& file, const std::string& message) {
  return {{"file", file}, {"error", message}};
}

json inspect_file(const std::string& path, const MarkerChoice& choice) {
  auto capture = io::read_capture(path);
  if (!capture) {
    return inspect_error(path, capture.error().message());
  }
  return inspect_report(*capture, choice);
}

bool report_failed(const json& report) { return report.contains("error"); }

std::string inspect_text(const json& r) {
  std::ostringstream out;
  const auto field = [&out](const char* name, const std::string& value) {
    char label[20];
    std::snprintf(label, sizeof label, "  %-14s", name);
    out << label << value << "\n";
  };
  const auto str = [](const json& v) { return v.get<std::string>(); };
  out << str(r["file"]) << "\n";

  std::string detail;
  for (const char* key : {"processor", "point_storage", "units"}) {
    if (r[key].is_string()) {
      detail += cat(str(r[key]), ", ");
    }
  }
  field("format", cat(str(r["format"]), " (", detail, str(r["up"]), " up)"));
  field("sampling", cat(r["rate_hz"].get<double>(), " Hz, ", r["frames"].get<std::size_t>(),
                        " frames from frame ", r["first_frame"].get<long>(), ", ",
                        fixed(r["duration_s"].get<double>(), 3), " s"));
  std::string counts = cat(r["markers"].size(), " markers");
  if (r["joints"].is_number()) {
    counts += cat(", ", r["joints"].get<int>(), " joints");
  }
  if (r["computed_points"].get<std::size_t>() > 0) {
    counts += cat(", ", r["computed_points"].get<std::size_t>(), " computed points");
  }
  field("points", counts);

  if (r["preset"].is_string()) {
    const std::string prefix = str(r["marker_prefix"]);
    field("marker set",
          prefix.empty() ? str(r["preset"]) : cat(str(r["preset"]), " (prefix ", prefix, ")"));
    field("left foot", segment_line(r, r["feet"]["left"], r["feet_back"]["left"]));
    field("right foot", segment_line(r, r["feet"]["right"], r["feet_back"]["right"]));
    field("pelvis", segment_line(r, r["pelvis"], nullptr));
    field("head", segment_line(r, r["head"], nullptr));
    const auto& rules = r["segment_rules"];
    for (const auto& [key, name] :
         {std::pair{"left_foot", "left foot"}, std::pair{"right_foot", "right foot"},
          std::pair{"pelvis", "pelvis"}, std::pair{"head", "head"}}) {
      if (rules.is_object() && rules.contains(key)) {
        field("rule", cat(name, ": ", str(rules[key])));
      }
    }
  } else {
    field("marker set", "none");
  }

  const auto& events = r["events"];
  std::string ev_line = events.empty() ? "none" : cat(events.size(), ":");
  for (std::size_t i = 0; i < events.size(); ++i) {
    const auto& ev = events[i];
    const std::string context = str(ev["context"]);
    ev_line += cat(" ", fixed(ev["time_s"].get<double>(), 3), " s ", context,
                   context.empty() ? "" : " ", str(ev["label"]), i + 1 < events.size() ? ";" : "");
  }
  field("events", ev_line);

  std::string plates = cat(r["force_plates"].get<std::size_t>());
  if (r["analog_channels"].get<std::size_t>() > 0) {
    plates += cat(" (", r["analog_channels"].get<std::size_t>(), " analog channels at ",
                  r["analog_rate_hz"].get<double>(), " Hz)");
  }
  field("force plates", plates);
  for (const auto& w : r["warnings"]) {
    field("warning", str(w));
  }
  if (r.contains("error")) {
    field("error", str(r["error"]));
  }
  return out.str();
}

}  // namespace holostep::cli
