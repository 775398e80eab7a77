// bevsim_planner's public entry: waypoints in, a dynamically feasible (or flagged) min-jerk
// trajectory out. Pure math on Eigen; no I/O and nothing from sim/.
//
// plan() solves the min-jerk problem of planner/min_jerk.hpp, then checks the limits of
// planner/limits.hpp at the knots (the ends of the pieces; t = 0 is the ego's current state and
// is not checked). It climbs a ladder of attempts and reports the rung that it used:
//   ok          (1) the hard-waypoint solution meets every limit, or (2) a soft-waypoint one
//               (interior waypoints soft, weights tried from the largest, the end position and
//               velocity hard) meets them and passes within fallback.waypoint_tolerance of every
//               waypoint: it is the request, up to what a tracking controller absorbs;
//   soft        (2) the first soft solution that meets the limits passes farther than that;
//               when none meets them and the end velocity was estimated (v_final empty, and no
//               stop), the soft weights are tried again with the end velocity free: a horizon
//               that ends inside a turn tighter than the car steers (SUMO's grids turn right on
//               radii of about 4 m, close to the default passenger's tightest, 3.6 m) fixes an end
//               pose that no feasible path reaches, while the path that ends a little wider is
//               one a car drives (the ego replans long before it gets there);
//   stretched   (3) all durations scaled by a factor > 1 (smallest first), hard waypoints, then
//               soft ones at that factor; the trajectory then lasts longer than requested;
//   infeasible  (4) nothing met the limits: a straight stop along the initial velocity at
//               limits.decel, then standing still (waypoints ignored); when the waypoints come
//               to rest (a stop, below) sooner than that stop would, it brakes harder, up to
//               limits.emergency_decel, to stop where they do;
//   invalid_input  the request failed validate(); `error` says why and nothing else is valid.
// Why an `ok` may smooth: the waypoints of SUMO's own drivers are positions of a model that
// moves in straight 0.1 s steps (Euler) along lane polylines, so their velocity jumps at every
// step and kinks at every polyline vertex (a junction's lane has 5 points); the quintic through
// them exactly swings at the step rate and breaks the limits of the very vType that drove
// them. Cutting the polyline's corners by centimetres removes that and nothing else.
//
// Rests: waypoints that repeat (to within 2 mm, and the tolerance) are a rest, and a quintic
// through repeated points rings, rolls backwards (the pose turns round) and rolls on past a stop
// line. So the min-jerk part runs between the rests and standing pieces cover them:
//   wait  the ego stands (|v0| < kStandstillSpeed, a0 below 0.05 m/s^2 or free) and the first
//         waypoints stay at p0: it stands there, then leaves from rest (a departure);
//   stop  the waypoints from some index on stay at the last one, and the request asks for no
//         motion at the end (v_final and a_final empty or zero): the min-jerk part ends at rest
//         on the last waypoint (free end acceleration: drivers brake until the last step),
//         then it stands there;
//   all   standing and asked to stand: a single standing piece, nothing solved (solves 0).
//   halt  waypoints that repeat between moving ones (a stop and go within the horizon: a red
//         light that turns green, a queue that moves on): the request is split there into a
//         plan that stops at the rest and one that leaves from it (a wait, then a departure
//         along the heading it stopped with), joined into one trajectory. Its status is the
//         worse of the two (ok < soft < stretched < infeasible); max_deviation, cost and solves
//         cover both, soft_weight, time_scale, free_end and hard_knots are those of the part
//         that set the status. When the part up to the rest is infeasible, the plan is its
//         braking fallback (which stops at the rest, up to emergency_decel), then standing.
//
// Departure: when the min-jerk part starts slower than limits.creep_speed (and has >= 2
// pieces), it is a departure along theta0 (MinJerkProblem::depart_heading): across the
// heading, the start has no acceleration and no jerk, so the trajectory leaves along the
// heading instead of towards the first waypoint's lateral noise; a given a0 keeps only its
// component along the heading.
//
// Frame-agnostic: the runner passes world coordinates (m, m/s, rad).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "planner/limits.hpp"
#include "planner/min_jerk.hpp"
#include "planner/trajectory.hpp"

