#include "planner/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <cstdlib>
#include <sstream>

namespace bevsim::planner {
namespace {

// m: waypoints this close to each other are a rest (a wait or a stop, see Planner::plan): at a
// SUMO stop the positions repeat exactly, and 2 mm per 0.1 s tick is 0.02 m/s. Larger, it would
// take the last creeping steps of a stop (0.2 m/s moves 2 cm a tick) for rest.
constexpr double kStopRadius = 0.002;
// m/s^2: a standing ego with a smaller (given) start acceleration can wait.
constexpr double kRestAccel = 0.05;

bool finite(const Eigen::Vector2d& v) { return v.allFinite(); }

std::string indexed(const char* field, size_t i, const char* why) {
  std::ostringstream out;
  out << field << "[" << i << "]: " << why;
  return out.str();
}

// How many of the last nodes the end velocity is fitted to (end_velocity).
constexpr int kEndFitNodes = 6;

// The velocity at the last of `n` >= 2 nodes, where node(i) is the position of node i and
// gap(i) the time from node i to node i + 1: the derivative at the end of the least-squares
// quadratic through the last min(n, kEndFitNodes) nodes, or the last difference for n = 2.
// Exact for motion at constant acceleration, and through 3 nodes it is the interpolating
// quadratic. More than 3 nodes keep one corner of a lane polyline (where SUMO's positions turn
// by up to 22 degrees in a step) from setting the end direction, which the solution must meet
// exactly.
template <class Node, class Gap>
Eigen::Vector2d end_velocity(int n, const Node& node, const Gap& gap) {
  if (n == 2) return (node(1) - node(0)) / gap(0);
  const int first = std::max(0, n - kEndFitNodes);
  const double span = [&] {
    double t = 0.0;
    for (int i = first; i + 1 < n; ++i) t += gap(i);
    return t;
  }();
  // Times in units of the span, ending at 0: the normal equations stay well conditioned.
  double S[5] = {0, 0, 0, 0, 0};
  Eigen::Vector2d Y[3] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  double t = 0.0;
  for (int i = n - 1; i >= first; --i) {
    const Eigen::Vector2d y = node(i);
    double power = 1.0;
    for (int k = 0; k < 5; ++k) {
      if (k < 3) Y[k] += power * y;
      S[k] += power;
      power *= t;
    }
    if (i > first) t -= gap(i - 1) / span;
  }
  // Cramer's rule for c1 of c0 + c1 t + c2 t^2 in [[S0 S1 S2] [S1 S2 S3] [S2 S3 S4]] c = Y.
  const double det = S[0] * (S[2] * S[4] - S[3] * S[3]) - S[1] * (S[1] * S[4] - S[3] * S[2]) +
                     S[2] * (S[1] * S[3] - S[2] * S[2]);
  const Eigen::Vector2d c1 = (-Y[0] * (S[1] * S[4] - S[2] * S[3]) + Y[1] * (S[0] * S[4] - S[2] * S[2]) -
                              Y[2] * (S[0] * S[3] - S[1] * S[2])) /
                             det;
  return c1 / span;
}

}  // namespace

std::string validate(const PlanRequest& request) {
  const size_t m = request.waypoints.size();
  if (m < 1) return "waypoints: need at least 1 waypoint";
  if (!finite(request.p0)) return "p0: not finite";
  if (!finite(request.v0)) return "v0: not finite";
  // Bounds far beyond any road vehicle, so that a typo cannot ask for 10^300 samples.
  constexpr double kMaxSpeed = 1000.0, kMaxCoordinate = 1e8, kMaxPieceS = 3600.0;
  if (request.v0.norm() > kMaxSpeed) return "v0: faster than 1000 m/s";
  if (request.p0.cwiseAbs().maxCoeff() > kMaxCoordinate) return "p0: farther than 1e8 m from the origin";
  if (request.a0 && !finite(*request.a0)) return "a0: not finite";
  if (request.theta0 && !std::isfinite(*request.theta0)) return "theta0: not finite";
  if (request.v_final && !finite(*request.v_final)) return "v_final: not finite";
  if (request.a_final && !finite(*request.a_final)) return "a_final: not finite";
  // Accelerations far beyond any vehicle's (10^4 m/s^2 is a thousand g).
  constexpr double kMaxAccel = 1e4;
  if (request.v_final && request.v_final->norm() > kMaxSpeed) return "v_final: faster than 1000 m/s";
  if (request.a0 && request.a0->norm() > kMaxAccel) return "a0: beyond 1e4 m/s^2";
  if (request.a_final && request.a_final->norm() > kMaxAccel) return "a_final: beyond 1e4 m/s^2";
  for (size_t i = 0; i < m; ++i) {
    if (!finite(request.waypoints[i])) return indexed("waypoints", i, "not finite");
    if (request.waypoints[i].cwiseAbs().maxCoeff() > kMaxCoordinate)
      return indexed("waypoints", i, "farther than 1e8 m from the origin");
  }
  if (request.durations.empty()) {
    if (!std::isfinite(request.dt_s) || !(request.dt_s > 0.0) || request.dt_s > kMaxPieceS)
      return "dt_s: must be finite, > 0 and at most 3600 s";
  } else {
    if (request.durations.size() != m) {
      std::ostringstream out;
      out << "durations: " << request.durations.size() << " values for " << m << " waypoints";
      return out.str();
    }
    for (size_t i = 0; i < m; ++i) {
      const double T = request.durations[i];
      if (!std::isfinite(T) || !(T > 0.0) || T > kMaxPieceS)
        return indexed("durations", i, "must be finite, > 0 and at most 3600 s");
    }
  }
  if (std::string why = request.limits.validate(); !why.empty()) return why;
  const FallbackOptions& fb = request.fallback;
  if (!std::isfinite(fb.waypoint_tolerance) || !(fb.waypoint_tolerance >= 0.0))
    return "fallback.waypoint_tolerance: must be finite and >= 0";
  for (size_t i = 0; i < fb.soft_weights.size(); ++i) {
    const double w = fb.soft_weights[i];
    if (!std::isfinite(w) || !(w > 0.0))
      return indexed("fallback.soft_weights", i, "must be finite and > 0");
  }
  for (size_t i = 0; i < fb.stretch_factors.size(); ++i) {
    const double f = fb.stretch_factors[i];
    if (!std::isfinite(f) || !(f > 1.0))
      return indexed("fallback.stretch_factors", i, "must be finite and > 1");
  }
  return "";
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::ok:
      return "ok";
    case PlanStatus::soft:
      return "soft";
    case PlanStatus::stretched:
      return "stretched";
    case PlanStatus::infeasible:
      return "infeasible";
    case PlanStatus::invalid_input:
      return "invalid_input";
  }
  return "unknown";
}

