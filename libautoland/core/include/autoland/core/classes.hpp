// The paper's nine semantic classes, in its order (docs/conventions.md), with the palette that every
// manifest carries.
#pragma once

#include <array>
#include <cstdint>

namespace autoland {

enum class SemanticClass : std::uint8_t {
  kTerrain = 0,
  kTrees = 1,
  kFlora = 2,
  kSky = 3,
  kRoads = 4,
  kRocks = 5,
  kHouses = 6,
  kCars = 7,
  kOther = 8,
  kVoid = 255,
};

struct ClassInfo {
  std::uint8_t id;
  const char* name;
  std::array<std::uint8_t, 3> color;  // r, g, b
};

inline constexpr std::array<ClassInfo, 9> kClasses = {{
    {0, "Terrain", {150, 110, 70}},
    {1, "Trees", {30, 110, 40}},
    {2, "Flora", {120, 200, 80}},
    {3, "Sky", {135, 190, 235}},
    {4, "Roads", {90, 90, 95}},
    {5, "Rocks", {165, 155, 140}},
    {6, "Houses", {200, 80, 60}},
    {7, "Cars", {40, 90, 200}},
    {8, "Other", {230, 200, 40}},
}};

}  // namespace autoland
