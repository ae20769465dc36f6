#pragma once
// Terrain as the programs' --terrain takes it:
//
//   flat              the plane z = 0 (the default)
//   step:X:H          a block of height H (m; negative: a drop) from x = X to
//                     the end of any walk (x < X + 1000 m, |y| < 1000 m)
//   FILE              one box a line, "x0 x1 y0 y1 z_top" (m), '#' starts a
//                     comment, blank lines are skipped
//
// Every error names the spec or file:line and what is wrong with it.

#include <istream>
#include <string>

#include "hallux/terrain/terrain.hpp"

namespace hallux::terrain {

// How far a step:X:H block reaches (m): past the end of any walk.
inline constexpr double kStepReach = 1000.0;

Terrain step_terrain(double x, double height, const std::string& source = "");
// Boxes from text; `source` names it in messages ("FILE" gives "FILE:LINE: ...").
Terrain read_terrain(std::istream& in, const std::string& source);
Terrain read_terrain_file(const std::string& path);
// "flat", "step:X:H" or a file path.
Terrain parse_terrain(const std::string& spec);

}  // namespace hallux::terrain
