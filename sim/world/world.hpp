// World value types shared by every module: poses, actors, signals, frames and the road map.
//
// Conventions (docs/DESIGN.md):
//   - SI units: metres, seconds, radians, m/s.
//   - World frame: SUMO network coordinates, x east, y north.
//   - Yaw: radians, counter-clockwise from +x, wrapped to (-pi, pi].
//   - A pose is the centre of the actor's bounding box (never SUMO's front bumper).
// These types depend on nothing but the standard library and Eigen; SUMO is converted into
// them once, in sim/sumo/libsumo_world.cpp.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace bevsim {

using Vec2 = Eigen::Vector2d;          // (x, y) in m, world frame unless the name says otherwise
using Polyline = std::vector<Vec2>;    // open polyline, world frame
using Polygon = std::vector<Vec2>;     // simple polygon, world frame, implicitly closed

// Wraps an angle in radians to (-pi, pi].
double wrap_angle(double rad);
// The weight of a smooth join at u in [0, 1] of its length: 1 at the start, 0 at the end, a
// smoothstep between (flat at both ends, so the join leaves and meets along its ends' lines);
// clamped outside.
double fade_out(double u);

// A 2D pose: the box centre in world coordinates and the heading.
struct Pose {
  double x = 0.0;    // m, world frame
  double y = 0.0;    // m, world frame
  double yaw = 0.0;  // rad, counter-clockwise from +x

  Vec2 position() const { return {x, y}; }
  Vec2 heading() const;  // unit vector (cos yaw, sin yaw)
  bool is_finite() const;
};

// Rigid transform between a body frame and the world. `world_from_body(p)` maps a point given
// in the body frame (x forward, y left) of `pose` into the world frame; `body_from_world` is
// the inverse. The ego frame of a decision is the body frame of the ego's pose at that time.
Vec2 world_from_body(const Pose& pose, const Vec2& p_body);
Vec2 body_from_world(const Pose& pose, const Vec2& p_world);
// The pose `other` expressed in the body frame of `pose` (yaw relative, wrapped).
Pose body_from_world(const Pose& pose, const Pose& other);

enum class ActorKind : std::uint8_t { vehicle = 0, pedestrian = 1, cyclist = 2 };
const char* to_string(ActorKind kind);
std::optional<ActorKind> actor_kind_from_string(const std::string& s);

// m/s: faster than any SUMO actor. Readers of logs, plans and scenarios refuse speeds beyond it.
inline constexpr double kMaxActorSpeedMps = 1000.0;

// One traffic participant at one instant.
struct Actor {
  std::string id;
  ActorKind kind = ActorKind::vehicle;
  Pose pose;             // centre of the bounding box
  double length = 5.0;   // m, along the heading
  double width = 1.8;    // m
  double speed = 0.0;    // m/s, along the heading (>= 0 for SUMO vehicles)
  double accel = 0.0;    // m/s^2, along the heading

  // The four corners of the footprint in world coordinates, counter-clockwise starting at the
  // front-left corner: front-left, rear-left, rear-right, front-right.
  std::vector<Vec2> corners() const;
};

enum class SignalColor : std::uint8_t { red = 0, yellow = 1, green = 2 };
const char* to_string(SignalColor color);
std::optional<SignalColor> signal_color_from_string(const std::string& s);

// The signal shown to one incoming lane that a traffic light controls. When the lane has
// several links (turns) with different states, the most permissive one is reported
// (green > yellow > red), so that "red" always means "no movement from this lane may go".
struct SignalState {
  std::string lane_id;
  SignalColor color = SignalColor::red;
};

// A snapshot of the world at time t: the ego, every other actor, and the signal states.
struct Frame {
  double t = 0.0;  // s since the scenario clock started (the ego's first tick)
  Actor ego;
  std::vector<Actor> actors;         // every actor except the ego, ordered by id
  std::vector<SignalState> signals;  // ordered by lane id
};

// A lane of the static network.
struct Lane {
  std::string id;
  std::string edge_id;
  Polyline centreline;     // world frame, in driving direction
  double width = 3.2;      // m
  double max_speed = 13.89;  // m/s, the lane's speed limit
  Polyline left_boundary;  // world frame, centreline offset by +width/2 to the left
  Polyline right_boundary; // world frame, offset by width/2 to the right
  Polygon polygon;         // left boundary then right boundary reversed
  bool internal = false;   // a lane inside a junction (SUMO id starts with ':')
  bool drivable = true;    // allows passenger cars (false for sidewalks, crossings, bike lanes)
  std::vector<std::string> successors;  // lane ids reachable from the end of this lane
  double length() const;   // m, along the centreline
};

// A stop line: the end of an incoming lane at a junction, drawn across the lane.
struct StopLine {
  std::string lane_id;
  Vec2 left;   // world frame
  Vec2 right;  // world frame
  bool signalized = false;  // the lane is controlled by a traffic light
};

struct Junction {
  std::string id;
  Polygon polygon;  // world frame
};

struct Crosswalk {
  std::string id;    // the SUMO crossing lane id
  Polyline centreline;
  double width = 4.0;  // m
  Polygon polygon;
};

// The static road network, read once from SUMO.
struct RoadMap {
  std::vector<Lane> lanes;            // ordered by id
  std::vector<Junction> junctions;    // ordered by id, only those with a non-degenerate shape
  std::vector<Crosswalk> crosswalks;  // ordered by id
  std::vector<StopLine> stop_lines;   // ordered by lane id
  Vec2 min_corner{0.0, 0.0};          // bounding box of everything above, world frame
  Vec2 max_corner{0.0, 0.0};

  // Index of a lane by id, or nullopt. Built by `finalize()`.
  std::optional<std::size_t> lane_index(const std::string& lane_id) const;
  // Fills derived data: boundaries and polygons of lanes and crosswalks, the bounding box and
  // the lane index. Called once after the raw shapes are filled in.
  void finalize();

 private:
  std::unordered_map<std::string, std::size_t> lane_index_;
};

// Offsets a polyline sideways by `offset` m (positive = left of the driving direction), with
// mitred joins. Used for lane boundaries.
Polyline offset_polyline(const Polyline& line, double offset);

// The dynamics of a vehicle type, as SUMO's vType gives them. The defaults are SUMO's default
// passenger car.
struct VehicleDynamics {
  double accel = 2.6;            // m/s^2, the most it accelerates
  double decel = 4.5;            // m/s^2, how hard it brakes by choice
  double emergency_decel = 9.0;  // m/s^2, the most it can brake
  double length = 5.0;           // m
  double max_speed = 55.55;      // m/s
  double sigma = 0.5;            // Krauss driver imperfection (dawdling), in [0, 1]
};

}  // namespace bevsim
