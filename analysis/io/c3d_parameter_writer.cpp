#include "analysis/io/c3d_parameter_writer.h"

#include <algorithm>

#include "analysis/io/c3d_byte_order.h"
#include "analysis/io/c3d_header.h"

namespace holostep::io::c3d {

int ParameterWriter::group_id(const std::string& group) {
  auto it = std::find(groups_.begin(), groups_.end(), group);
  if (it != groups_.end()) return static_cast<int>(it - groups_.begin()) + 1;
  groups_.push_back(group);
  return static_cast<int>(groups_.size());
}

void ParameterWriter::add(const std::string& group, const std::string& name, std::int8_t type,
                          std::vector<int> dims, std::vector<std::uint8_t> data) {
  records_.push_back({group_id(group), name, type, std::move(dims), std::move(data)});
}

void ParameterWriter::add_int16(const std::string& group, const std::string& name,
                                std::vector<int> values, std::vector<int> dims) {
  std::vector<std::uint8_t> data(2 * values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    write_u16(data.data() + 2 * i, static_cast<std::uint16_t>(values[i]), processor_);
  }
  add(group, name, 2, std::move(dims), std::move(data));
}

void ParameterWriter::add_float(const std::string& group, const std::string& name,
                                std::vector<float> values, std::vector<int> dims) {
  std::vector<std::uint8_t> data(4 * values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    write_f32(data.data() + 4 * i, values[i], processor_);
  }
  add(group, name, 4, std::move(dims), std::move(data));
}

void ParameterWriter::add_string(const std::string& group, const std::string& name,
                                 const std::string& value) {
  add(group, name, -1, {static_cast<int>(value.size())},
      std::vector<std::uint8_t>(value.begin(), value.end()));
}

void ParameterWriter::add_strings(const std::string& group, const std::string& name,
                                  const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  std::vector<std::uint8_t> data(width * values.size(), ' ');
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::copy(values[i].begin(), values[i].end(), data.begin() + static_cast<long>(i * width));
  }
  add(group, name, -1, {static_cast<int>(width), static_cast<int>(values.size())}, std::move(data));
}

std::vector<std::uint8_t> ParameterWriter::encode() const {
  std::vector<std::uint8_t> out(4, 0);
  auto put16 = [&](int v) {
    std::uint8_t b[2];
    write_u16(b, static_cast<std::uint16_t>(v), processor_);
    out.insert(out.end(), b, b + 2);
  };
  // Records: name length, id (negative for groups), name, next offset (counted from the offset
  // word itself), then the body; descriptions are left empty.
  std::size_t total = groups_.size() + records_.size();
  std::size_t written = 0;
  auto next_offset = [&](std::size_t body_bytes) {
    ++written;
    return written == total ? 0 : static_cast<int>(2 + body_bytes);
  };
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    out.push_back(static_cast<std::uint8_t>(groups_[g].size()));
    out.push_back(static_cast<std::uint8_t>(-static_cast<int>(g + 1)));
    out.insert(out.end(), groups_[g].begin(), groups_[g].end());
    put16(next_offset(1));
    out.push_back(0);  // description length
  }
  for (const auto& r : records_) {
    out.push_back(static_cast<std::uint8_t>(r.name.size()));
    out.push_back(static_cast<std::uint8_t>(r.group_id));
    out.insert(out.end(), r.name.begin(), r.name.end());
    put16(next_offset(2 + r.dims.size() + r.data.size() + 1));
    out.push_back(static_cast<std::uint8_t>(r.type));
    out.push_back(static_cast<std::uint8_t>(r.dims.size()));
    for (int d : r.dims) out.push_back(static_cast<std::uint8_t>(d));
    out.insert(out.end(), r.data.begin(), r.data.end());
    out.push_back(0);  // description length
  }
  const std::size_t blocks = (out.size() + 1 + kBlockBytes - 1) / kBlockBytes;  // +1: terminator
  if (blocks > 255) return {};
  out.resize(blocks * kBlockBytes, 0);
  out[0] = 1;
  out[1] = kMagic;
  out[2] = static_cast<std::uint8_t>(blocks);
  out[3] = static_cast<std::uint8_t>(processor_ == C3dProcessor::kIntel ? kProcessorIntel
                                     : processor_ == C3dProcessor::kDec ? kProcessorDec
                                                                        : kProcessorMips);
  return out;
}

}  // namespace holostep::io::c3d
