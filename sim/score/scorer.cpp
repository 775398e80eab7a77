#include "sim/score/scorer.hpp"

#include "sim/score/plane.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/score/plane.hpp"
#include "sim/world/error.hpp"

namespace bevsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Corners of a footprint without the heap allocation of Actor::corners(): this runs for the
// ego every tick. Same order: front-left, rear-left, rear-right, front-right.
void footprint_corners(const Actor& a, Vec2 out[4]) {
  const double c = std::cos(a.pose.yaw), s = std::sin(a.pose.yaw);
  const double hl = 0.5 * a.length, hw = 0.5 * a.width;
  const double bx[4] = {hl, -hl, -hl, hl};
  const double by[4] = {hw, hw, -hw, -hw};
  for (int i = 0; i < 4; ++i)
    out[i] = {a.pose.x + c * bx[i] - s * by[i], a.pose.y + s * bx[i] + c * by[i]};
}

// Length of the segment [p, q] (in the other box's body frame) inside |x| <= hx, |y| <= hy
// (Liang-Barsky clipping).
double clipped_length(const Vec2& p, const Vec2& q, double hx, double hy) {
  const Vec2 d = q - p;
  double t0 = 0.0, t1 = 1.0;
  auto clip = [&](double denom, double num) {  // keeps t with denom * t <= num
    if (std::abs(denom) < 1e-15) return num >= 0.0;
    const double t = num / denom;
    if (denom > 0.0)
      t1 = std::min(t1, t);
    else
      t0 = std::max(t0, t);
    return t0 <= t1;
  };
  if (!clip(d.x(), hx - p.x()) || !clip(-d.x(), hx + p.x()) || !clip(d.y(), hy - p.y()) ||
      !clip(-d.y(), hy + p.y())) {
    return 0.0;
  }
  return (t1 - t0) * d.norm();
}

void check_positive(double v, const char* field) {
  if (!std::isfinite(v) || !(v > 0.0)) {
    throw Error(std::string("score config: ") + field + " = " + std::to_string(v) +
                " must be finite and positive");
  }
}

}  // namespace

void ScoreConfig::validate() const {
  check_positive(offroad_reference_m, "offroad_reference_m");
  check_positive(offroad_drivable_m, "offroad_drivable_m");
  check_positive(drivable_cell_m, "drivable_cell_m");
  check_positive(near_miss_m, "near_miss_m");
  check_positive(ttc_horizon_s, "ttc_horizon_s");
  check_positive(search_radius_m, "search_radius_m");
  check_positive(reference_window_m, "reference_window_m");
}

const char* to_string(CollisionType type) {
  switch (type) {
    case CollisionType::front:
      return "front";
    case CollisionType::rear:
      return "rear";
    case CollisionType::side:
      return "side";
  }
  return "side";
}

// ---- collision type -------------------------------------------------------------------------

CollisionType classify_collision(const Actor& ego, const Actor& other) {
  Vec2 corners[4];  // front-left, rear-left, rear-right, front-right
  footprint_corners(ego, corners);
  // The edges in the other's body frame, where its box is axis-aligned.
  Vec2 c[4];
  for (int i = 0; i < 4; ++i) c[i] = body_from_world(other.pose, corners[i]);
  const double margin = footprint_contact_margin_m();
  const double hx = 0.5 * other.length + margin, hy = 0.5 * other.width + margin;
  // L5Kit's order: front, rear, left, right; the first longest wins.
  const double lengths[4] = {clipped_length(c[3], c[0], hx, hy), clipped_length(c[1], c[2], hx, hy),
                             clipped_length(c[0], c[1], hx, hy),
                             clipped_length(c[2], c[3], hx, hy)};
  int best = 0;
  for (int i = 1; i < 4; ++i) {
    if (lengths[i] > lengths[best]) best = i;
  }
  if (lengths[best] > 1e-9) {
    return best == 0 ? CollisionType::front : best == 1 ? CollisionType::rear : CollisionType::side;
  }
  // No edge crossed: the other lies inside the ego. Its centre's direction, scaled by the
  // ego's half extents, tells which edge it is closest to.
  const Vec2 rel = body_from_world(ego.pose, other.pose.position());
  const double fx = std::abs(rel.x()) / (0.5 * ego.length),
               fy = std::abs(rel.y()) / (0.5 * ego.width);
  if (fx >= fy) return rel.x() >= 0.0 ? CollisionType::front : CollisionType::rear;
  return CollisionType::side;
}

