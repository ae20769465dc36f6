#pragma once
// The terrain as an LCM message (terrain_t on channel TERRAIN), so a log
// carries the ground it was walked on: the plant publishes it before its first
// state when the ground is not flat, and the renderers draw it from the log.

#include <string>

#include "hallux/terrain/terrain.hpp"
#include "hallux/terrain_t.hpp"

namespace hallux::terrain {

inline const char* const kTerrainChannel = "TERRAIN";

terrain_t to_message(const Terrain& terrain, int64_t run_id, int64_t utime);
// Throws TerrainError naming what is wrong with the message.
Terrain from_message(const terrain_t& msg);

}  // namespace hallux::terrain
