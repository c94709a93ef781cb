#include "analysis/io/c3d_parameters.h"

#include <algorithm>
#include <array>
#include <cstdlib>

#include "analysis/io/ascii_case.h"
#include "analysis/io/c3d_byte_order.h"
#include "analysis/io/c3d_header.h"

namespace holostep::io::c3d {
namespace {

std::string trim_right(const char* s, std::size_t n) {
  while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\0')) --n;
  return std::string(s, n);
}

std::string at(std::size_t byte) { return "byte " + std::to_string(byte); }

}  // namespace

const Parameter* Parameters::find(std::string_view group, std::string_view name) const {
  for (const auto& p : all) {
    if (ascii_iequal(p.group, group) && ascii_iequal(p.name, name)) return &p;
  }
  return nullptr;
}

bool Parameters::has_group(std::string_view group) const {
  return std::any_of(groups.begin(), groups.end(),
                     [&](const std::string& g) { return ascii_iequal(g, group); });
}

std::vector<double> Parameters::numbers(std::string_view group, std::string_view name,
                                        bool unsigned_ints) const {
  std::vector<double> out;
  const Parameter* p = find(group, name);
  if (p == nullptr || p->type == ParamType::kChar) return out;
  const std::size_t n = p->elements();
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    switch (p->type) {
      case ParamType::kByte:
        out.push_back(unsigned_ints ? p->data[i] : static_cast<std::int8_t>(p->data[i]));
        break;
      case ParamType::kInt16: {
        const std::uint16_t u = read_u16(p->data + 2 * i, processor);
        out.push_back(unsigned_ints ? u : static_cast<std::int16_t>(u));
        break;
      }
      case ParamType::kFloat:
        out.push_back(read_f32(p->data + 4 * i, processor));
        break;
      case ParamType::kChar:
        break;
    }
  }
  return out;
}

std::optional<double> Parameters::number(std::string_view group, std::string_view name,
                                         bool unsigned_ints) const {
  const auto v = numbers(group, name, unsigned_ints);
  if (v.empty()) return std::nullopt;
  return v.front();
}

std::vector<std::string> Parameters::strings(std::string_view group, std::string_view name) const {
  std::vector<std::string> out;
  const Parameter* p = find(group, name);
  if (p == nullptr || p->type != ParamType::kChar) return out;
  const char* s = reinterpret_cast<const char*>(p->data);
  if (p->dims.size() <= 1) {
    out.push_back(trim_right(s, p->bytes));
    return out;
  }
  const std::size_t len = static_cast<std::size_t>(p->dims[0]);
  if (len == 0) return out;
  for (std::size_t i = 0; i + len <= p->bytes; i += len) out.push_back(trim_right(s + i, len));
  return out;
}

