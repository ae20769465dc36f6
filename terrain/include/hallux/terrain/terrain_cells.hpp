#pragma once
// The terrain inside a rectangle as cells of one height each (the rectangle
// cut at every box edge inside it), for drawing: each cell's top, and the
// walls where neighbouring cells differ in height.

#include <vector>

#include "hallux/terrain/terrain.hpp"

namespace hallux::terrain {

struct Cell {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  double height = 0.0;
  int box = -1;  // the box it is part of, -1 the ground
};

struct Wall {
  // A vertical rectangle from (x0, y0) to (x1, y1) (one of them constant)
  // between heights low and high.
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0, low = 0.0, high = 0.0;
};

struct CellMap {
  std::vector<Cell> cells;
  std::vector<Wall> walls;
};

// Cells covering [x0, x1] x [y0, y1]; flat terrain gives that one cell.
CellMap terrain_cells(const Terrain& terrain, double x0, double x1, double y0, double y1);

}  // namespace hallux::terrain
