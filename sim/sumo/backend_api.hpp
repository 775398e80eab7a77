// The interface both SUMO backends (libsumo in-process, libtraci to sumo-gui) implement.
#pragma once

#include <string>
#include <vector>

#include "sim/world/scenario.hpp"
#include "sim/world/world.hpp"

namespace bevsim {
struct SumoOptions;
}

namespace bevsim::detail {

class SumoBackend {
 public:
  virtual ~SumoBackend() = default;
  virtual const RoadMap& road_map() const = 0;
  virtual Frame frame() const = 0;
  virtual void step() = 0;
  virtual double time() const = 0;
  virtual long ticks() const = 0;
  virtual bool ego_present() const = 0;
  virtual std::vector<std::string> ego_route() const = 0;
  virtual std::vector<std::string> vehicle_route(const std::string& id) const = 0;
  virtual VehicleDynamics ego_dynamics() const = 0;
  virtual void place_ego(const Pose& centre) = 0;
  virtual std::vector<std::string> replay_background(const std::vector<Actor>& actors) = 0;
};

}  // namespace bevsim::detail
