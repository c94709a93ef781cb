// Builds a C3D parameter section: groups and typed parameters, encoded in one processor's format.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/io/writers.h"

namespace holostep::io::c3d {

class ParameterWriter {
 public:
  explicit ParameterWriter(C3dProcessor processor) : processor_(processor) {}

  // Groups are numbered in the order they are first named.
  void add_int16(const std::string& group, const std::string& name, std::vector<int> values,
                 std::vector<int> dims = {});
  void add_float(const std::string& group, const std::string& name, std::vector<float> values,
                 std::vector<int> dims = {});
  void add_string(const std::string& group, const std::string& name, const std::string& value);
  // A [width, n] char array, width = longest string (at least 1).
  void add_strings(const std::string& group, const std::string& name,
                   const std::vector<std::string>& values);

  // The whole section: 4-byte section header, records (the last one's next-offset is 0), zero
  // padding to a whole number of 512-byte blocks. Empty when it would exceed 255 blocks.
  std::vector<std::uint8_t> encode() const;

 private:
  struct Record {
    int group_id;
    std::string name;
    std::int8_t type;
    std::vector<int> dims;
    std::vector<std::uint8_t> data;
  };
  int group_id(const std::string& group);
  void add(const std::string& group, const std::string& name, std::int8_t type,
           std::vector<int> dims, std::vector<std::uint8_t> data);

  C3dProcessor processor_;
  std::vector<std::string> groups_;
  std::vector<Record> records_;
};

}  // namespace holostep::io::c3d
