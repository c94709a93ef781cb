#include "analysis/io/c3d_parameters.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <optional>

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

struct Pending {
  int group_id;
  Parameter p;
};

// Where records may lie. Inside the declared blocks (and before the data) a damaged record is an
// error, as the spec promises a well-formed section there. Beyond them writers differ: some put
// valid records after the declared blocks (Peak's sample15_FP1, Vicon's parameterOverflow), some
// end the section with a record pointing into the point data (c3d.org's SGI samples, sample18).
// There records are read while they are valid, and the first invalid one ends the section.
struct SectionBounds {
  std::size_t declared_end = 0;  // after the blocks the section header declares
  std::size_t data_start = 0;    // header word 9 when it lies after the parameter block, else 0
  std::size_t trusted_end = 0;   // min of the two (declared_end when data_start is 0)
};

SectionBounds section_bounds(const std::uint8_t* file, std::size_t offset,
                             std::size_t data_offset) {
  SectionBounds b;
  b.declared_end = offset + file[offset + 2] * kBlockBytes;
  b.data_start = data_offset > offset ? data_offset : 0;
  b.trusted_end = b.data_start > 0 ? std::min(b.declared_end, b.data_start) : b.declared_end;
  return b;
}

std::string where_beyond(const SectionBounds& b, std::size_t pos) {
  if (b.data_start > 0 && pos >= b.data_start) {
    return "in the data section (from byte " + std::to_string(b.data_start) + ")";
  }
  return "beyond the declared section (to byte " + std::to_string(b.declared_end) + ")";
}

struct Record {
  int group_id = 0;  // < 0: a group record
  std::string name;
  std::optional<Parameter> parameter;
  int next = 0;                // the record's next-record offset, from offset_pos
  std::size_t offset_pos = 0;  // byte of that offset word
};

bool printable(const std::uint8_t* s, std::size_t n) {
  return std::all_of(s, s + n, [](std::uint8_t c) { return c >= 0x20 && c < 0x7F; });
}

// One record at `pos` (its first byte is not 0). `strict_name` also refuses names with bytes that
// no writer puts in a name (records beyond the declared section, where data may sit).
Result<Record> decode_record(const std::uint8_t* file, std::size_t size, std::size_t pos,
                             C3dProcessor processor, bool strict_name, const std::string& path) {
  // Signed bytes by the C3D spec (a negative length marks a locked record).
  const int name_len =
      std::abs(static_cast<std::int8_t>(file[pos]));       // NOLINT(bugprone-signed-char-misuse)
  const int id = static_cast<std::int8_t>(file[pos + 1]);  // NOLINT(bugprone-signed-char-misuse)
  Record r;
  r.group_id = id;
  r.offset_pos = pos + 2 + static_cast<std::size_t>(name_len);
  if (r.offset_pos + 2 > size) {
    return ReadError{path, at(pos),
                     "truncated parameter section: record name runs past end of file"};
  }
  if (strict_name && !printable(file + pos + 2, static_cast<std::size_t>(name_len))) {
    return ReadError{path, at(pos + 2), "its name holds non-printable bytes"};
  }
  r.name = ascii_upper(trim_right(reinterpret_cast<const char*>(file + pos + 2),
                                  static_cast<std::size_t>(name_len)));
  r.next = read_i16(file + r.offset_pos, processor);
  if (id == 0) {
    return ReadError{path, at(pos + 1), "parameter record '" + r.name + "' has group id 0"};
  }
  if (id < 0) return r;
  std::size_t p = r.offset_pos + 2;
  if (p + 2 > size) {
    return ReadError{
        path, at(p),
        "truncated parameter section: parameter " + r.name + " has no type and dimension bytes"};
  }
  const int type = static_cast<std::int8_t>(file[p]);  // NOLINT(bugprone-signed-char-misuse)
  if (type != -1 && type != 1 && type != 2 && type != 4) {
    return ReadError{path, at(p),
                     "parameter " + r.name + " has unknown element type " + std::to_string(type) +
                         " (expected -1, 1, 2 or 4)"};
  }
  const int ndims = file[p + 1];
  if (ndims > 7) {
    return ReadError{
        path, at(p + 1),
        "parameter " + r.name + " has " + std::to_string(ndims) + " dimensions (at most 7)"};
  }
  p += 2;
  if (p + static_cast<std::size_t>(ndims) > size) {
    return ReadError{
        path, at(p),
        "truncated parameter section: dimensions of " + r.name + " run past end of file"};
  }
  Parameter param;
  param.name = r.name;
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
                     "truncated parameter section: data of " + r.name + " (" +
                         std::to_string(bytes) + " bytes) runs past end of file"};
  }
  param.data = file + p;
  param.bytes = static_cast<std::size_t>(bytes);
  param.offset = p;
  r.parameter = std::move(param);
  return r;
}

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
                                        std::size_t data_offset, const std::string& path,
                                        std::vector<std::string>& warnings) {
  Parameters params;
  params.processor = processor;
  // Parameters may come before the record of their group.
  std::array<std::string, 129> group_names;  // int8 ids reach -128
  std::vector<Pending> pending;

  const SectionBounds bounds = section_bounds(file, offset, data_offset);
  std::size_t pos = offset + 4;
  std::size_t records = 0;
  bool ended_early = false;
  const auto end_here = [&](const std::string& why) {
    ended_early = true;
    warnings.push_back("parameter section ends at byte " + std::to_string(pos) + " after " +
                       std::to_string(records) + " records: " + why);
  };
  while (true) {
    const bool beyond = pos >= bounds.trusted_end;
    if (bounds.data_start > 0 && pos >= bounds.data_start &&
        bounds.data_start >= bounds.declared_end) {
      end_here("the next record would lie in the data section (from byte " +
               std::to_string(bounds.data_start) + ", header word 9)");
      break;
    }
    if (pos + 2 > size) {
      if (beyond) {
        end_here("the next record would start at the end of the file");
        break;
      }
      return ReadError{path, at(pos),
                       "truncated parameter section: file ends before the next parameter record"};
    }
    if (file[pos] == 0) break;  // terminator: a record name of length 0
    auto record = decode_record(file, size, pos, processor, beyond, path);
    if (!record.ok()) {
      if (!beyond) return record.error();
      end_here("the record there is not valid (" + record.error().reason + "), " +
               where_beyond(bounds, pos));
      break;
    }
    ++records;
    if (record->parameter) {
      pending.push_back({record->group_id, std::move(*record->parameter)});
    } else {
      group_names[static_cast<std::size_t>(-record->group_id)] = record->name;
    }
    if (record->next == 0) break;  // last record
    const std::int64_t next_pos = static_cast<std::int64_t>(record->offset_pos) + record->next;
    if (record->next < 0 || next_pos > static_cast<std::int64_t>(size)) {
      const std::string reason = "record offset out of range: record '" + record->name +
                                 "' points to byte " + std::to_string(next_pos) + " (file has " +
                                 std::to_string(size) + " bytes)";
      if (!beyond) return ReadError{path, at(record->offset_pos), reason};
      end_here(reason + ", " + where_beyond(bounds, pos));
      break;
    }
    pos = static_cast<std::size_t>(next_pos);
  }
  if (pos > bounds.declared_end && !ended_early) {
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