Eigen::Vector2d estimate_final_velocity(const std::vector<Eigen::Vector2d>& positions,
                                        const std::vector<double>& durations) {
  const size_t n = positions.size();
  if (n < 2 || durations.size() + 1 < n) return Eigen::Vector2d::Zero();
  return end_velocity(
      static_cast<int>(n), [&](int i) { return positions[i]; }, [&](int i) { return durations[i]; });
}

void make_problem(const PlanRequest& request, double time_scale, MinJerkProblem* problem) {
  const size_t m = request.waypoints.size();
  problem->p0 = request.p0;
  problem->v0 = request.v0;
  problem->a0 = request.a0;
  problem->a_final = request.a_final;
  problem->soft_weight = 0.0;
  problem->free_v_final = false;
  problem->depart_heading.reset();
  problem->waypoints = request.waypoints;  // copy-assignment reuses the capacity
  if (request.durations.empty()) {
    problem->durations.assign(m, request.dt_s * time_scale);
  } else {
    problem->durations = request.durations;
    for (double& T : problem->durations) T *= time_scale;
  }
  if (request.v_final) {
    problem->v_final = *request.v_final;
    return;
  }
  // The nodes are p0 and the waypoints; gap(i) is the duration from node i to node i + 1.
  const std::vector<double>& T = problem->durations;
  const std::vector<Eigen::Vector2d>& w = request.waypoints;
  problem->v_final = end_velocity(
      static_cast<int>(m) + 1, [&](int i) { return i == 0 ? request.p0 : w[i - 1]; },
      [&](int i) { return T[i]; });
}

