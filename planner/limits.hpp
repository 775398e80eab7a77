// The ego's dynamic limits, mirroring a SUMO vType, and the check of a trajectory against them
// at its knots (the ends of its pieces).
//
// What is checked, at each knot t_1 .. t_M (t = 0 is the ego's current state and is not):
//   speed        |v| <= v_max
//   accel        a_long <= accel, with a_long = v.a / |v| the longitudinal acceleration
//   decel        -a_long <= emergency_decel
//   lat_accel    a_lat <= lat_accel, with a_lat = |v x a| / |v| the lateral acceleration
//   steer        the steering of the kinematic bicycle: its heading turns at theta' = a_lat / |v|
//                and the bicycle allows |theta'| <= kappa_max |v|, kappa_max = tan(steer_max) / L
//                (the path curvature |theta'| / |v| is at most kappa_max, phi = atan(L kappa));
//                below creep_speed the bound is kappa_max * creep_speed instead (below). And over
//                the piece before the knot, which a tick of the runner jumps: the heading's
//                change from the knot before, |dtheta| <= kappa_max * max(arc, creep_speed * T);
//   reverse      no knot moves backwards: a velocity more than 90 degrees from the heading of
//                the knot before (a SUMO car does not reverse, and the pose would turn round).
// The steering bound at low speed. The curvature of a path through waypoints is (lateral
// offset) / (distance between knots)^2, so at walking pace it measures centimetre noise, not
// steering (1 cm of lateral wiggle at 0.3 m/s and 0.1 s knots reads as kappa ~ 20 1/m, for a
// car whose tightest circle is kappa ~ 0.2), and as v -> 0 it diverges. So below creep_speed the
// heading may turn as fast as it could at creep_speed, kappa_max * creep_speed (0.28 rad/s, or
// 1.6 degrees a tick, by default), however slowly the car rolls: a plan that leaves from rest or
// creeps in a queue passes, and one that swings the heading to follow centimetre noise, or turns
// on the spot, does not. At and above creep_speed it is exactly the bicycle's bound. A plan that
// starts below creep_speed also leaves along its heading by construction (a departure, see
// planner.hpp).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "planner/trajectory.hpp"

namespace bevsim::planner {

// Wheelbase per vehicle length of a passenger car, used by Limits::from_vtype: VW Golf
// 2.64 m / 4.28 m, Toyota Camry 2.83 / 4.88, BMW 5 series 2.98 / 4.96 are 0.58 .. 0.62. SUMO's
// default passenger (5 m) gets 3 m.
inline constexpr double kWheelbasePerLength = 0.6;

// How far above a Krauss driver's `accel` the knots of a quintic through its positions reach,
// per unit of its imperfection sigma (from_vtype). SUMO moves a car in 0.1 s steps of constant
// acceleration, and the dawdling takes up to sigma * accel * dt off each step, so the step
// accelerations scatter over [(1 - sigma) accel, accel]. A C2 curve through those positions
// cannot have piecewise-constant acceleration: when the steps alternate between the extremes,
// the quintic's knot accelerations swing 2.5 times the alternating part (its gain at the step
// rate: waypoints +-d every step give knot accelerations +-10 d / T^2 against the steps'
// +-4 d / T^2), which peaks at (1 - sigma/2 + 2.5 sigma/2) accel = (1 + 0.75 sigma) accel.
inline constexpr double kKnotAccelPerSigma = 0.75;

// Dynamic limits of the ego. The defaults are from_vtype() of SUMO's default passenger vType:
// accel 2.6, decel 4.5, emergencyDecel 9, length 5, maxSpeed 55.55, sigma 0.5.
struct Limits {
  double v_max = 55.55;  // m/s, bound on the speed (vType maxSpeed)
  // m/s^2, bound on the longitudinal acceleration at the knots: from_vtype makes it
  // vType accel * (1 + kKnotAccelPerSigma * sigma), the most that the smooth trajectory through
  // the driver's own positions reaches (2.6 * 1.375 for the default passenger).
  double accel = 3.575;
  // m/s^2, the deceleration of the braking fallback (vType decel): the braking that SUMO's
  // followers, whose safe gap assumes that their leader brakes at up to its decel, can absorb.
  double decel = 4.5;
  // m/s^2, >= decel, bound on the braking of a plan (vType emergencyDecel): what the car can
  // do, and what SUMO's own drivers do when they must. A plan that brakes harder than decel is
  // still better than the fallback, which ignores the waypoints.
  double emergency_decel = 9.0;
  // m/s^2, bound on the lateral acceleration v^2 kappa. SUMO's vType has none: from_vtype
  // takes emergency_decel, the tyres' grip, which bounds the acceleration in every direction.
  double lat_accel = 9.0;
  // rad, bound on |phi| of the kinematic bicycle, in (0, pi/2). 0.7 (40 degrees) is the most a
  // passenger car's inner front wheel locks (38-40 degrees), and what SUMO's own junctions need:
  // netconvert rounds corners with a 4 m radius (default.junctions.radius), and the lane centre
  // of a right turn bends at about 4 m, which the default passenger (3 m wheelbase) drives at
  // 0.64-0.69 rad. At 0.6 (4.4 m) idm's plans through every such turn of the generated family
  // were `soft` (0.35-0.55 m off the lane centre, 180 of its 185 non-ok decisions).
  double steer_max = 0.7;
  double wheelbase = 3.0;  // m, bicycle wheelbase L used for phi (kWheelbasePerLength * length)
  // m/s, >= 0: below it the ego creeps: its heading may turn as fast as at creep_speed, and a
  // plan that starts slower leaves along its heading (see the top of the file).
  double creep_speed = 1.0;

