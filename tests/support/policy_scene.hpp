// A world for a policy to decide in, as the runner hands it over: a road map, the ego's route
// and the frame history, with the PolicyInput that points at them.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "sim/world/policy.hpp"
#include "sim/world/world.hpp"

namespace bevsim::test {

struct PolicyScene {
  RoadMap map;
  std::vector<std::string> route;
  std::deque<Frame> history;

  PolicyInput input(long tick = 0) const {
    PolicyInput in;
    in.history = &history;
    in.map = &map;
    in.ego_route = &route;
    in.tick = tick;
    return in;
  }
};

}  // namespace bevsim::test
