// Per-tick scoring of the ego against the world: collisions (typed front/rear/side as in L5Kit),
// distance and time to collision, off-road (two variants), red-light crossings, progress along
// the reference route and the samples for comfort.
//
// Geometry: every footprint is a box at the actor's centre pose (sim/world/world.hpp). Box2D does the
// actor queries (a b2DynamicTree broadphase, b2TestOverlap, b2Distance); it is included only by
// sim/score/box2d_geometry.cpp, and all of it runs in the ego's body frame so that Box2D's float maths
// does not lose centimetres at SUMO coordinates of several km.
//
// Time to collision is the constant-velocity one: both boxes keep their heading and speed (no
// yaw rate, no acceleration), and TTC is the first time they touch, found exactly with the
// separating axis theorem. It is computed for the actors whose bounding circles could meet
// within ScoreConfig::ttc_horizon_s (the others cannot), so it costs nothing for most actors.
// b2Distance gives the gap for near misses and the nearest-actor distance.
//
// Per tick the ego is reduced to a recorded TickRecord (sim/score/metrics.hpp):
//   TickRecord{s.t_s, frame.ego.pose, logged_pose, true, s.collided, s.offroad_reference,
//              s.offroad_drivable}
// Usage by the closed-loop runner, once per scenario:
//   auto map_index = std::make_shared<const ScoringMap>(road_map);   // once per map
//   Scorer scorer(map_index, logged_ego_centres);                    // once per scenario
//   for each tick: TickScore s = scorer.score(frame);                // record s
//   ScenarioScore result = scorer.finish();                          // events + extras
// and sim/score/metrics.hpp turns the per-tick records and the extras into the paper's metrics.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/score/behaviour.hpp"
#include "sim/score/cell_grid.hpp"
#include "sim/score/metrics.hpp"
#include "sim/world/world.hpp"

namespace bevsim {

// ---- configuration --------------------------------------------------------------------------

struct ScoreConfig {
  // Off-road variant (a), the paper's: the ego centre is farther than this from the reference.
  double offroad_reference_m = 2.0;
  // Off-road variant (b), nuPlan's: a footprint corner lies farther than this outside the
  // union of drivable lanes and junctions.
  double offroad_drivable_m = 0.3;
  // Side of a cell of the drivable-area grid (m).
  double drivable_cell_m = 5.0;
  // An actor whose footprint comes closer than this (m) without touching starts a near miss.
  double near_miss_m = 1.0;
  // Time to collision is looked for up to this horizon (s); beyond it TTC is +inf.
  double ttc_horizon_s = 5.0;
  // Actors farther than this from the ego footprint (m) are not considered for distance and TTC.
  double search_radius_m = 50.0;
  // Progress is tracked within this arc-length window (m) around the last projection, so that
  // the ego never jumps to another pass of a self-crossing route.
  double reference_window_m = 30.0;

  // Throws bevsim::Error naming the first field that is not finite and positive.
  void validate() const;
};

// ---- pure geometry (double precision, no Box2D) ---------------------------------------------

enum class CollisionType : std::uint8_t { front = 0, rear = 1, side = 2 };
const char* to_string(CollisionType type);

// Which of the ego's edges an overlapping actor crosses, as in L5Kit's detect_collision: the ego
// edge (front, rear, left, right) with the longest intersection with the actor's footprint; left
// and right are "side"; ties go in that order. Edges are clipped against the actor's box grown
// by the Box2D contact margin, so boxes that Box2D calls touching get a type. When no edge is
// crossed (an actor wholly inside the ego) L5Kit would say "front"; here the actor centre's
// direction in the ego frame decides instead. Meaningful only for overlapping boxes.
CollisionType classify_collision(const Actor& ego, const Actor& other);

// The first time (s) in [0, horizon_s] at which two boxes moving at constant velocity (each
// `speed` along its heading, no rotation) touch: 0 if they overlap now, +inf if they do not
// touch within the horizon. Exact, by the separating axis theorem on the four box axes.
double constant_velocity_ttc(const Actor& a, const Actor& b, double horizon_s);

// The union of drivable lanes and junctions, indexed by a uniform grid built once per map.
// Lanes are split into one quad per centreline segment, so a query tests a few small polygons.
class DrivableArea {
 public:
  DrivableArea() = default;
  // `reach_m` is how far outside the area distances are resolved (the off-road tolerance).
  // Throws bevsim::Error for a non-positive cell size or reach.
  DrivableArea(const RoadMap& map, double cell_m, double reach_m);

