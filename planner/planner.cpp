#include "planner/planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bevsim::planner {
namespace {

// Relative slack of the knot checks, so that a solution exactly on a limit passes.
constexpr double kLimitSlack = 1e-9;

bool finite(const Eigen::Vector2d& v) { return v.allFinite(); }

std::string indexed(const char* field, size_t i, const char* why) {
  std::ostringstream out;
  out << field << "[" << i << "]: " << why;
  return out.str();
}

}  // namespace

std::string Limits::validate() const {
  if (!std::isfinite(v_max) || !(v_max > 0.0)) return "limits.v_max: must be finite and > 0";
  if (!std::isfinite(a_max) || !(a_max > 0.0)) return "limits.a_max: must be finite and > 0";
  if (!std::isfinite(steer_max) || !(steer_max > 0.0) || !(steer_max < M_PI / 2))
    return "limits.steer_max: must be in (0, pi/2)";
  if (!std::isfinite(wheelbase) || !(wheelbase > 0.0))
    return "limits.wheelbase: must be finite and > 0";
  return "";
}

std::string validate(const PlanRequest& request) {
  const size_t m = request.waypoints.size();
  if (m < 1) return "waypoints: need at least 1 waypoint";
  if (!finite(request.p0)) return "p0: not finite";
  if (!finite(request.v0)) return "v0: not finite";
  if (request.a0 && !finite(*request.a0)) return "a0: not finite";
  if (request.theta0 && !std::isfinite(*request.theta0)) return "theta0: not finite";
  if (request.v_final && !finite(*request.v_final)) return "v_final: not finite";
  if (request.a_final && !finite(*request.a_final)) return "a_final: not finite";
  for (size_t i = 0; i < m; ++i) {
    if (!finite(request.waypoints[i])) return indexed("waypoints", i, "not finite");
  }
  if (request.durations.empty()) {
    if (!std::isfinite(request.dt_s) || !(request.dt_s > 0.0))
      return "dt_s: must be finite and > 0";
  } else {
    if (request.durations.size() != m) {
      std::ostringstream out;
      out << "durations: " << request.durations.size() << " values for " << m << " waypoints";
      return out.str();
    }
    for (size_t i = 0; i < m; ++i) {
      const double T = request.durations[i];
      if (!std::isfinite(T) || !(T > 0.0)) return indexed("durations", i, "must be finite and > 0");
    }
  }
  if (std::string why = request.limits.validate(); !why.empty()) return why;
  const FallbackOptions& fb = request.fallback;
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
  const Eigen::Vector2d& p2 = positions[n - 1];
  const Eigen::Vector2d& p1 = positions[n - 2];
  const double h1 = durations[n - 2];  // p1 -> p2
  if (n == 2) return (p2 - p1) / h1;
  const Eigen::Vector2d& p0 = positions[n - 3];
  const double h2 = durations[n - 3];  // p0 -> p1
  // Derivative at the last node of the quadratic through (t2 - h1 - h2, p0), (t2 - h1, p1), (t2,
  // p2).
  return p2 * ((2.0 * h1 + h2) / (h1 * (h1 + h2))) - p1 * ((h1 + h2) / (h1 * h2)) +
         p0 * (h1 / (h2 * (h1 + h2)));
}

MinJerkProblem make_problem(const PlanRequest& request, double time_scale) {
  MinJerkProblem problem;
  const size_t m = request.waypoints.size();
  problem.p0 = request.p0;
  problem.v0 = request.v0;
  problem.a0 = request.a0;
  problem.a_final = request.a_final;
  problem.waypoints = request.waypoints;
  problem.durations =
      request.durations.empty() ? std::vector<double>(m, request.dt_s) : request.durations;
  for (double& T : problem.durations) T *= time_scale;
  if (request.v_final) {
    problem.v_final = *request.v_final;
  } else {
    // The initial position is the node before the first waypoint.
    std::vector<Eigen::Vector2d> nodes;
    nodes.reserve(std::min<size_t>(m, 2) + 1);
    if (m < 3) nodes.push_back(request.p0);
    for (size_t i = m >= 3 ? m - 3 : 0; i < m; ++i) nodes.push_back(request.waypoints[i]);
    const std::vector<double> gaps(problem.durations.end() - (nodes.size() - 1),
                                   problem.durations.end());
    problem.v_final = estimate_final_velocity(nodes, gaps);
  }
  return problem;
}

bool KnotReport::within(const Limits& limits) const {
  return max_speed <= limits.v_max * (1.0 + kLimitSlack) &&
         max_accel <= limits.a_max * (1.0 + kLimitSlack) &&
         max_steer <= limits.steer_max * (1.0 + kLimitSlack);
}

KnotReport check_knots(const Trajectory& trajectory) {
  KnotReport report;
  FlatState state;
  for (const Piece& piece : trajectory.pieces()) {
    const double T = piece.duration;
    const Eigen::Vector2d acc = piece.acceleration(T);
    flat_state(piece.velocity(T), acc, piece.jerk(T), trajectory.wheelbase(), 0.0, &state);
    report.max_speed = std::max(report.max_speed, state.v);
    report.max_accel = std::max(report.max_accel, acc.norm());
    report.max_steer = std::max(report.max_steer, std::abs(state.phi));
  }
  return report;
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

PlanResult Planner::plan(const PlanRequest& request) {
  PlanResult result;
  result.error = validate(request);
  if (!result.error.empty()) return result;

  const Limits& limits = request.limits;
  const double theta0 = request.theta0 ? *request.theta0
                        : request.v0.norm() >= kStandstillSpeed
                            ? std::atan2(request.v0.y(), request.v0.x())
                            : 0.0;
  MinJerkSolver& solver = solver_;
  // One rung of the ladder: solve, check the knots, keep the result when it is feasible.
  auto attempt = [&](double time_scale, double soft_weight) {
    MinJerkProblem problem = make_problem(request, time_scale);
    problem.soft_weight = soft_weight;
    ++result.solves;
    if (!solver.solve(problem)) return false;
    Trajectory trajectory = solver.trajectory(theta0, limits.wheelbase);
    if (!check_knots(trajectory).within(limits)) return false;
    result.trajectory = std::move(trajectory);
    result.cost = solver.jerk_cost();
    result.soft_weight = soft_weight;
    result.time_scale = time_scale;
    return true;
  };

  if (attempt(1.0, 0.0)) {
    result.status = PlanStatus::ok;
    return result;
  }
  for (double w : request.fallback.soft_weights) {
    if (attempt(1.0, w)) {
      result.status = PlanStatus::soft;
      return result;
    }
  }
  for (double f : request.fallback.stretch_factors) {
    bool found = attempt(f, 0.0);
    for (size_t k = 0; !found && k < request.fallback.soft_weights.size(); ++k) {
      found = attempt(f, request.fallback.soft_weights[k]);
    }
    if (found) {
      result.status = PlanStatus::stretched;
      return result;
    }
  }

  // (3) Nothing met the limits: stop straight ahead within a_max over at least the horizon.
  double horizon = 0.0;
  if (request.durations.empty()) {
    horizon = request.dt_s * static_cast<double>(request.waypoints.size());
  } else {
    for (double T : request.durations) horizon += T;
  }
  result.status = PlanStatus::infeasible;
  result.trajectory =
      braking_trajectory(request.p0, request.v0, limits.a_max, horizon, theta0, limits.wheelbase);
  result.cost = result.trajectory.jerk_cost();
  result.soft_weight = 0.0;
  result.time_scale = 1.0;
  return result;
}

}  // namespace bevsim::planner
