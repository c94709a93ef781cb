// Marker table as CSV: frame,time_s then LABEL_x,LABEL_y,LABEL_z per marker. Values are the
// shortest text that reads back to the same float, so a CSV round trip is exact.
#include <charconv>
#include <ostream>
#include <string>

#include "analysis/io/atomic_file.h"
#include "analysis/io/writers.h"

namespace holostep::io {
namespace {

// RFC 4180: quote a header cell only when it holds a separator, quote or line break.
std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

template <typename T>
void append_shortest(std::string& line, T value) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  line.append(buf, res.ptr);
}

}  // namespace

Result<bool> write_csv(const Capture& capture, const std::string& path) {
  for (const Trajectory& m : capture.markers) {
    if (m.frames() != capture.frames) {
      return ReadError{path, "",
                       "marker '" + m.label + "' has " + std::to_string(m.frames()) +
                           " frames, the capture has " + std::to_string(capture.frames)};
    }
  }
  if (capture.frames > 0 && !(capture.rate_hz > 0.0)) {
    return ReadError{path, "", "capture rate must be positive to write time_s"};
  }
  return write_atomically(path, [&](std::ostream& out) {
    std::string line = "frame,time_s";
    for (const Trajectory& m : capture.markers) {
      for (const char* axis : {"_x", "_y", "_z"}) {
        line += ',';
        line += csv_cell(m.label + axis);
      }
    }
    out << line << '\n';
    for (std::size_t f = 0; f < capture.frames; ++f) {
      line.clear();
      append_shortest(line, capture.first_frame + static_cast<long>(f));
      line += ',';
      append_shortest(line, static_cast<double>(f) / capture.rate_hz);
      for (const Trajectory& m : capture.markers) {
        for (int k = 0; k < 3; ++k) {
          line += ',';
          if (m.valid(f)) append_shortest(line, m.xyz[3 * f + k]);
        }
      }
      out << line << '\n';
      if (!out) return false;
    }
    return static_cast<bool>(out);
  });
}

}  // namespace holostep::io
