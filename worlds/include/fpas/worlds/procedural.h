#pragma once
// Seeded procedural worlds: endless variants of the paper's three environments. Same seed and
// options -> identical WorldSpec; every default goal is free and reachable (tests check seeds).

#include <cstdint>

#include "fpas/worlds/world_spec.h"

namespace fpas::worlds {

/// A noise terrain's first-octave amplitude may be at most this (hills of 100 m; the vehicle
/// climbs about 12 degrees).
inline constexpr double kMaxNoiseAmplitude_m = 100.0;

/// Smooth value noise (octaves of a seeded lattice, cosine-interpolated) as terrain.
struct NoiseTerrainOptions {
  double cell_size_m = 2.0;    ///< grid cell; >= 1 m keeps the physics ground's triangle count low
  double amplitude_m = 0.6;    ///< peak deviation from 0 of the first octave
  double wavelength_m = 40.0;  ///< lattice spacing of the first octave (halved per octave)
  int octaves = 2;             ///< each further octave: half the wavelength, half the amplitude
};
/// Steepest slope <= 3 * amplitude / wavelength per octave (smoothstep): the defaults stay below 6 deg.
/// At most this many octaves (the 16th of a 40 m wavelength is 1.2 mm).
inline constexpr int kMaxNoiseOctaves = 16;
/// Throws InputError for more than kMaxNoiseOctaves octaves, for a last octave whose wavelength
/// is below the cell size, and (HeightGrid::Flat) for a grid over kMaxTerrainSamples samples.
HeightGrid MakeNoiseTerrain(const Bounds2& bounds, const NoiseTerrainOptions& options, std::uint64_t seed);

struct ForestOptions {
  double size_m = 150.0;       ///< square side, centred on the origin
  int tree_count = 340;        ///< AEDE forest: 234 oak + 108 pine
  int wall_count = 24;         ///< 7.5 x 0.2 x 2.8 m wall segments, in short chains
  int building_count = 3;
  double min_tree_spacing_m = 2.5;
  NoiseTerrainOptions terrain;
};
/// Options of the built-in `forest-small`: a 40 m forest for quick closed-loop runs.
ForestOptions SmallForestOptions();
/// Options of the built-in `forest-large`: the forest's density on 300 x 300 m (4x the area), for
/// long episodes (the soak tour, worlds/examples/soak-tour.yaml).
ForestOptions LargeForestOptions();
/// Trees (cylinder trunks, canopies from >= 2 m), walls, buildings on gently uneven ground;
/// start near the south-west corner, 3 goals around the forest (long open runs).
WorldSpec MakeForestWorld(std::uint64_t seed, const ForestOptions& options = {});

struct TunnelOptions {
  int nodes_x = 8;             ///< junction columns
  int nodes_y = 11;            ///< junction rows
  double spacing_min_m = 18.0; ///< distance between neighbouring junction rows / columns
  double spacing_max_m = 30.0;
  double width_min_m = 3.0;    ///< corridor width, per corridor
  double width_max_m = 6.0;
  double height_m = 2.8;       ///< floor to ceiling
  double loop_fraction = 0.2;  ///< extra corridors beyond the spanning tree (loops), as a fraction of it
};
/// A maze-like network of axis-aligned corridors (walls and ceilings as boxes), loops and dead
/// ends; start at junction (0, 0) at the origin, 4 goals at far-apart dead ends.
WorldSpec MakeTunnelWorld(std::uint64_t seed, const TunnelOptions& options = {});

struct GarageOptions {
  double pillar_spacing_m = 8.0;
  double narrow_passage_m = 1.3;  ///< the hall-to-room shortcut (the vehicle is 0.6 m wide)
  double door_width_m = 2.5;
  int car_count = 40;             ///< parked cars (boxes) in the hall and rooms
};
/// A 120 x 80 m garage: a pillared hall with a ramp up to a deck, rooms off a corridor reached
/// through doors, and one room whose shortest approach is a narrow passage from the hall. Goal 1
/// is in that room, goal 2 on the deck.
WorldSpec MakeGarageWorld(std::uint64_t seed, const GarageOptions& options = {});

}  // namespace fpas::worlds
