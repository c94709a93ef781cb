// read_c3d: header → parameters → layout → points, analog, events, plates, decoded straight from
// a read-only mapping of the file.
#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <string_view>
#include <utility>

#include "analysis/io/ascii_case.h"
#include "analysis/io/c3d_analog.h"
#include "analysis/io/c3d_byte_order.h"
#include "analysis/io/c3d_events.h"
#include "analysis/io/c3d_force_plates.h"
#include "analysis/io/c3d_header.h"
#include "analysis/io/c3d_layout.h"
#include "analysis/io/c3d_parameters.h"
#include "analysis/io/c3d_points.h"
#include "analysis/io/mapped_file.h"
#include "analysis/io/readers.h"
#include "analysis/io/up_axis.h"

namespace holostep::io {
namespace {

// Metres per POINT:UNITS unit; unknown units are read as mm with a warning. A unit name cut short
// (Peak writes "mete" for meters into a 4-character parameter) is the unit it begins.
float metres_per_unit(const std::string& units, std::vector<std::string>& warnings) {
  const std::string u = ascii_lower(units);
  if (u == "mm" || u.empty()) return 0.001f;
  if (u == "cm") return 0.01f;
  if (u == "dm") return 0.1f;
  if (u == "m") return 1.0f;
  static const std::pair<const char*, float> kNames[] = {
      {"millimeters", 0.001f}, {"millimetres", 0.001f}, {"centimeters", 0.01f},
      {"centimetres", 0.01f},  {"decimeters", 0.1f},    {"decimetres", 0.1f},
      {"meters", 1.0f},        {"metres", 1.0f}};
  constexpr std::size_t kMinPrefix = 3;  // "met", "mil", "cen": no two unit names share one
  for (const auto& [name, factor] : kNames) {
    if (u.size() >= kMinPrefix && std::string_view(name).starts_with(u)) {
      if (u != name) {
        warnings.push_back("POINT:UNITS '" + units + "' read as " + name +
                           " (a unit name cut short)");
      }
      return factor;
    }
  }
  warnings.push_back("unknown POINT:UNITS '" + units + "'; read as mm");
  return 0.001f;
}

// POINT:Y_SCREEN, the axis shown upwards; nullopt when the file has none.
std::optional<UpAxis> declared_up_axis(const c3d::Parameters& params) {
  const auto y_screen = params.strings("POINT", "Y_SCREEN");
  if (y_screen.empty()) return std::nullopt;
  const std::string s = ascii_lower(y_screen.front());
  if (s.find('x') != std::string::npos) return UpAxis::kX;
  if (s.find('y') != std::string::npos) return UpAxis::kY;
  return UpAxis::kZ;
}

// Without POINT:Y_SCREEN (BTS, Codamotion, Peak, Phasespace writers) the up axis is Z by
// convention, but BTS labs record Y up: up_axis.h decides from the markers' spread over up to
// kUpSampleFrames frames. Every marker takes part, whatever `keep` reads, so an analysis read and
// a full read agree.
UpAxis up_from_marker_spread(const std::uint8_t* file, const c3d::DataLayout& L, C3dProcessor proc,
                             const std::vector<const std::string*>& kinds, float metres_per_unit,
                             const std::string& path, std::vector<std::string>& warnings) {
  std::vector<Trajectory> points;
  std::vector<c3d::PointTarget> targets(L.points);
  points.reserve(L.points);
  for (std::size_t j = 0; j < L.points; ++j) {
    if (kinds[j] != nullptr) continue;  // model outputs are not positions
    points.emplace_back();
    points.back().xyz.resize(3);
    points.back().residual.resize(1);
    targets[j] = {&points.back(), metres_per_unit};
  }
  AxisExtents extents;
  if (points.size() < 2 || L.frames == 0) return UpAxis::kZ;
  const std::size_t step = std::max<std::size_t>(1, L.frames / kUpSampleFrames);
  std::vector<std::array<float, 3>> frame(points.size());
  for (std::size_t f = 0; f < L.frames; f += step) {
    c3d::DataLayout one = L;
    one.data_offset = L.data_offset + f * L.frame_bytes;
    one.frames = 1;
    std::size_t at_origin = 0;
    if (!c3d::decode_c3d_points(file, one, proc, targets, 0, 1, path, &at_origin)) continue;
    for (std::size_t i = 0; i < points.size(); ++i) {
      frame[i] = {points[i].xyz[0], points[i].xyz[1], points[i].xyz[2]};
    }
    add_frame_extents(frame, extents);
  }
  return choose_up_axis(std::move(extents), UpAxis::kZ, "no POINT:Y_SCREEN", warnings);
}

// Kind of each label listed in POINT:ANGLES, FORCES, ...: those points are model outputs, not
// positions. A prefixed label (`Matt:LHipAngles`) also matches its unprefixed entry.
std::map<std::string, std::string> computed_kinds(const c3d::Parameters& params) {
  static const std::pair<const char*, const char*> kLists[] = {
      {"ANGLES", "angle"}, {"FORCES", "force"},   {"MOMENTS", "moment"},
      {"POWERS", "power"}, {"SCALARS", "scalar"}, {"REACTIONS", "reaction"}};
  std::map<std::string, std::string> kinds;
  for (const auto& [param, kind] : kLists) {
    for (const auto& label : params.string_series("POINT", param)) {
      if (!label.empty()) kinds.emplace(label, kind);
    }
  }
  return kinds;
}

const std::string* find_kind(const std::map<std::string, std::string>& kinds,
                             const std::string& label) {
  auto it = kinds.find(label);
  if (it == kinds.end()) {
    const auto colon = label.rfind(':');
    if (colon != std::string::npos) it = kinds.find(label.substr(colon + 1));
  }
  return it == kinds.end() ? nullptr : &it->second;
}

// Files written after a block of zeros (seen in the wild) still read: skip whole leading zero
// bytes when the header follows them.
std::size_t leading_padding(const std::uint8_t* p, std::size_t size) {
  if (size < 2 || p[0] != 0) return 0;
  std::size_t z = 0;
  while (z < size && z < 64 * c3d::kBlockBytes && p[z] == 0) ++z;
  return (z + 1 < size && p[z + 1] == c3d::kMagic) ? z : 0;
}

}  // namespace

Result<Capture> read_c3d(const std::string& path, const C3dReadOptions& options) {
  auto mapped = MappedFile::open(path);
  if (!mapped) return mapped.error();
  const std::size_t pad = leading_padding(mapped->data(), mapped->size());
  const std::uint8_t* file = mapped->data() + pad;
  const std::size_t size = mapped->size() - pad;

  Capture cap;
  cap.source_path = path;
  cap.format = "c3d";
  if (pad > 0)
    cap.warnings.push_back(std::to_string(pad) + " zero bytes before the header skipped");

  auto pre = c3d::read_c3d_preamble(file, size, path);
  if (!pre) return pre.error();
  const C3dProcessor proc = pre->processor;
  const c3d::Header header = c3d::decode_c3d_header(file, proc);
  const std::size_t header_data_offset =
      header.data_start > 0 ? (static_cast<std::size_t>(header.data_start) - 1) * c3d::kBlockBytes
                            : 0;
  auto params = c3d::parse_c3d_parameters(file, size, pre->parameter_offset, proc,
                                          header_data_offset, path, cap.warnings);
  if (!params) return params.error();
  auto layout = c3d::resolve_c3d_layout(header, *params, size, path, cap.warnings);
  if (!layout) return layout.error();
  const c3d::DataLayout& L = *layout;

  cap.processor = c3d::processor_name(proc);
  cap.point_storage = L.is_float ? "float" : "integer";
  cap.rate_hz = L.rate;
  cap.frames = L.frames;
  cap.first_frame = L.first_frame;
  const std::optional<UpAxis> declared_up = declared_up_axis(*params);
  const auto units = params->strings("POINT", "UNITS");
  cap.source_units = units.empty() ? "mm" : units.front();
  if (units.empty() && L.points > 0) cap.warnings.push_back("no POINT:UNITS; read as mm");
  const float unit = metres_per_unit(cap.source_units, cap.warnings);

  // Labels and kinds, then one destination per point in file order.
  auto labels = params->string_series("POINT", "LABELS");
  if (labels.size() < L.points) {
    cap.warnings.push_back("POINT:LABELS has " + std::to_string(labels.size()) + " of " +
                           std::to_string(L.points) + " labels; the rest are named *<n>");
  }
  const auto kinds = computed_kinds(*params);
  std::vector<const std::string*> point_kind(L.points);
  std::vector<char> keep(L.points, 1);
  std::size_t n_computed = 0;
  std::size_t n_markers = 0;
  for (std::size_t j = labels.size(); j < L.points; ++j) {
    labels.push_back("*" + std::to_string(j + 1));
  }
  labels.resize(L.points);
  if (options.keep_point) keep = options.keep_point.select(labels);
  for (std::size_t j = 0; j < L.points; ++j) {
    point_kind[j] = find_kind(kinds, labels[j]);
    if (!keep[j]) continue;
    if (point_kind[j] != nullptr) {
      ++n_computed;
    } else {
      ++n_markers;
    }
  }
  cap.markers.resize(n_markers);
  cap.computed.resize(n_computed);
  std::vector<c3d::PointTarget> targets;
  targets.reserve(L.points);
  for (std::size_t j = 0, m = 0, c = 0; j < L.points; ++j) {
    if (!keep[j]) {
      targets.push_back({nullptr, 0.0f});
      continue;
    }
    Trajectory* t = point_kind[j] ? &cap.computed[c++] : &cap.markers[m++];
    t->label = labels[j];
    if (point_kind[j]) t->kind = *point_kind[j];
    targets.push_back({t, point_kind[j] ? 1.0f : unit});
  }
  cap.up = declared_up ? *declared_up
                       : up_from_marker_spread(file, L, proc, point_kind, unit, path, cap.warnings);
  c3d::size_c3d_points(L, targets);
  c3d::AnalogScaling scaling;
  if (options.read_analog) {
    cap.analog_rate_hz = L.analog_channels > 0 ? L.analog_rate : 0.0;
    cap.analogs = c3d::prepare_c3d_analog(L, *params, scaling, cap.warnings);
  }
  // Decode in stretches of ~8 MB and let go of each stretch's mapped pages once it is decoded.
  const std::size_t chunk =
      std::max<std::size_t>(1, (std::size_t{8} << 20) / std::max<std::size_t>(L.frame_bytes, 1));
  std::size_t at_origin = 0;
  for (std::size_t f0 = 0; f0 < L.frames; f0 += chunk) {
    const std::size_t n = std::min(chunk, L.frames - f0);
    auto points = c3d::decode_c3d_points(file, L, proc, targets, f0, n, path, &at_origin);
    if (!points) return points.error();
    if (options.read_analog) c3d::decode_c3d_analog(file, L, proc, scaling, f0, n, cap.analogs);
    mapped->release(pad + L.data_offset + f0 * L.frame_bytes, n * L.frame_bytes);
  }

  if (at_origin > 0) {
    cap.warnings.push_back(std::to_string(at_origin) +
                           " valid samples lie exactly at (0, 0, 0); kept as valid (some systems "
                           "write lost markers so)");
  }

  cap.events = c3d::read_c3d_events(*params, header, L, cap.warnings);
  if (options.read_analog) {
    cap.force_plates = c3d::read_c3d_force_plates(*params, cap.analogs.size(), unit, cap.warnings);
  }
  return cap;
}

}  // namespace holostep::io