MinJerkProblem make_problem(const PlanRequest& request, double time_scale) {
  MinJerkProblem problem;
  make_problem(request, time_scale, &problem);
  return problem;
}

Trajectory braking_trajectory(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, double decel,
                              double horizon_s, double theta0, double wheelbase_m) {
  std::vector<Piece> pieces;
  const double speed = v0.norm();
  const double horizon = std::max(horizon_s, 1e-3);
  Piece rest;
  if (speed < kStandstillSpeed || !(decel > 0.0)) {
    rest.duration = horizon;
    rest.coeffs.col(0) = p0;
    pieces.push_back(rest);
    return Trajectory(std::move(pieces), theta0, wheelbase_m);
  }
  // p(t) = p0 + v0 t - decel/2 * d t^2 until the stop at t = speed/decel, then rest there.
  const Eigen::Vector2d dir = v0 / speed;
  const double t_stop = speed / decel;
  Piece brake;
  brake.duration = t_stop;
  brake.coeffs.col(0) = p0;
  brake.coeffs.col(1) = v0;
  brake.coeffs.col(2) = -0.5 * decel * dir;
  pieces.push_back(brake);
  if (horizon > t_stop * (1.0 + 1e-9)) {
    rest.duration = horizon - t_stop;
    rest.coeffs.col(0) = p0 + dir * (0.5 * speed * speed / decel);
    pieces.push_back(rest);
  }
  return Trajectory(std::move(pieces), std::atan2(v0.y(), v0.x()), wheelbase_m);
}

PlanResult plan(const PlanRequest& request) { return Planner().plan(request); }

namespace {

int severity(PlanStatus status) {
  switch (status) {
    case PlanStatus::ok: return 0;
    case PlanStatus::soft: return 1;
    case PlanStatus::stretched: return 2;
    case PlanStatus::infeasible: return 3;
    case PlanStatus::invalid_input: return 4;
  }
  return 4;
}

// The waypoints [begin, end) of `request`, with their durations.
PlanRequest waypoint_slice(const PlanRequest& request, std::size_t begin, std::size_t end) {
  PlanRequest part;
  part.limits = request.limits;
  part.fallback = request.fallback;
  part.dt_s = request.dt_s;
  part.waypoints.assign(request.waypoints.begin() + begin, request.waypoints.begin() + end);
  if (!request.durations.empty())
    part.durations.assign(request.durations.begin() + begin, request.durations.begin() + end);
  return part;
}

// Waypoints in a halt: three, 0.2 s at rest. Two within kStopRadius of each other are also a
// creep at up to 0.02 m/s (idm's last metres to a stop), which a split would make jerky.
constexpr int kHaltWaypoints = 3;

// A rest between moving waypoints: the first run [s, e] (e >= s + kHaltWaypoints - 1) of
// waypoints within `radius` of w[s] that moving waypoints follow, and that does not start the
// request (a wait, which plan_between_rests handles). Returns e, or -1 when there is none.
int halt_end(const PlanRequest& request, double radius) {
  const std::vector<Eigen::Vector2d>& w = request.waypoints;
  const int M = static_cast<int>(w.size());
  int s = 0;
  while (s < M && (w[s] - request.p0).norm() <= radius) ++s;  // a wait at the start
  for (; s + 1 < M; ++s) {
    int e = s;
    while (e + 1 < M && (w[e + 1] - w[s]).norm() <= radius) ++e;
    if (e + 1 == M) return -1;  // a run that reaches the end is a stop
    if (e - s + 1 >= kHaltWaypoints) return e;
  }
  return -1;
}

}  // namespace

