#pragma once
// A scheduled push written as text, for command lines: "T:FX,FY,FZ:DURATION[:BODY]"
// (s, N, s; BODY a URDF link, default the pelvis), e.g. "2.5:400,0,0:0.1".

#include <string>

#include "hallux/plant/plant_node.hpp"

namespace hallux::plant {

// Throws std::invalid_argument naming the text and the expected form.
ScheduledPush parse_push(const std::string& text);

}  // namespace hallux::plant
