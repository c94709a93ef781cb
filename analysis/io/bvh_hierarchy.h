// The HIERARCHY section of a BVH file: joints, their rest offsets and the channels each one reads
// from a motion row.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/io/text_scan.h"

namespace holostep::io::bvh {

enum class Channel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

inline bool is_rotation(Channel c) { return c >= Channel::kXrotation; }
// 0 = x, 1 = y, 2 = z.
inline int axis_of(Channel c) { return static_cast<int>(c) % 3; }

struct Joint {
  std::string name;                // End Site pseudo-joints are named "<parent>_End"
  int parent = -1;                 // index into Hierarchy::joints, -1 for a ROOT
  std::array<double, 3> offset{};  // file units
  std::vector<Channel> channels;   // in file order; rotation order = this order
  std::size_t first_channel = 0;   // index of channels[0] within a motion row
  bool end_site = false;
  std::size_t line = 0;  // where the joint was declared, for messages
};

struct Hierarchy {
  std::vector<Joint> joints;  // parents always come before their children (file order)
  std::size_t channel_count = 0;
};

// Reads from the "HIERARCHY" line up to and including the "MOTION" line.
Result<Hierarchy> parse_hierarchy(const std::string& path, text::LineCursor& cursor);

}  // namespace holostep::io::bvh
