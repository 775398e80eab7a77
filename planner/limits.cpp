#include "planner/limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace bevsim::planner {
namespace {

// Relative slack of the knot checks, so that a solution exactly on a limit passes.
constexpr double kLimitSlack = 1e-9;

bool positive(double x) { return std::isfinite(x) && x > 0.0; }

// `x` as the shortest text that reads back the same (up to 17 significant digits).
std::string number(double x) {
  std::ostringstream out;
  for (int digits = 1; digits <= 17; ++digits) {
    out.str("");
    out.precision(digits);
    out << x;
    if (!std::isfinite(x) || std::strtod(out.str().c_str(), nullptr) == x) break;
  }
  return out.str();
}

}  // namespace

Limits Limits::from_vtype(double accel, double decel, double emergency_decel, double length,
                          double max_speed, double sigma) {
  Limits limits;
  limits.v_max = max_speed;
  limits.accel = accel * (1.0 + kKnotAccelPerSigma * sigma);
  limits.decel = decel;
  limits.emergency_decel = std::max(emergency_decel, decel);
  limits.lat_accel = limits.emergency_decel;
  limits.wheelbase = kWheelbasePerLength * length;
  limits.creep_speed = std::min(limits.creep_speed, limits.v_max);  // a vType slower than a creep
  return limits;
}

double Limits::max_curvature() const { return std::tan(steer_max) / wheelbase; }

std::string Limits::validate() const {
  // No vehicle is faster than 1000 m/s or accelerates beyond 1e4 m/s^2 (plan bounds v0 and a0
  // the same way).
  if (!positive(v_max) || v_max > 1000.0) return "limits.v_max: must be in (0, 1000] m/s";
  if (!positive(accel) || accel > 1e4) return "limits.accel: must be in (0, 1e4] m/s^2";
  if (!positive(decel) || decel > 1e4) return "limits.decel: must be in (0, 1e4] m/s^2";
  if (!std::isfinite(emergency_decel) || !(emergency_decel >= decel) || emergency_decel > 1e4)
    return "limits.emergency_decel: must be >= limits.decel and at most 1e4 m/s^2 (it is " + number(emergency_decel) +
           ", limits.decel " + number(decel) + ")";
  if (!positive(lat_accel) || lat_accel > 1e4) return "limits.lat_accel: must be in (0, 1e4] m/s^2";
  if (!std::isfinite(steer_max) || !(steer_max > 0.0) || !(steer_max < M_PI / 2))
    return "limits.steer_max: must be in (0, pi/2)";
  if (!(wheelbase >= 0.1 && wheelbase <= 100.0)) return "limits.wheelbase: must be in [0.1, 100] m";
  if (!std::isfinite(creep_speed) || !(creep_speed >= 0.0) || creep_speed > v_max)
    return "limits.creep_speed: must be finite, >= 0 and at most limits.v_max (it is " + number(creep_speed) +
           ", limits.v_max " + number(v_max) + ")";
  return "";
}

