#pragma once
// The plant's state at the end of a run as text, every number with 17
// significant digits: two runs ended in the same state exactly when the files
// are equal, so an in-process run and a run across processes can be compared
// with diff (hallux-plant --final-state, hallux-walk --final-state).

#include <ostream>
#include <string>

#include "hallux/plant/plant.hpp"

namespace hallux::plant {

void write_final_state(const Plant& plant, std::ostream& out);
// Throws std::runtime_error naming the path when it cannot be written.
void write_final_state_file(const Plant& plant, const std::string& path);

}  // namespace hallux::plant