// ---- time to collision ----------------------------------------------------------------------

double constant_velocity_ttc(const Actor& a, const Actor& b, double horizon_s) {
  const Vec2 ha = a.pose.heading(), hb = b.pose.heading();
  const Vec2 axes[4] = {ha, {-ha.y(), ha.x()}, hb, {-hb.y(), hb.x()}};
  const Vec2 dc = b.pose.position() - a.pose.position();
  const Vec2 v_rel = b.speed * hb - a.speed * ha;  // b relative to a
  // On every separating axis the projections overlap during one interval of t; the boxes
  // overlap when all four intervals do (separating axis theorem, exact for translating boxes).
  double t_enter = 0.0, t_exit = horizon_s;
  for (const Vec2& u : axes) {
    const double ra = 0.5 * a.length * std::abs(ha.dot(u)) +
                      0.5 * a.width * std::abs(ha.x() * u.y() - ha.y() * u.x());
    const double rb = 0.5 * b.length * std::abs(hb.dot(u)) +
                      0.5 * b.width * std::abs(hb.x() * u.y() - hb.y() * u.x());
    const double r = ra + rb, d = dc.dot(u), w = v_rel.dot(u);
    if (std::abs(w) < 1e-12) {
      if (std::abs(d) > r) return kInf;  // separated forever along this axis
      continue;
    }
    double t0 = (-r - d) / w, t1 = (r - d) / w;
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_exit = std::min(t_exit, t1);
    if (t_enter > t_exit) return kInf;
  }
  return t_enter;
}

// ---- drivable area --------------------------------------------------------------------------

DrivableArea::DrivableArea(const RoadMap& map, double cell_m, double reach_m)
    : reach_m_(reach_m) {
  if (!std::isfinite(cell_m) || !(cell_m > 0.0))
    throw Error("drivable area: cell size must be positive");
  if (!std::isfinite(reach_m) || !(reach_m > 0.0))
    throw Error("drivable area: reach must be positive");

  auto add_piece = [&](const Vec2* v, std::size_t n, const std::string& owner) {
    if (n < 3) return;
    Piece piece;
    piece.first = static_cast<std::uint32_t>(vertices_.size());
    piece.count = static_cast<std::uint32_t>(n);
    piece.lo = piece.hi = v[0];
    for (std::size_t i = 0; i < n; ++i) {
      if (!v[i].allFinite()) throw Error("drivable area: " + owner + " has a non-finite vertex");
      vertices_.push_back(v[i]);
      piece.lo = piece.lo.cwiseMin(v[i]);
      piece.hi = piece.hi.cwiseMax(v[i]);
    }
    pieces_.push_back(piece);
  };
  for (const Lane& lane : map.lanes) {
    if (!lane.drivable) continue;
    const Polyline& l = lane.left_boundary;
    const Polyline& r = lane.right_boundary;
    if (l.size() >= 2 && l.size() == r.size()) {
      // One quad per centreline segment: the quads tile the lane polygon (their shared sides are
      // the chords between matching boundary vertices), and each one is tiny to test.
      for (std::size_t i = 0; i + 1 < l.size(); ++i) {
        const Vec2 quad[4] = {l[i], l[i + 1], r[i + 1], r[i]};
        add_piece(quad, 4, "lane '" + lane.id + "'");
      }
    } else {
      add_piece(lane.polygon.data(), lane.polygon.size(), "lane '" + lane.id + "'");
    }
  }
  for (const Junction& j : map.junctions)
    add_piece(j.polygon.data(), j.polygon.size(), "junction '" + j.id + "'");
  std::vector<CellGrid::Box> boxes;
  for (const Piece& p : pieces_) boxes.push_back({p.lo, p.hi});
  grid_.build(boxes, cell_m, reach_m_);
}