  // Distance (m) from `p` (world frame) to the drivable area: 0 inside, exact up to reach_m(),
  // +inf farther than that.
  double distance_m(const Vec2& p) const;
  // The largest distance_m over the four footprint corners of `actor`.
  double footprint_excess_m(const Actor& actor) const;

  double reach_m() const { return reach_m_; }
  std::size_t piece_count() const { return pieces_.size(); }

 private:
  struct Piece {
    Vec2 lo, hi;              // bounding box, world frame
    std::uint32_t first = 0;  // into vertices_
    std::uint32_t count = 0;
  };
  double reach_m_ = 0.0;
  std::vector<Vec2> vertices_;
  std::vector<Piece> pieces_;
  CellGrid grid_;  // of pieces_
};

// A signalized stop line with the driving direction of its lane.
struct ScoringStopLine {
  StopLine line;
  Vec2 direction{1.0, 0.0};  // unit, the lane's direction where it meets the stop line
  Vec2 lo, hi;               // bounding box of the line, world frame
};

// Per-map data of the scorer, built once per map and shared by every scenario on it.
struct ScoringMap {
  ScoringMap() = default;
  explicit ScoringMap(const RoadMap& map, const ScoreConfig& config = {});

  DrivableArea drivable;
  BehaviourMap behaviour;
  std::vector<ScoringStopLine> signalized_stop_lines;  // ordered by lane id
};

// True when the ego centre, moving from `from` to `to` (world frame), crosses the stop line in
// its lane's direction: from strictly before the line to on or past it, within its ends.
bool crosses_stop_line(const Vec2& from, const Vec2& to, const ScoringStopLine& stop);

// ---- Box2D adapter (sim/score/box2d_geometry.cpp) ----------------------------------------------------

// Box2D's contact margin (m): 2 * b2_polygonRadius. Footprints closer than this touch.
double footprint_contact_margin_m();

// b2TestOverlap of the two footprints (b2PolygonShape boxes). Like Box2D, boxes closer than its
// contact margin (2 * b2_polygonRadius, 2 cm) count as touching.
bool footprints_overlap(const Actor& a, const Actor& b);
// b2Distance between the two footprints (m), 0 when they overlap.
double footprint_distance(const Actor& a, const Actor& b);

// One actor near the ego at one tick.
struct ActorContact {
  std::size_t actor_index = 0;                                  // into Frame::actors
  bool overlapping = false;                                     // b2TestOverlap
  double distance_m = std::numeric_limits<double>::infinity();  // b2Distance; 0 when overlapping
  double ttc_s = std::numeric_limits<double>::infinity();       // constant_velocity_ttc
};

// The actor queries of one scenario: a b2DynamicTree over the actors' footprints, kept across
// ticks (proxies move, so a tick costs O(changes + candidates) rather than a rebuild), then the
// narrow phase against the ego.
class ActorContacts {
 public:
  explicit ActorContacts(const ScoreConfig& config);
  ~ActorContacts();
  ActorContacts(ActorContacts&&) noexcept;
  ActorContacts& operator=(ActorContacts&&) noexcept;

