#include "runtime/planner/obstacle_fields.h"

#include <array>
#include <cstddef>

#include "runtime/planner/obstacles.h"

namespace holostep::runtime::detail {
namespace {

constexpr std::array<std::string_view, 8> kMembers = {
    "", "shape", "centre_m", "radius_m", "vertices_m", "footprint", "swing", "pelvis"};
constexpr int kMemberCount = static_cast<int>(kMembers.size());
constexpr std::size_t kNameCount = kMembers.size() * static_cast<std::size_t>(kMaxObstacles);

// The name of obstacle i's member m in the table.
constexpr std::size_t slot(int i, int m) {
  return static_cast<std::size_t>(i) * kMembers.size() + static_cast<std::size_t>(m);
}
constexpr std::size_t kNameCapacity = 32;  // "obstacles[15].vertices_m" and its NUL fit

struct Name {
  std::array<char, kNameCapacity> text{};
};

constexpr Name make_name(int index, std::string_view member) {
  Name n;
  std::size_t k = 0;
  for (const char c : std::string_view("obstacles[")) n.text[k++] = c;
  if (index >= 10) n.text[k++] = static_cast<char>('0' + index / 10);
  n.text[k++] = static_cast<char>('0' + index % 10);
  n.text[k++] = ']';
  if (!member.empty()) {
    n.text[k++] = '.';
    for (const char c : member) n.text[k++] = c;
  }
  n.text[k] = '\0';
  return n;
}

constexpr std::array<Name, kNameCount> make_names() {
  static_assert(kMaxObstacles <= 100, "two digits at most");
  std::array<Name, kNameCount> names{};
  for (int i = 0; i < kMaxObstacles; ++i) {
    for (int m = 0; m < kMemberCount; ++m) names[slot(i, m)] = make_name(i, kMembers[m]);
  }
  return names;
}

constexpr std::array<Name, kNameCount> kNames = make_names();

}  // namespace

const char* obstacle_field(int index, std::string_view member) {
  if (index < 0 || index >= kMaxObstacles) return "obstacles";
  for (int m = 0; m < kMemberCount; ++m) {
    if (kMembers[m] == member) return kNames[slot(index, m)].text.data();
  }
  return "obstacles";
}

const char* find_obstacle_field(std::string_view text) {
  for (const Name& n : kNames) {
    if (text == n.text.data()) return n.text.data();
  }
  return nullptr;
}

}  // namespace holostep::runtime::detail
