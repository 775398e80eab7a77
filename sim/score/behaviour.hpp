// Behaviour metrics, the checks of the paper's four prediction scenarios (scenarios/paper4/):
//   junction_crossed_s  s from the first tick until the ego centre leaves a signalized junction
//                       that it was inside of (the first such exit); invalid if it never does.
//                       A junction is signalized when a signalized stop line ends at its edge
//                       (within 3 m of its bounding box).
//   mean_speed_ratio    the mean over ticks of the ego's speed over the speed limit of the lane
//                       it is on: the nearest non-internal drivable lane centreline within 3 m
//                       that runs the ego's way (within 60 degrees). Ticks inside junctions or off
//                       every lane are left out; invalid when every tick is.
//   start_delay_s       s from a signal turning green (from red or yellow) for the ego's lane
//                       while the ego stands (< 1 m/s) to the ego moving at > 1 m/s; the first
//                       such start. The ego's lane is the one of the nearest signalized stop
//                       line ahead of its centre (0 to 40 m ahead, within 2 m to the side,
//                       facing its way). Invalid when no such start happens.
// Red-light violations are the scorer's own `red_light` (stop lines crossed on red).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/score/cell_grid.hpp"
#include "sim/world/world.hpp"

namespace bevsim {

// The map data the behaviour metrics need, built once per map.
class BehaviourMap {
 public:
  BehaviourMap() = default;
  explicit BehaviourMap(const RoadMap& map);

  // Whether `p` is inside a signalized junction's polygon.
  bool in_signalized_junction(const Vec2& p) const;
  // The speed limit (m/s) of the lane under a vehicle at `pose`, or nullopt (see the header).
  std::optional<double> speed_limit(const Pose& pose) const;
  // The lane id of the signalized stop line ahead of a vehicle at `pose`, or empty.
  std::string stop_line_ahead(const Pose& pose) const;

  std::size_t signalized_junctions() const { return junctions_.size(); }

 private:
  struct Area {
    Polygon polygon;
    Vec2 lo, hi;
  };
  struct Segment {
    Vec2 a, b;
    double limit = 0.0;
  };
  struct Stop {
    std::string lane_id;
    Vec2 middle, direction;
  };
  std::vector<Area> junctions_;
  std::vector<Stop> stops_;
  std::vector<Segment> segments_;  // lane centreline segments
  CellGrid lanes_;                 // of segments_
};

struct BehaviourStats {
  double junction_crossed_s = std::numeric_limits<double>::quiet_NaN();
  double mean_speed_ratio = std::numeric_limits<double>::quiet_NaN();
  double start_delay_s = std::numeric_limits<double>::quiet_NaN();
};

// Follows the ego tick by tick. One per scenario.
class BehaviourTracker {
 public:
  explicit BehaviourTracker(std::shared_ptr<const BehaviourMap> map) : map_(std::move(map)) {}
  void add(const Frame& frame);
  BehaviourStats finish() const;

 private:
  std::shared_ptr<const BehaviourMap> map_;
  bool started_ = false;
  double first_t_ = 0.0;
  bool inside_ = false;
  double crossed_at_ = std::numeric_limits<double>::quiet_NaN();
  double ratio_sum_ = 0.0;
  long ratio_ticks_ = 0;
  std::string lane_;                              // of the stop line ahead at the last tick
  std::optional<SignalColor> colour_;             // its colour at the last tick
  double green_at_ = std::numeric_limits<double>::quiet_NaN();  // a green the ego waits on
  double start_delay_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace bevsim