  // Limits of a SUMO vType: accel, decel, emergencyDecel (m/s^2), length (m), maxSpeed (m/s)
  // and the car-following imperfection sigma (Krauss; libsumo's vehicletype.getImperfection,
  // 0.5 by default, in [0, 1]), as libsumo's vehicletype getters return them. accel becomes
  // accel * (1 + kKnotAccelPerSigma * sigma); an emergencyDecel below decel (SUMO warns about
  // it, and its drivers still brake at decel) is raised to decel; lat_accel =
  // emergency_decel; wheelbase = kWheelbasePerLength * length; steer_max and creep_speed keep
  // their defaults. The values are not checked here: validate() does.
  static Limits from_vtype(double accel, double decel, double emergency_decel, double length,
                           double max_speed, double sigma = 0.5);

  // 1/m, the tightest path curvature the bicycle can steer: tan(steer_max) / wheelbase.
  double max_curvature() const;

  // Empty when valid, else "limits.<field>: why".
  std::string validate() const;
};

// The worst values over the knots t_1 .. t_M of a trajectory (t = 0 excluded).
struct KnotReport {
  double max_speed = 0.0;      // m/s
  double max_accel = 0.0;      // m/s^2, >= 0, the largest longitudinal acceleration
  double max_decel = 0.0;      // m/s^2, >= 0, the largest longitudinal deceleration
  double max_lat_accel = 0.0;  // m/s^2, |v x a| / |v|
  // tan of the steering angle that the heading's turn takes: L |theta'| / max(|v|, creep) at
  // the knots and L |dtheta| / max(arc, creep * T) over the pieces, tan|phi| of the bicycle at
  // and above creep_speed (max_steer() is the angle)
  double max_steer_tan = 0.0;
  double max_reverse = 0.0;    // m/s, >= 0, the largest speed of a knot that moves backwards

  // Adds one knot with velocity v (m/s) and acceleration a (m/s^2). `heading` (rad) is the
  // heading of the knot before (the held heading, as in flat_state, when that one stood
  // still): backwards is measured against it, and so is a_long when |v| < kStandstillSpeed.
  void add(const Eigen::Vector2d& v, const Eigen::Vector2d& a, double heading,
           const Limits& limits);
  // Adds `piece`, which starts with the unit heading vector `heading`: the turn of the heading
  // over the piece (its arc length and the headings at its ends, held where the speed is below
  // kStandstillSpeed) and the knot at its end; returns the heading at its end (for the next piece).
  Eigen::Vector2d add(const Piece& piece, const Eigen::Vector2d& heading, const Limits& limits);
  double max_steer() const;  // rad, atan(max_steer_tan)
  bool within(const Limits& limits) const;
  // A bound that the knots break: its name (speed, accel, decel, lat_accel, steer, reverse), the
  // worst value and the bound.
  struct Bound {
    const char* name;
    double value;
    double bound;
  };
  std::vector<Bound> broken(const Limits& limits) const;
  // The names of the broken bounds, space-separated, with the values ("lat_accel 12.3 > 9",
  // "reverse 0.02 > 0"), or "" when within(limits).
  std::string violations(const Limits& limits) const;
};

// Checks the knots of `trajectory` (its piece ends) against `limits`.
KnotReport check_knots(const Trajectory& trajectory, const Limits& limits);

}  // namespace bevsim::planner
