#include "hallux/render/colors.hpp"

namespace hallux::render {

std::string legend_text() {
  return "  light grey-blue   robot links\n"
         "  orange            toe links (toe model only); orange arrow: toe link GRF\n"
         "  cyan arrow        GRF of a foot (sole without the toe link), from its CoP\n"
         "  blue outline      planned left footstep;  red outline: planned right footstep\n"
         "  yellow disc       CoM ground projection\n"
         "  green disc        measured ICP (com + com_velocity / omega);  green ring: desired ICP\n"
         "  magenta disc      measured CoP/CMP of the net foot wrench;  magenta ring: desired CMP\n"
         "  black lines       joint axes (with --joint-axes)\n"
         "  dark patch        the robot's shadow (light from above, front right)\n";
}

}  // namespace hallux::render