double DrivableArea::distance_m(const Vec2& p) const {
  const auto [first, last] = grid_.items_at(p);
  if (first == last) return kInf;
  const double reach2 = reach_m_ * reach_m_;
  double best2 = kInf;
  for (const std::uint32_t* k = first; k != last; ++k) {
    const Piece& piece = pieces_[*k];
    if (p.x() < piece.lo.x() - reach_m_ || p.x() > piece.hi.x() + reach_m_ ||
        p.y() < piece.lo.y() - reach_m_ || p.y() > piece.hi.y() + reach_m_) {
      continue;
    }
    const Vec2* v = vertices_.data() + piece.first;
    if (point_in_polygon(p, v, piece.count)) return 0.0;
    for (std::uint32_t i = 0, j = piece.count - 1; i < piece.count; j = i++) {
      best2 = std::min(best2, squared_distance_to_segment(p, v[j], v[i]));
    }
  }
  return best2 <= reach2 ? std::sqrt(best2) : kInf;
}

double DrivableArea::footprint_excess_m(const Actor& actor) const {
  Vec2 corners[4];
  footprint_corners(actor, corners);
  double worst = 0.0;
  for (const Vec2& c : corners) worst = std::max(worst, distance_m(c));
  return worst;
}

// ---- stop lines -----------------------------------------------------------------------------

ScoringMap::ScoringMap(const RoadMap& map, const ScoreConfig& config)
    : drivable(map, config.drivable_cell_m, config.offroad_drivable_m), behaviour(map) {
  config.validate();
  for (const StopLine& s : map.stop_lines) {
    if (!s.signalized) continue;
    const Vec2 along = s.right - s.left;
    if (!s.left.allFinite() || !s.right.allFinite() || along.norm() < 1e-9) {
      throw Error("stop line of lane '" + s.lane_id + "' is degenerate or not finite");
    }
    ScoringStopLine out;
    out.line = s;
    // Left is on the left of the driving direction, so the direction is `along` turned left.
    out.direction = Vec2(-along.y(), along.x()).normalized();
    if (const auto li = map.lane_index(s.lane_id)) {
      const Polyline& c = map.lanes[*li].centreline;
      if (c.size() >= 2 && (c.back() - c[c.size() - 2]).norm() > 1e-9) {
        out.direction = (c.back() - c[c.size() - 2]).normalized();
      }
    }
    out.lo = s.left.cwiseMin(s.right);
    out.hi = s.left.cwiseMax(s.right);
    signalized_stop_lines.push_back(out);
  }
  std::sort(signalized_stop_lines.begin(), signalized_stop_lines.end(),
            [](const ScoringStopLine& a, const ScoringStopLine& b) {
              return a.line.lane_id < b.line.lane_id;
            });
}

bool crosses_stop_line(const Vec2& from, const Vec2& to, const ScoringStopLine& stop) {
  const Vec2 motion = to - from;
  if (motion.dot(stop.direction) <= 0.0) return false;  // standing or reversing over it
  const Vec2 along = stop.line.right - stop.line.left;
  // Signed side, positive past the line whichever way left/right were drawn.
  const double orient = cross(along, stop.direction) >= 0.0 ? 1.0 : -1.0;
  const double s_from = orient * cross(along, from - stop.line.left);
  const double s_to = orient * cross(along, to - stop.line.left);
  if (!(s_from < 0.0 && s_to >= 0.0)) return false;
  const Vec2 hit = from + (s_from / (s_from - s_to)) * motion;
  const double u = (hit - stop.line.left).dot(along) / along.squaredNorm();
  return u >= -1e-9 && u <= 1.0 + 1e-9;
}

// ---- the scorer -----------------------------------------------------------------------------

