// Byte surgery on Intel C3D files for the reader tests: reading and writing raw bytes, and a
// test-side walk of the parameter section (independent of the reader's parser) that says where a
// record starts and where its next-offset word, type byte and data lie.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace holostep::test {

using Bytes = std::vector<std::uint8_t>;

inline Bytes read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_bytes(const std::string& path, const Bytes& b) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

inline std::uint16_t u16(const Bytes& b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}
inline void put_u16(Bytes& b, std::size_t at, std::uint16_t v) {
  b[at] = static_cast<std::uint8_t>(v);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
inline void put_f32(Bytes& b, std::size_t at, float f) {
  const auto v = std::bit_cast<std::uint32_t>(f);
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

// Test-side walk of an Intel parameter section (independent of the reader's parser): where a
// record starts, where its next-offset word and its data lie.
struct Record {
  std::size_t start = 0, offset_word = 0, type_byte = 0, data = 0;
};
inline Record find_record(const Bytes& b, const std::string& group, const std::string& name) {
  std::size_t pos = (b[0] - 1) * 512 + 4;
  std::string groups[128];
  std::vector<std::pair<int, Record>> found;
  std::vector<std::string> names;
  while (pos + 2 <= b.size()) {
    const int len = std::abs(static_cast<std::int8_t>(b[pos]));
    const int id = static_cast<std::int8_t>(b[pos + 1]);
    if (len == 0) break;
    const std::string n(reinterpret_cast<const char*>(&b[pos + 2]), static_cast<std::size_t>(len));
    Record r;
    r.start = pos;
    r.offset_word = pos + 2 + len;
    if (id < 0) groups[-id] = n;
    if (id > 0) {
      r.type_byte = r.offset_word + 2;
      r.data = r.type_byte + 2 + b[r.type_byte + 1];
      found.push_back({id, r});
      names.push_back(n);
    }
    const auto next = static_cast<std::int16_t>(u16(b, r.offset_word));
    if (next == 0) break;
    pos = r.offset_word + next;
  }
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (groups[found[i].first] == group && names[i] == name) return found[i].second;
  }
  ADD_FAILURE() << "test file has no " << group << ":" << name;
  return {};
}

// The last record of the section (the one whose next-offset is 0, or before the terminator).
inline Record last_record(const Bytes& b) {
  std::size_t pos = (b[0] - 1) * 512 + 4;
  Record last;
  while (pos + 2 <= b.size()) {
    const int len = std::abs(static_cast<std::int8_t>(b[pos]));
    const int id = static_cast<std::int8_t>(b[pos + 1]);
    if (len == 0) break;
    Record r;
    r.start = pos;
    r.offset_word = pos + 2 + len;
    if (id > 0) {
      r.type_byte = r.offset_word + 2;
      r.data = r.type_byte + 2 + b[r.type_byte + 1];
    }
    last = r;
    const auto next = static_cast<std::int16_t>(u16(b, r.offset_word));
    if (next == 0) break;
    pos = r.offset_word + next;
  }
  return last;
}

}  // namespace holostep::test
