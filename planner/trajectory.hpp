// A 2D piecewise-quintic trajectory and the kinematic-bicycle states that differential
// flatness gives along it.
//
// Frame-agnostic: positions are in whatever frame the caller planned in (the closed-loop runner
// uses the world frame). Units: m, s, rad. Time t runs from 0 (the start of the first piece) to
// duration().
#pragma once

#include <Eigen/Core>
#include <vector>

namespace bevsim::planner {

// kFalling[m][j] = j! / (j - m)!: the coefficient that the m-th derivative puts on the
// coefficient of tau^j at tau = 1 (and, for j = m, at tau = 0).
inline constexpr double kFalling[6][6] = {
    {1, 1, 1, 1, 1, 1},   {0, 1, 2, 3, 4, 5},    {0, 0, 2, 6, 12, 20},
    {0, 0, 0, 6, 24, 60}, {0, 0, 0, 0, 24, 120}, {0, 0, 0, 0, 0, 120},
};

// Below this speed (m/s) the heading is undefined: it is held at its last defined value, the
// steering angle is 0 and the acceleration is taken along the held heading.
inline constexpr double kStandstillSpeed = 1e-3;
// Below this speed (m/s), motion against the held heading is a creep backwards, not a turn
// round: a quintic that comes to rest on a waypoint overshoots it when SUMO's last step
// stops harder than the limits allow (0.5 m/s to 0 within 6 mm), and rolls back by up to a
// centimetre at ~0.13 m/s; the heading must not flip there (the next plan starts from it). The heading is held through such a creep, and the held heading is that of the last
// motion at kHeadingSpeed or faster.
inline constexpr double kHeadingSpeed = 0.25;

// One quintic piece of both coordinates on local time s in [0, duration]:
// p(s) = sum_k coeffs.col(k) * s^k (ascending powers; row 0 is x, row 1 is y).
struct Piece {
  double duration = 0.0;                                                     // s, > 0
  Eigen::Matrix<double, 2, 6> coeffs = Eigen::Matrix<double, 2, 6>::Zero();  // m / s^k

  // The `order`-th time derivative at local time s (0 = position, ..., 5 = crackle), by Horner.
  Eigen::Vector2d derivative(int order, double s) const;
  Eigen::Vector2d position(double s) const { return derivative(0, s); }
  Eigen::Vector2d velocity(double s) const { return derivative(1, s); }
  Eigen::Vector2d acceleration(double s) const { return derivative(2, s); }
  Eigen::Vector2d jerk(double s) const { return derivative(3, s); }

  // The integral of |p'''(s)|^2 over the piece, m^2/s^5 (the min-jerk cost of this piece).
  double jerk_cost() const;
};

// The state of a kinematic bicycle following the trajectory at time t.
struct FlatState {
  double t = 0.0;      // s since the trajectory start
  double x = 0.0;      // m
  double y = 0.0;      // m
  double theta = 0.0;  // rad, atan2(y', x'), counter-clockwise from +x; held near standstill
  double v = 0.0;      // m/s, sqrt(x'^2 + y'^2) >= 0
  double a = 0.0;      // m/s^2, (x' x'' + y' y'') / v: the longitudinal acceleration
  double phi = 0.0;    // rad, steering angle atan(L (x' y'' - y' x'') / v^3); 0 near standstill
  double jerk = 0.0;   // m/s^3, |p'''|: the magnitude of the jerk vector (what the cost integrates)
};

// Differential flatness of the kinematic bicycle with wheelbase `wheelbase_m` (m): maps the
// derivatives of the flat output (x, y) at one instant to (theta, v, a, phi). Below
// kStandstillSpeed theta is `held_theta`, phi is 0 and a is the acceleration along held_theta.
// Never returns NaN for finite inputs. Fills theta, v, a, phi and jerk; leaves t, x, y alone.
void flat_state(const Eigen::Vector2d& velocity, const Eigen::Vector2d& acceleration,
                const Eigen::Vector2d& jerk, double wheelbase_m, double held_theta,
                FlatState* state);

class Trajectory {
 public:
  Trajectory() = default;
  // `initial_theta` (rad) is the heading used while the trajectory starts at standstill;
  // `wheelbase_m` (m) is the bicycle's wheelbase used for phi. Pieces must have durations > 0.
  Trajectory(std::vector<Piece> pieces, double initial_theta, double wheelbase_m);

  bool empty() const { return pieces_.empty(); }
  int num_pieces() const { return static_cast<int>(pieces_.size()); }
  const Piece& piece(int i) const { return pieces_[i]; }
  const std::vector<Piece>& pieces() const { return pieces_; }
  // Start time of piece i (s); start_time(num_pieces()) == duration().
  double start_time(int i) const { return start_times_[i]; }
  double duration() const { return start_times_.empty() ? 0.0 : start_times_.back(); }
  double initial_theta() const { return initial_theta_; }
  double wheelbase() const { return wheelbase_m_; }

  // The `order`-th derivative of (x, y) at time t, clamped to [0, duration()].
  Eigen::Vector2d derivative(int order, double t) const;
  Eigen::Vector2d position(double t) const { return derivative(0, t); }

  // The full bicycle state at time t, clamped to [0, duration()]. Near standstill, and while
  // creeping backwards below kHeadingSpeed, theta is the heading at the latest earlier time
  // the speed was at least kHeadingSpeed (found by a backward scan and bisection), or
  // initial_theta() if there is none.
  FlatState evaluate(double t) const;

  // States at t = 0, dt, 2 dt, ... up to duration(); the last sample is at duration() exactly
  // when duration() is not a multiple of dt. dt must be > 0 (an empty vector otherwise).
  std::vector<FlatState> sample(double dt) const;

  // The min-jerk cost: sum over pieces of the integral of |p'''|^2, m^2/s^5.
  double jerk_cost() const;

 private:
  // Piece index and local time for a global time (clamped).
  int locate(double t, double* s) const;
  // Heading to hold at time t where the speed is below kHeadingSpeed, given the heading
  // floor_theta at an earlier time floor_t.
  double held_theta(double t, double floor_t, double floor_theta) const;
  FlatState state_at(double t, double floor_t, double floor_theta) const;

  std::vector<Piece> pieces_;
  std::vector<double> start_times_;  // num_pieces() + 1 entries
  double initial_theta_ = 0.0;
  double wheelbase_m_ = 2.7;
};

}  // namespace bevsim::planner
