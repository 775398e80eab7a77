// Test support: a synthetic scene that stands in for a SUMO scenario in tests, benchmarks and
// pictures. Not part of the product libraries.
#pragma once

#include <cstdint>

#include "sim/world/world.hpp"

namespace bevsim {

// A synthetic signalized 4-way intersection with traffic, for benchmarks, tests and pictures.
// The junction centre is at (500, 300) in world coordinates; each of the four approaches has
// `lanes_per_direction` lanes in each direction (3.2 m wide, 150 m long), a sidewalk on each
// side (not drivable), a crosswalk across it inside the junction, and signalized stop lines. The
// east-west approaches show green (left-turn lanes yellow), north-south red. `actors` actors are
// placed on lanes and crosswalks deterministically from `seed` (about 1 in 8 a pedestrian or
// cyclist). The ego drives east in the middle incoming lane of the west approach, 25 m before
// the junction.
struct BevDemoScene {
  RoadMap map;
  Frame frame;
};
BevDemoScene make_demo_intersection(int lanes_per_direction = 3, int actors = 60,
                                    std::uint32_t seed = 1);

}  // namespace bevsim