  // Every actor that overlaps the ego, is within config.near_miss_m, could touch it within
  // config.ttc_horizon_s, or is the nearest one within config.search_radius_m; ordered by
  // actor id (= by index, since Frame orders actors by id; an unordered frame is sorted here).
  // Throws bevsim::Error for a non-finite pose, a size under 1 cm or a duplicate id.
  void find(const Frame& frame, std::vector<ActorContact>& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---- the per-tick scorer --------------------------------------------------------------------

struct TickCollision {
  std::string actor_id;
  CollisionType type = CollisionType::side;
};

// The score of one tick.
struct TickScore {
  double t_s = 0.0;
  bool collided = false;
  std::vector<TickCollision> collisions;  // every overlapping actor, ordered by id
  double min_distance_m = std::numeric_limits<double>::infinity();  // nearest actor footprint
  double min_ttc_s = std::numeric_limits<double>::infinity();
  double reference_distance_m = 0.0;  // ego centre to the reference polyline
  bool offroad_reference = false;     // variant (a)
  double drivable_excess_m = 0.0;     // worst corner outside the drivable area (+inf: far out)
  bool offroad_drivable = false;      // variant (b)
  double progress_m = 0.0;            // arc length of the ego's projection on the route
  bool red_light_violation = false;   // crossed a red stop line since the previous tick
};

// One collision event: the first tick of a contiguous overlap with one actor.
struct CollisionEvent {
  double t_s = 0.0;
  std::string actor_id;
  ActorKind actor_kind = ActorKind::vehicle;
  CollisionType type = CollisionType::side;
  Pose ego_pose;        // world frame, at t_s
  Vec2 actor_position;  // world frame, the actor's centre at t_s
};

struct RedLightEvent {
  double t_s = 0.0;
  std::string lane_id;  // the lane whose stop line was crossed
  Vec2 position;        // world frame, the ego centre after the crossing
};

// Everything the scenario adds up to, once it has ended.
struct ScenarioScore {
  std::vector<CollisionEvent> collisions;  // in time order
  std::vector<RedLightEvent> red_lights;   // in time order
  // progress_m = arc length of the last projection minus that of the first one (m along the
  // route, or the reference when no route was set); comfort from the executed ego centres; TTC;
  // near misses; counts.
  ClosedLoopExtras extras;
};

// Scores one scenario, tick by tick. Not thread-safe; one per scenario.
class Scorer {
 public:
  // `reference`: the reference route of the ego (the logged ego centres), world frame.
  // Throws bevsim::Error for an empty or non-finite reference or a bad config.
  Scorer(std::shared_ptr<const ScoringMap> map, Polyline reference, ScoreConfig config = {});
  // Builds the map index for this scorer alone (prefer sharing a ScoringMap).
  Scorer(const RoadMap& map, Polyline reference, ScoreConfig config = {});

  // Scores `frame`. Frames must come in increasing time. Throws bevsim::Error for a frame that
  // goes back in time or holds a non-finite pose.
  TickScore score(const Frame& frame);

  // Measures progress along `route` (the ego's route, e.g. its lane centrelines; world frame)
  // instead of along the reference, so that driving on past where the reference stopped counts
  // and leaving the route does not. Call before the first score(). Throws bevsim::Error for an
  // empty or non-finite route.
  void set_route(Polyline route);

  // Events and extras so far (callable at any time; a scenario ends with this call).
  ScenarioScore finish() const;

  const std::vector<CollisionEvent>& collision_events() const { return collisions_; }
  const ScoreConfig& config() const { return config_; }

 private:
  struct Episode {  // an actor within near_miss_m over contiguous ticks
    std::string actor_id;
    bool collided = false;
  };

  std::shared_ptr<const ScoringMap> map_;
  ReferenceLine reference_;
  std::optional<ReferenceLine> route_;  // progress is measured along it when set
  ScoreConfig config_;
  ActorContacts contacts_;
  BehaviourTracker behaviour_;

  std::vector<ActorContact> tick_contacts_;  // reused buffer
  std::vector<std::string> overlapping_;     // actor ids overlapping at the previous tick, sorted
  std::vector<Episode> episodes_;            // open proximity episodes, sorted by id
  std::vector<CollisionEvent> collisions_;
  std::vector<RedLightEvent> red_lights_;
  int closed_near_misses_ = 0;
  double min_ttc_s_ = std::numeric_limits<double>::infinity();
  double first_arc_m_ = 0.0;  // arc length of the ego's projection at the first tick
  double last_arc_m_ = 0.0;   // ... and at the latest tick (on the reference)
  double first_route_arc_m_ = 0.0;  // the same on the route, when set
  double last_route_arc_m_ = 0.0;
  bool has_previous_ = false;
  double previous_t_s_ = 0.0;
  Vec2 previous_centre_{0.0, 0.0};
  std::vector<double> sample_t_s_;  // executed ego samples, for comfort
  std::vector<Vec2> sample_positions_;
};

// JSON for results.json (nlohmann ADL): {"t_s", "actor_id", "actor_kind", "type", "ego": {x, y,
// yaw}, "actor": {x, y}} and {"t_s", "lane_id", "x", "y"}.
void to_json(nlohmann::json& j, const CollisionEvent& e);
void to_json(nlohmann::json& j, const RedLightEvent& e);

}  // namespace bevsim