PlanResult Planner::plan(const PlanRequest& request) {
  PlanResult result;
  result.error = validate(request);
  if (!result.error.empty()) return result;
  const int e = halt_end(request, std::min(kStopRadius, request.fallback.waypoint_tolerance));
  if (e < 0 || std::getenv("NOHALT")) return plan_between_rests(request);

  // A halt: stop at the rest, then leave it.
  PlanRequest to_rest = waypoint_slice(request, 0, e + 1);
  to_rest.p0 = request.p0;
  to_rest.v0 = request.v0;
  to_rest.a0 = request.a0;
  to_rest.theta0 = request.theta0;
  to_rest.v_final = Eigen::Vector2d::Zero();
  PlanResult first = plan_between_rests(to_rest);
  const double horizon = request.durations.empty()
                             ? request.dt_s * static_cast<double>(request.waypoints.size())
                             : std::accumulate(request.durations.begin(), request.durations.end(), 0.0);
  std::vector<Piece> pieces = first.trajectory.pieces();
  const Eigen::Vector2d rest = first.trajectory.position(first.trajectory.duration());
  const double rest_theta = first.trajectory.evaluate(first.trajectory.duration()).theta;
  if (first.status == PlanStatus::infeasible) {
    // The braking fallback, standing for the rest of the horizon.
    Piece standing;
    standing.duration = std::max(horizon - first.trajectory.duration(), 1e-3);
    standing.coeffs.col(0) = rest;
    pieces.push_back(standing);
    first.trajectory = Trajectory(std::move(pieces), first.trajectory.initial_theta(), request.limits.wheelbase);
    first.cost = first.trajectory.jerk_cost();
    return first;
  }
  PlanRequest leave = waypoint_slice(request, e + 1, request.waypoints.size());
  leave.p0 = rest;
  leave.a0 = Eigen::Vector2d::Zero();
  leave.theta0 = rest_theta;
  leave.v_final = request.v_final;
  leave.a_final = request.a_final;
  PlanResult second = plan(leave);  // it may halt again
  const std::vector<Piece>& after = second.trajectory.pieces();
  pieces.insert(pieces.end(), after.begin(), after.end());
  PlanResult& worse = severity(second.status) > severity(first.status) ? second : first;
  result.status = worse.status;
  result.soft_weight = worse.soft_weight;
  result.time_scale = worse.time_scale;
  result.free_end = worse.free_end;
  result.hard_knots = worse.hard_knots;
  result.trajectory = Trajectory(std::move(pieces), first.trajectory.initial_theta(), request.limits.wheelbase);
  result.cost = first.cost + second.cost;
  result.max_deviation = std::max(first.max_deviation, second.max_deviation);
  result.solves = first.solves + second.solves;
  return result;
}