Scorer::Scorer(std::shared_ptr<const ScoringMap> map, Polyline reference, ScoreConfig config)
    : map_(std::move(map)),
      reference_(std::move(reference)),
      config_(config),
      contacts_(config),
      behaviour_(map_ ? std::shared_ptr<const BehaviourMap>(map_, &map_->behaviour) : nullptr) {
  config_.validate();
  if (!map_) throw Error("scorer: no map");
}

Scorer::Scorer(const RoadMap& map, Polyline reference, ScoreConfig config)
    : Scorer(std::make_shared<const ScoringMap>(map, config), std::move(reference), config) {}

TickScore Scorer::score(const Frame& frame) {
  if (!std::isfinite(frame.t) || (has_previous_ && !(frame.t > previous_t_s_))) {
    throw Error("scorer: frame at t = " + std::to_string(frame.t) +
                " s does not come after t = " + std::to_string(previous_t_s_) + " s");
  }
  TickScore out;
  out.t_s = frame.t;
  contacts_.find(frame, tick_contacts_);  // validates the ego and the actors

  // 1. Collisions, near misses and TTC. Contacts come ordered by actor index, hence by id.
  std::vector<std::string> overlapping;
  std::vector<Episode> episodes;
  std::size_t prev_overlap = 0, prev_episode = 0;
  for (const ActorContact& c : tick_contacts_) {
    const Actor& actor = frame.actors[c.actor_index];
    out.min_distance_m = std::min(out.min_distance_m, c.distance_m);
    out.min_ttc_s = std::min(out.min_ttc_s, c.ttc_s);
    if (c.overlapping) {
      const CollisionType type = classify_collision(frame.ego, actor);
      out.collisions.push_back({actor.id, type});
      while (prev_overlap < overlapping_.size() && overlapping_[prev_overlap] < actor.id)
        ++prev_overlap;
      const bool continuing =
          prev_overlap < overlapping_.size() && overlapping_[prev_overlap] == actor.id;
      if (!continuing)
        collisions_.push_back(
            {frame.t, actor.id, actor.kind, type, frame.ego.pose, actor.pose.position()});
      overlapping.push_back(actor.id);
    }
    if (c.distance_m < config_.near_miss_m) {
      // Episodes that end before this id are closed; a near miss is one that never touched.
      while (prev_episode < episodes_.size() && episodes_[prev_episode].actor_id < actor.id) {
        if (!episodes_[prev_episode].collided) ++closed_near_misses_;
        ++prev_episode;
      }
      Episode e{actor.id, c.overlapping};
      if (prev_episode < episodes_.size() && episodes_[prev_episode].actor_id == actor.id) {
        e.collided = e.collided || episodes_[prev_episode].collided;
        ++prev_episode;
      }
      episodes.push_back(std::move(e));
    }
  }
  for (; prev_episode < episodes_.size(); ++prev_episode) {
    if (!episodes_[prev_episode].collided) ++closed_near_misses_;
  }
  overlapping_ = std::move(overlapping);
  episodes_ = std::move(episodes);
  out.collided = !out.collisions.empty();
  min_ttc_s_ = std::min(min_ttc_s_, out.min_ttc_s);

  // 2. Reference: off-road (a) and progress. After the first tick, only the stretch of the
  // route around the last projection is searched.
  const Vec2 centre = frame.ego.pose.position();
  const PolylineProjection proj =
      has_previous_ ? reference_.project_near(centre, last_arc_m_, config_.reference_window_m)
                    : reference_.project(centre);
  if (!has_previous_) first_arc_m_ = proj.arc_length_m;
  last_arc_m_ = proj.arc_length_m;
  out.reference_distance_m = proj.distance_m;
  out.offroad_reference = proj.distance_m > config_.offroad_reference_m;
  out.progress_m = proj.arc_length_m;
  if (route_) {
    const PolylineProjection on_route =
        has_previous_ ? route_->project_near(centre, last_route_arc_m_, config_.reference_window_m)
                      : route_->project(centre);
    if (!has_previous_) first_route_arc_m_ = on_route.arc_length_m;
    last_route_arc_m_ = on_route.arc_length_m;
    out.progress_m = on_route.arc_length_m;
  }

  // 3. Drivable area: off-road (b).
  out.drivable_excess_m = map_->drivable.footprint_excess_m(frame.ego);
  out.offroad_drivable = out.drivable_excess_m > config_.offroad_drivable_m;

  // 4. Red lights: the centre's motion since the last tick against signalized stop lines.
  if (has_previous_) {
    const Vec2 lo = previous_centre_.cwiseMin(centre), hi = previous_centre_.cwiseMax(centre);
    for (const ScoringStopLine& stop : map_->signalized_stop_lines) {
      if (hi.x() < stop.lo.x() || lo.x() > stop.hi.x() || hi.y() < stop.lo.y() ||
          lo.y() > stop.hi.y())
        continue;
      if (!crosses_stop_line(previous_centre_, centre, stop)) continue;
      const auto it = std::lower_bound(
          frame.signals.begin(), frame.signals.end(), stop.line.lane_id,
          [](const SignalState& s, const std::string& id) { return s.lane_id < id; });
      if (it != frame.signals.end() && it->lane_id == stop.line.lane_id &&
          it->color == SignalColor::red) {
        out.red_light_violation = true;
        red_lights_.push_back({frame.t, stop.line.lane_id, centre});
      }
    }
  }

  // 5. The behaviour checks (sim/score/behaviour.hpp).
  behaviour_.add(frame);

  has_previous_ = true;
  previous_t_s_ = frame.t;
  previous_centre_ = centre;
  sample_t_s_.push_back(frame.t);
  sample_positions_.push_back(centre);
  return out;
}