namespace bevsim::planner {

// The fallback ladders of plan(), each tried in order.
struct FallbackOptions {
  // m, >= 0: how far (at its knots) a smoothed trajectory may pass from the waypoints and still
  // count as `ok`. SUMO draws a junction's lanes as polylines of 5 points (netconvert's
  // --junctions.internal-link-detail), and the smooth path through such a 90 degree turn
  // passes up to R (1 - cos(pi/16)) ~ 2% of its radius R from the corners: 0.2 m at R = 10 m.
  // Rests (waypoints that repeat to within 2 mm, see plan()) use the smaller of the two.
  double waypoint_tolerance = 0.2;
  // 1/s^5, the soft-waypoint weights of rung (2), largest first. With 0.1 s pieces, 1e5 smooths
  // a kink over ~0.2 s, 1e3 over ~0.4 s and 0.01 over ~2 s.
  std::vector<double> soft_weights = {1e5, 1e4, 1e3, 1e2, 1e1, 1.0, 0.1, 0.01};
  // Dimensionless factors (> 1) applied to every duration in rung (3), smallest first.
  std::vector<double> stretch_factors = {1.25, 1.5, 2.0, 3.0, 4.0};
};

struct PlanRequest {
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero();  // m, the ego's current position (t = 0)
  Eigen::Vector2d v0 = Eigen::Vector2d::Zero();  // m/s, the ego's current velocity
  std::optional<Eigen::Vector2d> a0;  // m/s^2; when given the start acceleration is fixed to it
                                      // (replanning), else it is free
  // rad, the ego's heading: held while the trajectory stands still and the direction of a
  // departure; when empty, atan2(v0) if the ego moves, else 0.
  std::optional<double> theta0;
  std::vector<Eigen::Vector2d> waypoints;  // m, >= 1; [i] is the position at the end of piece i
  std::vector<double> durations;  // s, one per waypoint (> 0); empty: every piece lasts dt_s
  double dt_s = 0.1;              // s, the piece duration when `durations` is empty
  // m/s, the velocity at the last waypoint; when empty it is estimated from the last six
  // positions (p0 counts) by estimate_final_velocity (exact for motion with constant
  // acceleration).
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
  bool free_end = false;     // the end velocity was left free (rung 2, see above)
  // m, the largest distance from the trajectory at the end of piece i (at the stretched time
  // when stretched) to waypoints[i]: ~0 for hard waypoints, <= fallback.waypoint_tolerance for
  // any `ok`; infinite when infeasible (the waypoints are ignored).
  double max_deviation = 0.0;
  // The knots of the first attempt, the hard-waypoint solution: what made the plan leave
  // rung (1) (see KnotReport::violations); all zero when that solve failed, nothing was
  // solved (standing) or the request was invalid.
  KnotReport hard_knots;
  int solves = 0;     // min-jerk solves (1 when the hard waypoints were ok, 0 when standing)
  std::string error;  // why, when status is invalid_input

  bool valid() const { return status != PlanStatus::invalid_input; }
};

PlanResult plan(const PlanRequest& request);

// plan() with a solver kept between calls, so that replanning every tick reuses its buffers and,
// while the durations do not change, its factorisation (the closed-loop runner should keep one
// per ego). Only the returned trajectory is allocated: the solves and the knot checks are not.
// Not thread-safe: one Planner per thread.
class Planner {
 public:
  PlanResult plan(const PlanRequest& request);

 private:
  // plan() of a valid request that has no rest between moving waypoints.
  PlanResult plan_between_rests(const PlanRequest& request);

  MinJerkSolver solver_;
  MinJerkProblem problem_;  // the attempt being solved, rebuilt in place
};

// The min-jerk problem of `request` with every duration multiplied by time_scale (v_final is
// re-estimated from the scaled durations when it is not given). Interior waypoints are hard and
// there is no departure: plan() sets those per attempt. The request must be valid.
MinJerkProblem make_problem(const PlanRequest& request, double time_scale = 1.0);
// The same, into `problem`, reusing its storage.
void make_problem(const PlanRequest& request, double time_scale, MinJerkProblem* problem);

// Velocity at the last of `positions` (m) whose time gaps are `durations` (s,
// durations[i] = time from positions[i] to positions[i+1]): the derivative at the end of the
// least-squares quadratic through the last six points (through three it interpolates them), or
// the last difference when there are only two. Exact for motion with constant acceleration; the
// six points keep one corner of a lane polyline, where SUMO's step turns by up to 22 degrees,
// from setting the direction that the solution must end in.
Eigen::Vector2d estimate_final_velocity(const std::vector<Eigen::Vector2d>& positions,
                                        const std::vector<double>& durations);

// A straight stop from (p0, v0) at deceleration `decel` (m/s^2, > 0) that then stands still,
// lasting at least `horizon_s`. Standing still from the start when |v0| is below
// kStandstillSpeed.
Trajectory braking_trajectory(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, double decel,
                              double horizon_s, double theta0, double wheelbase_m);

}  // namespace bevsim::planner
