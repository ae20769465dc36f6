// The terrain cut into cells of one height for drawing, with the walls
// between them.
#include <gtest/gtest.h>

#include <sstream>

#include "hallux/terrain/terrain_cells.hpp"
#include "hallux/terrain/terrain_spec.hpp"

namespace hallux::terrain {
namespace {

TEST(TerrainCells, FlatIsOneCell) {
  const CellMap m = terrain_cells(Terrain(), -2, 2, -1, 1);
  ASSERT_EQ(m.cells.size(), 1u);
  EXPECT_EQ(m.cells[0].height, 0.0);
  EXPECT_TRUE(m.walls.empty());
}

TEST(TerrainCells, BlockAndPitWithTheirWalls) {
  std::istringstream in("1 2 -0.5 0.5 0.2\n3 4 -0.5 0.5 -0.1\n");
  const Terrain t = read_terrain(in, "cells.terrain");
  const CellMap m = terrain_cells(t, 0, 5, -1, 1);
  // x cut at 1, 2, 3, 4 and y at -0.5, 0.5: 5 x 3 cells.
  ASSERT_EQ(m.cells.size(), 15u);
  double area = 0.0;
  int raised = 0, sunk = 0;
  for (const Cell& c : m.cells) {
    area += (c.x1 - c.x0) * (c.y1 - c.y0);
    EXPECT_EQ(c.height, t.height(0.5 * (c.x0 + c.x1), 0.5 * (c.y0 + c.y1)));
    raised += c.height > 0;
    sunk += c.height < 0;
  }
  EXPECT_DOUBLE_EQ(area, 10.0);
  EXPECT_EQ(raised, 1);
  EXPECT_EQ(sunk, 1);
  // Four walls around each box.
  ASSERT_EQ(m.walls.size(), 8u);
  for (const Wall& w : m.walls) EXPECT_TRUE((w.low == 0.0 && w.high == 0.2) || (w.low == -0.1 && w.high == 0.0));
}

TEST(TerrainCells, AStepBeyondTheRectangleIsClipped) {
  const CellMap m = terrain_cells(parse_terrain("step:1.25:0.15"), -10, 10, -10, 10);
  ASSERT_EQ(m.cells.size(), 2u);
  EXPECT_EQ(m.cells[1].x0, 1.25);
  EXPECT_EQ(m.cells[1].x1, 10.0);
  ASSERT_EQ(m.walls.size(), 1u);
  EXPECT_EQ(m.walls[0].x0, 1.25);
}

}  // namespace
}  // namespace hallux::terrain
