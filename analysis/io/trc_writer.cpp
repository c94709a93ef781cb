// OpenSim TRC v4 in millimetres, tab separated, laid out like OpenSim's own files so both OpenSim
// and read_trc accept it. Missing samples are empty fields.
#include <charconv>
#include <filesystem>
#include <ostream>
#include <string>

#include "analysis/io/atomic_file.h"
#include "analysis/io/writers.h"

namespace holostep::io {
namespace {

// Six decimals of a millimetre: 1e-9 m, far below float resolution of the stored metres.
void append_fixed(std::string& line, double value, int decimals) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  line.append(buf, res.ptr);
}

}  // namespace

Result<bool> write_trc(const Capture& capture, const std::string& path) {
  if (!(capture.rate_hz > 0.0)) {
    return ReadError{path, "", "capture rate must be positive for the TRC DataRate"};
  }
  for (const Trajectory& m : capture.markers) {
    if (m.frames() != capture.frames) {
      return ReadError{path, "",
                       "marker '" + m.label + "' has " + std::to_string(m.frames()) +
                           " frames, the capture has " + std::to_string(capture.frames)};
    }
    // A tab or line break in a label would shift every later column.
    if (m.label.empty() || m.label.find_first_of("\t\r\n") != std::string::npos) {
      return ReadError{
          path, "",
          "marker label '" + m.label + "' is empty or holds a tab/line break; TRC cannot store it"};
    }
  }
  const std::size_t n = capture.markers.size();
  return write_atomically(path, [&](std::ostream& out) {
    // Shortest exact text: a BVH's 120.0005 Hz must not become 120.00.
    char buf[64];
    const std::string rate(buf, std::to_chars(buf, buf + sizeof buf, capture.rate_hz).ptr);
    const std::string frames = std::to_string(capture.frames);
    out << "PathFileType\t4\t(X/Y/Z)\t" << std::filesystem::path(path).filename().string() << '\n'
        << "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\t"
           "OrigDataStartFrame\tOrigNumFrames\n"
        << rate << '\t' << rate << '\t' << frames << '\t' << n << "\tmm\t" << rate << '\t'
        << capture.first_frame << '\t' << frames << '\n';
    std::string line = "Frame#\tTime";
    for (const Trajectory& m : capture.markers) {
      line += '\t';
      line += m.label;
      line += "\t\t";
    }
    out << line << '\n';
    line.assign(1, '\t');
    for (std::size_t i = 1; i <= n; ++i) {
      const std::string k = std::to_string(i);
      for (const char* axis : {"\tX", "\tY", "\tZ"}) {
        line += axis;
        line += k;
      }
    }
    out << line << "\n\n";
    for (std::size_t f = 0; f < capture.frames; ++f) {
      line = std::to_string(capture.first_frame + static_cast<long>(f));
      line += '\t';
      append_fixed(line, static_cast<double>(f) / capture.rate_hz, 6);
      for (const Trajectory& m : capture.markers) {
        for (int k = 0; k < 3; ++k) {
          line += '\t';
          if (m.valid(f)) append_fixed(line, static_cast<double>(m.xyz[3 * f + k]) * 1000.0, 6);
        }
      }
      out << line << '\n';
      if (!out) return false;
    }
    return static_cast<bool>(out);
  });
}

}  // namespace holostep::io
