// The SUMO bridge: the only code that talks to libsumo. It loads a scenario, steps the world
// by one tick, and turns SUMO's state into bevsim's value types (sim/world/world.hpp).
//
// libsumo holds one simulation per process, so at most one SumoWorld exists at a time in a
// process (a second one throws). Parallel runs are worker processes.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/world/scenario.hpp"
#include "sim/world/world.hpp"

namespace bevsim {

// ---- SUMO <-> bevsim conventions (golden-tested; see docs/DESIGN.md) ----
// SUMO reports the front bumper and an angle in degrees, clockwise from north.
// bevsim uses the box centre and yaw in radians, counter-clockwise from +x (east).
double yaw_from_sumo_angle(double angle_deg);  // yaw = pi/2 - deg2rad(angle), wrapped
double sumo_angle_from_yaw(double yaw_rad);    // inverse, in [0, 360)
// Centre pose from SUMO's front-bumper position, angle and vehicle length (m).
Pose pose_from_sumo(double front_x, double front_y, double angle_deg, double length_m);
// Front-bumper position (as moveToXY takes it) from a centre pose and length.
Vec2 sumo_front_from_pose(const Pose& centre, double length_m);
// The pose of a vehicle that SUMO drives, from its pose one tick before, its front bumper now,
// and the distance it may have driven along its lane in the tick (SUMO's speed times the
// tick, the larger of the speeds before and after). The front's step splits in two:
//  - what the lane does not explain is a lane change (SUMO shifts a car sideways, at walking
//    pace even while it stands): the centre shifts with the front, perpendicular to the heading,
//    by sqrt(step^2 - lane_travel^2), at most the step's own sideways part;
//  - the rest is driving: the centre trails the front at half the length, along the line
//    between them, so that it moves along its heading (the planner's model of a car,
//    planner/limits.hpp) and turns only as fast as the front's path bends.
// SUMO's own angle, the chord from its back to its front along the lanes, snaps where the back
// passes from one lane's shape to the next (junction exits), which swung the centre sideways by
// up to a metre in one tick. nullopt where the front moved further than kTrailingJumpM in one
// tick (SUMO teleported the vehicle): the caller then takes SUMO's angle.
inline constexpr double kTrailingJumpM = 10.0;
std::optional<Pose> centre_trailing_front(const Pose& last, const Vec2& front, double lane_travel_m, double length_m);

// Who drives the ego.
enum class EgoMode {
  expert,    // SUMO's own car-following and lane changing (the reference pass)
  external,  // bevsim places the ego each tick with moveToXY (closed loop)
};

struct SumoOptions {
  EgoMode ego_mode = EgoMode::expert;
  bool gui = false;              // run sumo-gui through libtraci instead of libsumo
  double ego_wait_limit_s = 120; // s of SUMO time to wait for the ego to enter the network
};

// Reads the static road network of a SUMO .net.xml without a scenario (for datasets and
// reports that rebuild the map of a log). Not while a SumoWorld is open in this process.
RoadMap load_road_map(const std::string& network_path);

class SumoWorld {
 public:
  // Starts SUMO on the scenario with `seed` and steps until the ego is in the network; that
  // instant is t = 0 of the scenario clock. Throws bevsim::Error naming the scenario and the
  // SUMO call that failed.
  SumoWorld(const Scenario& scenario, int seed, const SumoOptions& options = {});
  ~SumoWorld();
  SumoWorld(const SumoWorld&) = delete;
  SumoWorld& operator=(const SumoWorld&) = delete;

  // The static road network, read once at start-up.
  const RoadMap& road_map() const;
  // The world now. `frame().t` is the scenario clock.
  Frame frame() const;
  // Advances SUMO by one tick (scenario.step_length_s).
  void step();
  // Scenario clock in s, and tick count since t = 0.
  double time() const;
  long ticks() const;
  // False once the ego has left the network (arrived) or vanished.
  bool ego_present() const;
  // The edges of the ego's route, in order (for route-following policies).
  std::vector<std::string> ego_route() const;
  // The edges of a vehicle's route now (SUMO's getRoute: the whole route, passed edges too).
  // Throws bevsim::Error for a vehicle that is not in the network.
  std::vector<std::string> vehicle_route(const std::string& id) const;
  // The ego's vType dynamics (accel, decel, emergencyDecel, length, maxSpeed), read when it
  // entered the network.
  VehicleDynamics ego_dynamics() const;

  // External mode: places the ego (centre pose) for the next step; SUMO derives its speed from
  // the displacement, so followers react to it.
  void place_ego(const Pose& centre);
  // Replay background: every vehicle and person of `actors` (a reference frame, the ego left
  // out) that is in SUMO is placed at its pose for the next step, with car-following, lane
  // changing and walking models off; every background vehicle or person in SUMO that `actors`
  // lacks is removed, so that nothing but the ego stays reactive. Actors of `actors` that SUMO
  // has not inserted (yet) cannot be placed and are left out; their ids are returned (SUMO
  // inserts an actor during the step after which the reference first shows it, so a departing
  // actor is always among them once).
  std::vector<std::string> replay_background(const std::vector<Actor>& actors);

  const Scenario& scenario() const;
  int seed() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bevsim