namespace {

// The knot part of KnotReport::add, with the heading of the knot before as a unit vector.
void add_knot(KnotReport* report, const Eigen::Vector2d& v, const Eigen::Vector2d& a,
              const Eigen::Vector2d& before, const Limits& limits) {
  const double speed = v.norm();
  report->max_speed = std::max(report->max_speed, speed);
  double a_long = 0.0;
  if (speed >= kStandstillSpeed) {
    const double lat = std::abs(v.x() * a.y() - v.y() * a.x()) / speed;
    a_long = v.dot(a) / speed;
    report->max_lat_accel = std::max(report->max_lat_accel, lat);
    // The heading turns at lat / speed; the bicycle allows kappa_max * speed, and below
    // creep_speed kappa_max * creep_speed: tan(phi) = L * rate / max(v, creep).
    const double steer_tan = limits.wheelbase * (lat / speed) / std::max(speed, limits.creep_speed);
    report->max_steer_tan = std::max(report->max_steer_tan, steer_tan);
    if (v.dot(before) < 0.0) report->max_reverse = std::max(report->max_reverse, speed);
  } else {
    // At rest the acceleration is the start of a motion along the held heading (flat_state).
    a_long = a.dot(before);
  }
  report->max_accel = std::max(report->max_accel, a_long);
  report->max_decel = std::max(report->max_decel, -a_long);
}

// The piece part: the turn from `before` to `after` (unit vectors) over `arc` metres.
void add_turn(KnotReport* report, double duration, double arc, const Eigen::Vector2d& before,
              const Eigen::Vector2d& after, const Limits& limits) {
  const double cross = before.x() * after.y() - before.y() * after.x();
  if (cross == 0.0 && before.dot(after) >= 0.0) return;
  const double turn = std::abs(std::atan2(cross, before.dot(after)));
  const double steer_tan =
      limits.wheelbase * turn / std::max(arc, limits.creep_speed * duration);
  report->max_steer_tan = std::max(report->max_steer_tan, steer_tan);
}

Eigen::Vector2d unit(double angle) { return Eigen::Vector2d(std::cos(angle), std::sin(angle)); }

}  // namespace

void KnotReport::add(const Eigen::Vector2d& v, const Eigen::Vector2d& a, double heading,
                     const Limits& limits) {
  add_knot(this, v, a, unit(heading), limits);
}


Eigen::Vector2d KnotReport::add(const Piece& piece, const Eigen::Vector2d& heading,
                                const Limits& limits) {
  const double T = piece.duration;
  const Eigen::Vector2d v = piece.velocity(T);
  const double speed = v.norm();
  // Simpson's rule for the arc length: exact to well below the slack for a 0.1 s piece.
  const double arc =
      T / 6.0 * (piece.velocity(0.0).norm() + 4.0 * piece.velocity(0.5 * T).norm() + speed);
  const Eigen::Vector2d after = speed >= kStandstillSpeed ? Eigen::Vector2d(v / speed) : heading;
  add_turn(this, T, arc, heading, after, limits);
  add_knot(this, v, piece.acceleration(T), heading, limits);
  return after;
}

double KnotReport::max_steer() const { return std::atan(max_steer_tan); }

bool KnotReport::within(const Limits& limits) const {
  const double s = 1.0 + kLimitSlack;
  return max_speed <= limits.v_max * s && max_accel <= limits.accel * s &&
         max_decel <= limits.emergency_decel * s && max_lat_accel <= limits.lat_accel * s &&
         max_steer_tan <= std::tan(limits.steer_max) * s && max_reverse == 0.0;
}

std::vector<KnotReport::Bound> KnotReport::broken(const Limits& limits) const {
  std::vector<Bound> out;
  const double s = 1.0 + kLimitSlack;
  auto check = [&](const char* name, double value, double bound) {
    if (!(value <= bound * s)) out.push_back({name, value, bound});
  };
  check("speed", max_speed, limits.v_max);
  check("accel", max_accel, limits.accel);
  check("decel", max_decel, limits.emergency_decel);
  check("lat_accel", max_lat_accel, limits.lat_accel);
  // As within() compares it: tangents, and the angle for the message.
  if (!(max_steer_tan <= std::tan(limits.steer_max) * s)) out.push_back({"steer", max_steer(), limits.steer_max});
  check("reverse", max_reverse, 0.0);
  return out;
}

std::string KnotReport::violations(const Limits& limits) const {
  std::ostringstream out;
  for (const Bound& b : broken(limits)) {
    if (out.tellp() > 0) out << ' ';
    out << b.name << ' ' << b.value << " > " << b.bound;
  }
  return out.str();
}

KnotReport check_knots(const Trajectory& trajectory, const Limits& limits) {
  KnotReport report;
  Eigen::Vector2d heading = unit(trajectory.initial_theta());
  for (const Piece& piece : trajectory.pieces()) heading = report.add(piece, heading, limits);
  return report;
}

}  // namespace bevsim::planner