std::vector<std::string> Parameters::string_series(std::string_view group,
                                                   std::string_view name) const {
  std::vector<std::string> out = strings(group, name);
  for (int k = 2;; ++k) {
    const std::string next = std::string(name) + std::to_string(k);
    if (find(group, next) == nullptr) break;
    auto more = strings(group, next);
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

Result<Parameters> parse_c3d_parameters(const std::uint8_t* file, std::size_t size,
                                        std::size_t offset, C3dProcessor processor,
                                        const std::string& path,
                                        std::vector<std::string>& warnings) {
  Parameters params;
  params.processor = processor;
  // Parameters may come before the record of their group.
  std::array<std::string, 129> group_names;  // int8 ids reach -128
  struct Pending {
    int group_id;
    Parameter p;
  };
  std::vector<Pending> pending;

  const std::size_t stated_end = offset + file[offset + 2] * kBlockBytes;
  std::size_t pos = offset + 4;
  while (true) {
    if (pos + 2 > size) {
      return ReadError{path, at(pos),
                       "truncated parameter section: file ends before the next parameter record"};
    }
    // Signed bytes by the C3D spec (a negative length marks a locked record).
    const int name_len =
        std::abs(static_cast<std::int8_t>(file[pos]));       // NOLINT(bugprone-signed-char-misuse)
    const int id = static_cast<std::int8_t>(file[pos + 1]);  // NOLINT(bugprone-signed-char-misuse)
    if (name_len == 0) break;                                // terminator
    const std::size_t offset_pos = pos + 2 + static_cast<std::size_t>(name_len);
    if (offset_pos + 2 > size) {
      return ReadError{path, at(pos),
                       "truncated parameter section: record name runs past end of file"};
    }
    const std::string name = ascii_upper(trim_right(reinterpret_cast<const char*>(file + pos + 2),
                                                    static_cast<std::size_t>(name_len)));
    const int next = read_i16(file + offset_pos, processor);

    if (id < 0) {
      group_names[static_cast<std::size_t>(-id)] = name;
    } else if (id > 0) {
      std::size_t p = offset_pos + 2;
      if (p + 2 > size) {
        return ReadError{
            path, at(p),
            "truncated parameter section: parameter " + name + " has no type and dimension bytes"};
      }
      const int type = static_cast<std::int8_t>(file[p]);  // NOLINT(bugprone-signed-char-misuse)
      if (type != -1 && type != 1 && type != 2 && type != 4) {
        return ReadError{path, at(p),
                         "parameter " + name + " has unknown element type " + std::to_string(type) +
                             " (expected -1, 1, 2 or 4)"};
      }
      const int ndims = file[p + 1];
      if (ndims > 7) {
        return ReadError{
            path, at(p + 1),
            "parameter " + name + " has " + std::to_string(ndims) + " dimensions (at most 7)"};
      }
      p += 2;
      if (p + static_cast<std::size_t>(ndims) > size) {
        return ReadError{
            path, at(p),
            "truncated parameter section: dimensions of " + name + " run past end of file"};
      }
      Parameter param;
      param.name = name;
      param.type = static_cast<ParamType>(type);
      std::uint64_t count = 1;
      for (int d = 0; d < ndims; ++d) {
        param.dims.push_back(file[p + static_cast<std::size_t>(d)]);
        count *= file[p + static_cast<std::size_t>(d)];
      }
      p += static_cast<std::size_t>(ndims);
      const std::uint64_t bytes = count * static_cast<std::uint64_t>(std::abs(type));
      if (bytes > size - p) {
        return ReadError{path, at(p),
                         "truncated parameter section: data of " + name + " (" +
                             std::to_string(bytes) + " bytes) runs past end of file"};
      }
      param.data = file + p;
      param.bytes = static_cast<std::size_t>(bytes);
      param.offset = p;
      pending.push_back({id, std::move(param)});
    } else {
      return ReadError{path, at(pos + 1), "parameter record '" + name + "' has group id 0"};
    }

    if (next == 0) break;  // last record
    const std::int64_t next_pos = static_cast<std::int64_t>(offset_pos) + next;
    if (next < 0 || next_pos > static_cast<std::int64_t>(size)) {
      return ReadError{path, at(offset_pos),
                       "record offset out of range: record '" + name + "' points to byte " +
                           std::to_string(next_pos) + " (file has " + std::to_string(size) +
                           " bytes)"};
    }
    pos = static_cast<std::size_t>(next_pos);
  }
  if (pos > stated_end) {
    warnings.push_back("parameter section says " + std::to_string(file[offset + 2]) +
                       " blocks but its records run to byte " + std::to_string(pos) +
                       "; read to the terminator");
  }

  for (std::size_t g = 1; g < group_names.size(); ++g) {
    if (!group_names[g].empty()) params.groups.push_back(group_names[g]);
  }
  params.all.reserve(pending.size());
  for (auto& [gid, p] : pending) {
    p.group = group_names[static_cast<std::size_t>(gid)];
    if (p.group.empty()) {
      warnings.push_back("parameter " + p.name + " belongs to undeclared group " +
                         std::to_string(gid));
    }
    params.all.push_back(std::move(p));
  }
  return params;
}

}  // namespace holostep::io::c3d
