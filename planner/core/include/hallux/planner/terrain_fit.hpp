#pragma once
// Footholds and swings on the terrain.  A foothold's height is the highest
// ground under its sole (the sole rests there; a sole across an edge is
// noted); a swing's apex is raised until its sole stays above the ground
// under it all the way, with `clearance` at mid-swing.  The swing's sole
// height is the straight line from lift-off to touchdown plus h b(u), the
// bump of swing_trajectory.hpp; both vanish as u^3 at the ends, so the
// needed h stays finite there: the sole never has to clear the ground it
// stands on.

#include <string>

#include "hallux/planner/cmp_waypoints.hpp"
#include "hallux/planner/footsteps.hpp"
#include "hallux/terrain/terrain.hpp"

namespace hallux::planner {

// Ground under a foothold's sole (the sole extents of `sole`).
terrain::HeightRange ground_under(const terrain::Terrain& terrain, const Foothold& f, const FootCmpOffsets& sole);

// The smallest apex height >= `height` whose swing from `from` to `to` keeps
// the sole (standing `sole_offset` m above the ground it rests on; its outline
// grown by a margin for tracking error and the corner spheres) above the
// ground, with `clearance` to spare at mid-swing.  Capped at `max_height`.
double clearing_swing_height(const terrain::Terrain& terrain, const Foothold& from, const Foothold& to, double height,
                             const FootCmpOffsets& sole, double sole_offset, double clearance, double max_height = 0.5);

}  // namespace hallux::planner
