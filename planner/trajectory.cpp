#include "planner/trajectory.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace bevsim::planner {
namespace {

// Step of the backward scan that looks for the last moving instant before a standstill. A
// motion shorter than this between two stops can be missed; at 10 ms that is far below
// anything the sim resolves (its tick is 100 ms).
constexpr double kHoldScanStep = 0.01;  // s

double speed_at(const Trajectory& traj, double t) { return traj.derivative(1, t).norm(); }

}  // namespace

Eigen::Vector2d Piece::derivative(int order, double s) const {
  assert(order >= 0);
  if (order > 5) return Eigen::Vector2d::Zero();
  // The coefficient of s^k in the order-th derivative is coeffs(k + order) times
  // kFalling[order][k + order].
  const double* f = kFalling[order] + order;
  double x = 0.0, y = 0.0;
  for (int k = 5 - order; k >= 0; --k) {
    x = x * s + coeffs(0, k + order) * f[k];
    y = y * s + coeffs(1, k + order) * f[k];
  }
  return Eigen::Vector2d(x, y);
}

double Piece::jerk_cost() const {
  // p''' = 6 c3 + 24 c4 s + 60 c5 s^2; integrate its square in closed form.
  const double T = duration;
  const Eigen::Vector2d j0 = 6.0 * coeffs.col(3);
  const Eigen::Vector2d j1 = 24.0 * coeffs.col(4);
  const Eigen::Vector2d j2 = 60.0 * coeffs.col(5);
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  return j0.squaredNorm() * T + j0.dot(j1) * T2 + (j1.squaredNorm() + 2.0 * j0.dot(j2)) * T3 / 3.0 +
         j1.dot(j2) * T4 / 2.0 + j2.squaredNorm() * T5 / 5.0;
}

void flat_state(const Eigen::Vector2d& velocity, const Eigen::Vector2d& acceleration,
                const Eigen::Vector2d& jerk, double wheelbase_m, double held_theta,
                FlatState* state) {
  const double v = velocity.norm();
  state->v = v;
  state->jerk = jerk.norm();
  if (v >= kStandstillSpeed) {
    state->theta = std::atan2(velocity.y(), velocity.x());
    state->a = velocity.dot(acceleration) / v;
    const double cross = velocity.x() * acceleration.y() - velocity.y() * acceleration.x();
    state->phi = std::atan(wheelbase_m * cross / (v * v * v));
  } else {
    // (x' x'' + y' y'') / v is 0/0 here; its limit along the motion is the acceleration
    // projected on the heading, which keeps `a` continuous through a stop.
    state->theta = held_theta;
    state->a = acceleration.x() * std::cos(held_theta) + acceleration.y() * std::sin(held_theta);
    state->phi = 0.0;
  }
}

Trajectory::Trajectory(std::vector<Piece> pieces, double initial_theta, double wheelbase_m)
    : pieces_(std::move(pieces)), initial_theta_(initial_theta), wheelbase_m_(wheelbase_m) {
  start_times_.resize(pieces_.size() + 1);
  start_times_[0] = 0.0;
  for (size_t i = 0; i < pieces_.size(); ++i) {
    assert(pieces_[i].duration > 0.0);
    start_times_[i + 1] = start_times_[i] + pieces_[i].duration;
  }
}

int Trajectory::locate(double t, double* s) const {
  const double T = duration();
  if (!(t >= 0.0)) t = 0.0;  // also maps NaN to 0: comparisons with NaN are false
  t = std::min(t, T);
  // The piece whose [start, end) holds t; the final instant belongs to the last piece.
  auto it = std::upper_bound(start_times_.begin() + 1, start_times_.end() - 1, t);
  const int i = static_cast<int>(it - (start_times_.begin() + 1));
  *s = std::min(t - start_times_[i], pieces_[i].duration);
  return i;
}

Eigen::Vector2d Trajectory::derivative(int order, double t) const {
  if (pieces_.empty()) return Eigen::Vector2d::Zero();
  double s = 0.0;
  const int i = locate(t, &s);
  return pieces_[i].derivative(order, s);
}

double Trajectory::held_theta(double t, double floor_t, double floor_theta) const {
  // Scan back from t for an instant at which the vehicle moves, then bisect for the moment it
  // came to rest: the heading there is the last defined one. The scan stops at floor_t, where
  // the caller already knows the heading.
  double stopped = t;
  for (double probe = t - kHoldScanStep;; probe -= kHoldScanStep) {
    probe = std::max(probe, floor_t);
    if (speed_at(*this, probe) >= kHeadingSpeed) {
      double moving = probe;
      for (int iter = 0; iter < 40; ++iter) {
        const double mid = 0.5 * (moving + stopped);
        if (speed_at(*this, mid) >= kHeadingSpeed) {
          moving = mid;
        } else {
          stopped = mid;
        }
      }
      const Eigen::Vector2d v = derivative(1, moving);
      return std::atan2(v.y(), v.x());
    }
    if (probe <= floor_t) return floor_theta;
    stopped = probe;
  }
}

FlatState Trajectory::state_at(double t, double floor_t, double floor_theta) const {
  FlatState state;
  if (pieces_.empty()) {
    state.theta = initial_theta_;
    return state;
  }
  double s = 0.0;
  const int i = locate(t, &s);
  const Piece& piece = pieces_[i];
  state.t = start_times_[i] + s;
  const Eigen::Vector2d p = piece.position(s);
  const Eigen::Vector2d v = piece.velocity(s);
  state.x = p.x();
  state.y = p.y();
  const double speed = v.norm();
  const double held = speed >= kHeadingSpeed ? 0.0 : held_theta(state.t, floor_t, floor_theta);
  const bool creeps_back =
      speed >= kStandstillSpeed && speed < kHeadingSpeed &&
      v.x() * std::cos(held) + v.y() * std::sin(held) < 0.0;
  // Backwards below kHeadingSpeed: the state of a standstill at that speed (held heading).
  flat_state(creeps_back ? Eigen::Vector2d::Zero() : v, piece.acceleration(s), piece.jerk(s),
             wheelbase_m_, held, &state);
  if (creeps_back) state.v = speed;
  return state;
}

FlatState Trajectory::evaluate(double t) const { return state_at(t, 0.0, initial_theta_); }

std::vector<FlatState> Trajectory::sample(double dt) const {
  std::vector<FlatState> states;
  if (!(dt > 0.0) || !std::isfinite(dt) || pieces_.empty()) return states;
  const double T = duration();
  const long count = static_cast<long>(std::floor(T / dt + 1e-9));
  states.reserve(count + 2);
  // Each sample's held heading only needs a scan back to the previous sample, whose heading
  // is known: same result as evaluate(), without rescanning a long stop from t = 0.
  double floor_t = 0.0, floor_theta = initial_theta_;
  auto push = [&](double t) {
    states.push_back(state_at(t, floor_t, floor_theta));
    floor_t = states.back().t;
    floor_theta = states.back().theta;
  };
  for (long k = 0; k <= count; ++k) push(std::min(k * dt, T));
  if (T - states.back().t > 1e-9) push(T);
  return states;
}

double Trajectory::jerk_cost() const {
  double cost = 0.0;
  for (const Piece& piece : pieces_) cost += piece.jerk_cost();
  return cost;
}

}  // namespace bevsim::planner
