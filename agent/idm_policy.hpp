// The `idm` baseline: follows the ego's route centreline (built from the road map) and sets
// its speed with the Intelligent Driver Model (Treiber, Hennecke & Helbing 2000):
//
//   dv/dt = a_max · [1 − (v/v0)^δ − (s*/s)²],   s* = s0 + v·T + v·Δv / (2·sqrt(a_max·b))
//
// where s is the gap to the leader along the path and Δv the closing speed. Leaders are actors
// whose footprint lies on the path ahead, actors predicted (constant velocity) to cross the path
// within `crossing_horizon_s`, and a stopped virtual leader at the stop line of a red (or an
// unclearable yellow) signal.
#pragma once

#include <string>
#include <vector>

#include "sim/world/policy.hpp"
#include "sim/world/route.hpp"

namespace bevsim::agent {

struct IdmParams {
  double desired_speed_mps = 0.0;  // v0, m/s; 0 = each lane's speed limit
  double max_accel_mps2 = 1.5;     // a_max, m/s^2
  double comfort_decel_mps2 = 2.0; // b, m/s^2
  double time_headway_s = 1.5;     // T, s
  double min_gap_m = 2.5;          // s0, m (bumper to bumper)
  double exponent = 4.0;           // δ
  double max_decel_mps2 = 8.0;     // hard braking limit, m/s^2
  double lookahead_m = 120.0;      // leaders farther along the path are ignored
  double path_half_width_m = 1.6;  // an actor's footprint this close to the centreline blocks it
  double crossing_horizon_s = 3.0; // s of constant-velocity prediction for crossing actors
  // m/s^2, the lateral acceleration in curves: a curve of radius R is taken at sqrt(a R) at most
  // (slowing before it at comfort_decel_mps2), whatever the lane's limit or desired_speed_mps.
  // A junction's lane limit leaves the turn to the driver (SUMO's grids turn right on radii of
  // about 4 m, where a 7.5 m/s limit means 13 m/s^2).
  double max_lat_accel_mps2 = 4.0;

  void validate() const;  // throws bevsim::Error naming the field
};

class IdmPolicy final : public Policy {
 public:
  explicit IdmPolicy(IdmParams params = {});
  std::string name() const override { return "idm"; }
  void begin_run(const RoadMap& map) override;
  Decision decide(const PolicyInput& input) override;

 private:
  IdmParams params_;
  RoutePath path_;
  std::vector<double> curve_limits_;  // m/s per point of path_ (curve_speed_limits)
  bool have_path_ = false;
  double last_s_ = 0.0;  // m, the ego's arc position at the previous decision
};

}  // namespace bevsim::agent
