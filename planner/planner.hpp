// bevsim_planner's public entry: waypoints in, a dynamically feasible (or flagged) min-jerk
// trajectory out. Pure math on Eigen; no I/O and nothing from sim/.
//
// plan() solves the min-jerk problem of planner/min_jerk.hpp with hard waypoints, then checks
// the limits at the knots (the ends of the pieces; t = 0 is the ego's current state and is not
// checked). When a limit is broken it falls back, in this order, and reports the step:
//   ok          the hard-waypoint solution meets every limit;
//   soft        (1) interior waypoints made soft, weights tried from the largest (closest to the
//               waypoints) down; the end position and velocity stay hard;
//   stretched   (2) all durations scaled by a factor > 1 (smallest first), hard waypoints, then
//               soft ones at that factor; the trajectory then lasts longer than requested;
//   infeasible  (3) nothing met the limits: a straight braking trajectory along the initial
//               velocity at deceleration a_max down to standstill (waypoints ignored);
//   invalid_input  the request failed validate(); `error` says why and nothing else is valid.
// Frame-agnostic: the runner passes world coordinates (m, m/s, rad).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "planner/min_jerk.hpp"
#include "planner/trajectory.hpp"

namespace bevsim::planner {

// Dynamic limits of the ego, checked at every knot of the trajectory.
struct Limits {
  double v_max = 20.0;     // m/s, bound on the speed |p'|
  double a_max = 4.0;      // m/s^2, bound on the acceleration vector |p''| (longitudinal + lateral)
  double steer_max = 0.6;  // rad, bound on |phi| of the kinematic bicycle, in (0, pi/2)
  double wheelbase = 2.7;  // m, bicycle wheelbase L used for phi

  // Empty when valid, else "limits.<field>: why".
  std::string validate() const;
};

// The fallback ladders of plan(), each tried in order.
struct FallbackOptions {
  // 1/s^5, the soft-waypoint weights of step (1), largest first. With 0.1 s pieces, 1e3 follows
  // the waypoints within ~0.2 s of smoothing and 0.01 smooths over ~2 s.
  std::vector<double> soft_weights = {1e3, 1e2, 1e1, 1.0, 0.1, 0.01};
  // Dimensionless factors (> 1) applied to every duration in step (2), smallest first.
  std::vector<double> stretch_factors = {1.25, 1.5, 2.0, 3.0, 4.0};
};

struct PlanRequest {
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero();  // m, the ego's current position (t = 0)
  Eigen::Vector2d v0 = Eigen::Vector2d::Zero();  // m/s, the ego's current velocity
  std::optional<Eigen::Vector2d> a0;  // m/s^2; when given the start acceleration is fixed to it
                                      // (replanning), else it is free
  // rad, heading used while the trajectory starts at standstill; when empty, atan2(v0) if the
  // ego moves, else 0.
  std::optional<double> theta0;
  std::vector<Eigen::Vector2d> waypoints;  // m, >= 1; [i] is the position at the end of piece i
  std::vector<double> durations;  // s, one per waypoint (> 0); empty: every piece lasts dt_s
  double dt_s = 0.1;              // s, the piece duration when `durations` is empty
  // m/s, the velocity at the last waypoint; when empty it is estimated from the last three
  // positions (exact for motion with constant acceleration).
  std::optional<Eigen::Vector2d> v_final;
  std::optional<Eigen::Vector2d> a_final;  // m/s^2 at the last waypoint; free when empty
  Limits limits;
  FallbackOptions fallback;
};

// Empty when `request` is valid, else a message naming the first bad field.
std::string validate(const PlanRequest& request);

enum class PlanStatus { ok, soft, stretched, infeasible, invalid_input };
const char* to_string(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::invalid_input;
  Trajectory trajectory;     // starts at t = 0 at p0; empty when status is invalid_input
  double cost = 0.0;         // m^2/s^5, the jerk cost J of `trajectory` (no soft penalty)
  double soft_weight = 0.0;  // 1/s^5, the weight of the solution; 0 when waypoints were hard
  double time_scale = 1.0;   // the stretch factor applied to the durations
  int solves = 0;            // linear systems solved (1 when status is ok)
  std::string error;         // why, when status is invalid_input

  bool valid() const { return status != PlanStatus::invalid_input; }
};

PlanResult plan(const PlanRequest& request);

// plan() with a solver kept between calls, so that replanning every tick reuses its buffers
// instead of allocating them (the closed-loop runner should keep one per ego). Not thread-safe:
// one Planner per thread.
class Planner {
 public:
  PlanResult plan(const PlanRequest& request);

 private:
  MinJerkSolver solver_;
};

// The min-jerk problem of `request` with every duration multiplied by time_scale (v_final is
// re-estimated from the scaled durations when it is not given). The request must be valid.
MinJerkProblem make_problem(const PlanRequest& request, double time_scale = 1.0);

// Velocity at the last of `positions` (m) whose time gaps are `durations` (s,
// durations[i] = time from positions[i] to positions[i+1]): the derivative of the quadratic
// through the last three points, or the last difference when there are only two.
Eigen::Vector2d estimate_final_velocity(const std::vector<Eigen::Vector2d>& positions,
                                        const std::vector<double>& durations);

// The worst values over the knots t_1 .. t_M of a trajectory (t = 0 excluded).
struct KnotReport {
  double max_speed = 0.0;  // m/s
  double max_accel = 0.0;  // m/s^2, |p''|
  double max_steer = 0.0;  // rad, |phi| (0 where the speed is below kStandstillSpeed)
  bool within(const Limits& limits) const;
};
KnotReport check_knots(const Trajectory& trajectory);

// A straight stop from (p0, v0) at deceleration `decel` (m/s^2, > 0) that then stands still,
// lasting at least `horizon_s`. Standing still from the start when |v0| is below
// kStandstillSpeed.
Trajectory braking_trajectory(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, double decel,
                              double horizon_s, double theta0, double wheelbase_m);

}  // namespace bevsim::planner
