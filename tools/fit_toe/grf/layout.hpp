#pragma once
// Which columns of a table hold which foot's force, and in which frame.
#include <optional>
#include <string>
#include <vector>

#include "grf/table.hpp"

namespace hallux::grf {

enum class Foot { left, right, both, unknown };
const char* to_string(Foot f);
// "left"/"l", "right"/"r", "both"; throws GrfError naming `what` otherwise.
Foot parse_foot(const std::string& s, const std::string& what);

// The file's vertical axis.  OpenSim: x forward, y up, z to the right.
// Ours (hallux world): x forward, y left, z up.  See frame.hpp.
enum class UpAxis { y, z };

// One force channel (a foot, or a force plate) in the file's own frame.
struct Channel {
  std::string label;  // "right foot", "plate 1"
  Foot foot = Foot::unknown;
  std::string fore_aft;  // column along the walking direction (x in both frames)
  std::string vertical;  // y (OpenSim) or z (ours)
  std::string lateral;   // z (OpenSim, to the right) or y (ours, to the left)
};

struct Layout {
  std::string name;  // "opensim-gait2354", "opensim-r-l", "opensim-plates", "csv-zup", "custom"
  std::string time = "time";
  UpAxis up = UpAxis::y;
  std::vector<Channel> channels;
};

// Columns named by the caller; anything set here replaces the detected layout
// with a single channel (`foot` from GrfOptions).
struct ColumnOptions {
  std::optional<std::string> time, fore_aft, vertical, lateral;
  std::optional<UpAxis> up;
  bool any() const { return fore_aft || vertical || lateral; }
};

// Picks a known layout from the column names (see layout.cpp for the list),
// or builds the custom one; `plate_feet` labels force plates 1, 2, ... .
// Throws GrfError listing the columns found when nothing fits.
Layout detect_layout(const Table& t, const ColumnOptions& cols, Foot custom_foot, const std::vector<Foot>& plate_feet);

}  // namespace hallux::grf