PlanResult Planner::plan_between_rests(const PlanRequest& request) {
  PlanResult result;

  const Limits& limits = request.limits;
  const FallbackOptions& fallback = request.fallback;
  const int M = static_cast<int>(request.waypoints.size());
  const std::vector<Eigen::Vector2d>& w = request.waypoints;
  auto duration = [&](int i) { return request.durations.empty() ? request.dt_s : request.durations[i]; };
  double horizon = 0.0;
  for (int i = 0; i < M; ++i) horizon += duration(i);
  const double speed0 = request.v0.norm();
  const double theta0 = request.theta0           ? *request.theta0
                        : speed0 >= kStandstillSpeed ? std::atan2(request.v0.y(), request.v0.x())
                                                     : 0.0;

  // Rests, where the waypoints repeat (to within kStopRadius, and the tolerance): a quintic
  // through repeated points rings, rolls backwards and turns the pose round, so a rest is a
  // standing piece instead and the min-jerk part runs between the rests.
  //  - A wait: the ego stands (and does not accelerate), and the first `first` waypoints stay
  //    at p0. The min-jerk part starts from rest after them, as a departure.
  //  - A stop: the waypoints from `stop` on stay at the last one, and the request does not ask
  //    for motion at the end. The min-jerk part ends at rest at the last waypoint.
  const double radius = std::min(kStopRadius, fallback.waypoint_tolerance);
  int first = 0;
  const bool may_wait = speed0 < kStandstillSpeed && (!request.a0 || request.a0->norm() < kRestAccel);
  if (may_wait) {
    while (first < M && (w[first] - request.p0).norm() <= radius) ++first;
  }
  if (first == M) {
    // Standing, and asked to stand: nothing to solve.
    Piece rest;
    rest.duration = horizon;
    rest.coeffs.col(0) = request.p0;
    result.status = PlanStatus::ok;
    result.trajectory = Trajectory({rest}, theta0, limits.wheelbase);
    for (int i = 0; i < M; ++i)
      result.max_deviation = std::max(result.max_deviation, (w[i] - request.p0).norm());
    return result;
  }
  int stop = M - 1;
  const bool may_stop = (!request.v_final || request.v_final->norm() < kStandstillSpeed) &&
                        (!request.a_final || request.a_final->norm() == 0.0);
  if (may_stop) {
    while (stop > first && (w[stop - 1] - w[M - 1]).norm() <= radius) --stop;
  }
  const bool waits = first > 0;
  const bool stops = stop < M - 1;
  const int pieces = stop - first + 1;  // of the min-jerk part
  const bool departure = speed0 < limits.creep_speed && pieces >= 2;
  // The start acceleration: free after a wait (like any other knot's), and along the heading for
  // a departure.
  const bool a0_fixed = request.a0.has_value() && !waits;
  Eigen::Vector2d a0 = a0_fixed ? *request.a0 : Eigen::Vector2d::Zero();
  if (departure && a0_fixed) {
    const Eigen::Vector2d heading(std::cos(theta0), std::sin(theta0));
    a0 = heading * heading.dot(a0);
  }
  // The deviation of the waypoints that the rests move onto p0 or the last waypoint.
  double rest_deviation = 0.0;
  for (int i = 0; i < first; ++i) rest_deviation = std::max(rest_deviation, (w[i] - request.p0).norm());
  for (int i = stop; i < M; ++i) rest_deviation = std::max(rest_deviation, (w[i] - w[M - 1]).norm());

  // The problem at one time scale, with the rests cut off; the rungs at that scale then change
  // only its soft weight.
  double time_scale = 1.0;
  double wait = 0.0;
  auto prepare = [&](double scale) {
    time_scale = scale;
    make_problem(request, time_scale, &problem_);
    wait = 0.0;
    if (waits) {
      for (int i = 0; i < first; ++i) wait += problem_.durations[i];
      problem_.waypoints.erase(problem_.waypoints.begin(), problem_.waypoints.begin() + first);
      problem_.durations.erase(problem_.durations.begin(), problem_.durations.begin() + first);
      problem_.v0.setZero();
    }
    if (stops) {
      problem_.waypoints.resize(pieces);
      problem_.waypoints.back() = w[M - 1];  // stop at the last waypoint, which is hard
      problem_.durations.resize(pieces);
      // At rest at the end, with the acceleration free: SUMO's drivers brake at up to decel
      // until the last step, and a zero end acceleration would have to undershoot and roll back.
      problem_.v_final.setZero();
      problem_.a_final.reset();
    }
    if (a0_fixed)
      problem_.a0 = a0;
    else
      problem_.a0.reset();
    if (departure) problem_.depart_heading = theta0;
  };
  // One rung of the ladder at the prepared time scale: solve, check the knots (from the
  // coefficients, without building a Trajectory), and keep the result when it is feasible.
  auto attempt = [&](double soft_weight, bool at_first_rung) {
    problem_.soft_weight = soft_weight;
    ++result.solves;
    if (!solver_.solve(problem_)) return false;
    KnotReport knots;
    Eigen::Vector2d heading(std::cos(theta0), std::sin(theta0));
    double deviation = rest_deviation;
    for (int i = 0; i < pieces; ++i) {
      heading = knots.add(Piece{problem_.durations[i], solver_.coeffs(i)}, heading, limits);
      // The knot position is where piece i+1 starts (the end of the last piece is hard).
      if (i + 1 < pieces) {
        const Eigen::Vector2d knot = solver_.coeffs(i + 1).col(0);
        deviation = std::max(deviation, (knot - problem_.waypoints[i]).norm());
      }
    }
    if (at_first_rung) result.hard_knots = knots;
    if (!knots.within(limits)) return false;
    std::vector<Piece> out(pieces + (waits ? 1 : 0) + (stops ? 1 : 0));
    int k = 0;
    if (waits) {
      out[k].duration = wait;
      out[k++].coeffs.col(0) = request.p0;
    }
    double moving = 0.0;
    for (int i = 0; i < pieces; ++i) {
      out[k++] = Piece{problem_.durations[i], solver_.coeffs(i)};
      moving += problem_.durations[i];
    }
    if (stops) {
      out[k].duration = std::max(horizon * time_scale - wait - moving, 1e-3);
      out[k].coeffs.col(0) = w[M - 1];
    }
    result.trajectory = Trajectory(std::move(out), theta0, limits.wheelbase);
    result.cost = solver_.jerk_cost();
    result.soft_weight = soft_weight;
    result.time_scale = time_scale;
    result.max_deviation = deviation;
    return true;
  };

  // (1) Hard waypoints.
  prepare(1.0);
  if (attempt(0.0, true)) {
    result.status = PlanStatus::ok;
    return result;
  }
  // (2) Soft waypoints, largest weight (smallest deviation) first; then, when the end velocity
  // was only estimated and the plan does not end at rest, the same with the end velocity free.
  const bool may_free_end = !request.v_final && !stops;
  for (bool free_end : {false, true}) {
    if (free_end && !may_free_end) break;
    problem_.free_v_final = free_end;
    for (double weight : fallback.soft_weights) {
      if (attempt(weight, false)) {
        result.status =
            result.max_deviation <= fallback.waypoint_tolerance ? PlanStatus::ok : PlanStatus::soft;
        result.free_end = free_end;
        return result;
      }
    }
  }
  problem_.free_v_final = false;
  // (3) Stretched durations.
  for (double f : fallback.stretch_factors) {
    prepare(f);
    bool found = attempt(0.0, false);
    for (size_t k = 0; !found && k < fallback.soft_weights.size(); ++k) found = attempt(fallback.soft_weights[k], false);
    if (found) {
      result.status = PlanStatus::stretched;
      return result;
    }
  }

  // (4) Nothing met the limits: stop straight ahead over at least the horizon, at decel, or
  // harder (up to emergency_decel) when the waypoints come to rest sooner: a policy that brakes
  // for an obstacle is not overruled by a longer stop.
  result.status = PlanStatus::infeasible;
  double decel = limits.decel;
  if (stops && speed0 >= kStandstillSpeed) {
    const double to_rest = (request.v0 / speed0).dot(w[M - 1] - request.p0);
    decel = std::clamp(speed0 * speed0 / (2.0 * std::max(to_rest, 1e-3)), limits.decel, limits.emergency_decel);
  }
  result.trajectory = braking_trajectory(request.p0, request.v0, decel, horizon, theta0, limits.wheelbase);
  result.cost = result.trajectory.jerk_cost();
  result.soft_weight = 0.0;
  result.time_scale = 1.0;
  result.max_deviation = std::numeric_limits<double>::infinity();
  return result;
}

}  // namespace bevsim::planner
