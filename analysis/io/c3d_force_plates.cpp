#include "analysis/io/c3d_force_plates.h"

#include <algorithm>
#include <cmath>

namespace holostep::io::c3d {

std::vector<ForcePlate> read_c3d_force_plates(const Parameters& params, std::size_t analog_count,
                                              float metres_per_unit,
                                              std::vector<std::string>& warnings) {
  std::vector<ForcePlate> plates;
  const auto used = params.number("FORCE_PLATFORM", "USED");
  if (!used || !(*used > 0) || *used > 1000) return plates;
  const auto n = static_cast<std::size_t>(*used);
  const auto types = params.numbers("FORCE_PLATFORM", "TYPE");
  const auto channel = params.numbers("FORCE_PLATFORM", "CHANNEL");
  const Parameter* channel_param = params.find("FORCE_PLATFORM", "CHANNEL");
  const std::size_t per_plate = channel_param && !channel_param->dims.empty()
                                    ? static_cast<std::size_t>(channel_param->dims[0])
                                    : 0;
  const auto corners = params.numbers("FORCE_PLATFORM", "CORNERS");
  const auto origin = params.numbers("FORCE_PLATFORM", "ORIGIN");
  for (std::size_t p = 0; p < n; ++p) {
    ForcePlate plate;
    plate.type = p < types.size() ? static_cast<int>(types[p]) : 0;
    for (std::size_t k = 0; k < per_plate && (p + 1) * per_plate <= channel.size(); ++k) {
      const double c = channel[p * per_plate + k];
      if (c >= 1 && c <= static_cast<double>(analog_count)) {
        plate.channels.push_back(static_cast<int>(c) - 1);
      } else {
        warnings.push_back("FORCE_PLATFORM " + std::to_string(p + 1) + " channel " +
                           std::to_string(static_cast<long>(c)) + " is not one of the " +
                           std::to_string(analog_count) + " analog channels");
        plate.channels.push_back(-1);
      }
    }
    if ((plate.type == 1 || plate.type == 2 || plate.type == 4) && plate.channels.size() >= 3) {
      plate.vertical_channel = plate.channels[2];
    }
    if (plate.type == 3 && plate.channels.size() >= 8 &&
        std::all_of(plate.channels.begin() + 4, plate.channels.begin() + 8,
                    [](int c) { return c >= 0; })) {
      plate.vertical_sum_channels.assign(plate.channels.begin() + 4, plate.channels.begin() + 8);
    }
    if ((p + 1) * 12 <= corners.size()) {
      for (std::size_t k = 0; k < 12; ++k) {
        plate.corners.push_back(static_cast<float>(corners[p * 12 + k]) * metres_per_unit);
      }
    }
    if ((p + 1) * 3 <= origin.size()) {
      for (std::size_t k = 0; k < 3; ++k)
        plate.origin.push_back(static_cast<float>(origin[p * 3 + k]));
    }
    plates.push_back(std::move(plate));
  }
  return plates;
}

}  // namespace holostep::io::c3d
