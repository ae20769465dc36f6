#pragma once
// 3-vectors between Eigen (the plant's interface) and SimTK (its Simbody world).
#include "hallux/model/simbody_frames.hpp"

namespace hallux::plant {

using model::to_eigen;
using model::to_vec3;

}  // namespace hallux::plant
