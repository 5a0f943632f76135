// One colour per agent, the same in renders, the results browser (src/view/viewer.js) and the
// plots (scripts/plots/hrisim_plot.py), which keep copies of these lists: agents in scenario
// order, the k-th robot ROBOT[k % 4], the k-th human HUMAN[k % 10] (docs/renders.md#colours).
// Reds and browns for robots, blues, greens and greys for people, so the robot never hides in
// a crowd.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace hrisim {

inline constexpr std::array<const char*, 4> kRobotColours = {"#d62728", "#ff7f0e", "#8c564b", "#e377c2"};
inline constexpr std::array<const char*, 10> kHumanColours = {"#1f77b4", "#2ca02c", "#17becf", "#9467bd", "#bcbd22",
                                                              "#7f7f7f", "#aec7e8", "#98df8a", "#9edae5", "#c5b0d5"};
// Items (kitchen, E3/E4) by kind; any other kind takes kOtherItemColour. Saturated so a 4 cm cup
// still reads from the top view.
struct ItemColour {
  const char* kind;
  const char* hex;
};
inline constexpr std::array<ItemColour, 5> kItemColours = {
    {{"cup", "#e6ab02"}, {"plate", "#1b9e77"}, {"fork", "#7570b3"}, {"knife", "#e7298a"}, {"spoon", "#66a61e"}}};
inline constexpr const char* kOtherItemColour = "#a6761d";

struct Rgb8 {
  uint8_t r = 0, g = 0, b = 0;
};

// "#rrggbb" (the lists above) to bytes.
constexpr Rgb8 HexColour(const char* hex) {
  auto nibble = [](char c) -> int {
    return c >= '0' && c <= '9'   ? c - '0'
           : c >= 'a' && c <= 'f' ? c - 'a' + 10
           : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                  : 0;
  };
  auto byte = [&](int i) { return static_cast<uint8_t>(nibble(hex[i]) * 16 + nibble(hex[i + 1])); };
  return Rgb8{byte(1), byte(3), byte(5)};
}

// The k-th robot's (human's) colour, k counted among the scenario's robots (humans) only.
constexpr Rgb8 RobotColour(std::size_t k) { return HexColour(kRobotColours[k % kRobotColours.size()]); }
constexpr Rgb8 HumanColour(std::size_t k) { return HexColour(kHumanColours[k % kHumanColours.size()]); }
constexpr Rgb8 ItemKindColour(std::string_view kind) {
  for (const ItemColour& c : kItemColours) {
    if (kind == c.kind) return HexColour(c.hex);
  }
  return HexColour(kOtherItemColour);
}

}  // namespace hrisim
