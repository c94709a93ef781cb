// The C3D parameter section: groups of typed, multi-dimensional parameters. Parsing keeps views
// into the mapped file (no copies); typed lookups decode on demand in the file's byte order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/io/writers.h"

namespace holostep::io::c3d {

enum class ParamType : std::int8_t { kChar = -1, kByte = 1, kInt16 = 2, kFloat = 4 };

struct Parameter {
  std::string group;  // upper case
  std::string name;   // upper case
  ParamType type = ParamType::kChar;
  std::vector<int> dims;  // Fortran order: dims[0] varies fastest
  const std::uint8_t* data = nullptr;
  std::size_t bytes = 0;   // element size * product(dims)
  std::size_t offset = 0;  // file offset of the data (for error messages)
  std::size_t elements() const {
    return bytes / (type == ParamType::kChar ? 1 : static_cast<std::size_t>(type));
  }
};

struct Parameters {
  C3dProcessor processor = C3dProcessor::kIntel;
  std::vector<Parameter> all;
  std::vector<std::string> groups;  // group names found in the section, upper case

  // Case-insensitive lookup; nullptr when absent.
  const Parameter* find(std::string_view group, std::string_view name) const;
  bool has_group(std::string_view group) const;

  // Every element as a number; integers as signed int16, or as uint16 when `unsigned_ints`.
  // Empty when absent or a char parameter.
  std::vector<double> numbers(std::string_view group, std::string_view name,
                              bool unsigned_ints = false) const;
  // The first element, or nullopt when absent or empty.
  std::optional<double> number(std::string_view group, std::string_view name,
                               bool unsigned_ints = false) const;
  // A char array split along dims[0] (trailing blanks and NULs trimmed); a 1-D char parameter
  // gives one string.
  std::vector<std::string> strings(std::string_view group, std::string_view name) const;
  // NAME, NAME2, NAME3, ... concatenated: how C3D stores more than 255 labels.
  std::vector<std::string> string_series(std::string_view group, std::string_view name) const;
};

// Parses the section at `offset` up to its terminator (name length 0 or next-record offset 0).
// A block count that disagrees with where the terminator lies is only a warning. Records beyond
// the declared blocks (or past `data_offset`, the header's data start) are read while they are
// valid; the first invalid one there ends the section with a warning, and a record that would
// start in the data section (when that lies after the declared blocks) is not read at all.
// Inside the declared blocks a damaged record is an error.
Result<Parameters> parse_c3d_parameters(const std::uint8_t* file, std::size_t size,
                                        std::size_t offset, C3dProcessor processor,
                                        std::size_t data_offset, const std::string& path,
                                        std::vector<std::string>& warnings);

}  // namespace holostep::io::c3d