void Scorer::set_route(Polyline route) {
  if (has_previous_) throw Error("Scorer::set_route: called after the first score()");
  route_.emplace(std::move(route));
}

ScenarioScore Scorer::finish() const {
  ScenarioScore out;
  out.collisions = collisions_;
  out.red_lights = red_lights_;
  ClosedLoopExtras& x = out.extras;
  if (has_previous_)
    x.progress_m = route_ ? last_route_arc_m_ - first_route_arc_m_ : last_arc_m_ - first_arc_m_;
  const ComfortStats comfort = comfort_stats(sample_t_s_, sample_positions_);
  if (comfort.max_jerk.valid) x.max_jerk_mps3 = comfort.max_jerk.value;
  if (comfort.max_lat_accel.valid) x.max_lat_accel_mps2 = comfort.max_lat_accel.value;
  x.red_light_violations = static_cast<int>(red_lights_.size());
  x.min_ttc_s = min_ttc_s_;
  x.near_misses = closed_near_misses_;
  for (const Episode& e : episodes_) x.near_misses += e.collided ? 0 : 1;
  x.collisions = static_cast<int>(collisions_.size());
  const BehaviourStats b = behaviour_.finish();
  x.junction_crossed_s = b.junction_crossed_s;
  x.mean_speed_ratio = b.mean_speed_ratio;
  x.start_delay_s = b.start_delay_s;
  return out;
}

void to_json(nlohmann::json& j, const CollisionEvent& e) {
  j = nlohmann::json{{"t_s", e.t_s},
                     {"actor_id", e.actor_id},
                     {"actor_kind", to_string(e.actor_kind)},
                     {"type", to_string(e.type)},
                     {"ego", {{"x", e.ego_pose.x}, {"y", e.ego_pose.y}, {"yaw", e.ego_pose.yaw}}},
                     {"actor", {{"x", e.actor_position.x()}, {"y", e.actor_position.y()}}}};
}

void to_json(nlohmann::json& j, const RedLightEvent& e) {
  j = nlohmann::json{
      {"t_s", e.t_s}, {"lane_id", e.lane_id}, {"x", e.position.x()}, {"y", e.position.y()}};
}

}  // namespace bevsim
