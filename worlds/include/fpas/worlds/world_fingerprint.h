#pragma once
// A hash of a world's geometry, so a file recorded in one world (an episode log) can tell when the
// world it names has changed since (an edited world file, another importer version).

#include <cstdint>

#include "fpas/worlds/world_spec.h"

namespace fpas::worlds {

/// FNV-1a (64 bit) over the bounds, the terrain, every obstacle and every mesh's vertices, as
/// stored in memory. Stored in episode logs: changing what it covers or how makes old logs refuse
/// their world.
std::uint64_t WorldFingerprint(const WorldSpec& world);

}  // namespace fpas::worlds
