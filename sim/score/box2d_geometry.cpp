// The Box2D adapter: the only file of bevsim that includes <box2d/box2d.h>.
//
// Box2D works in float. At SUMO coordinates of a few km a float resolves only ~0.5 mm and its
// arithmetic loses more, so every narrow-phase query is posed in the ego's (or shape A's) body
// frame, computed in double: the boxes Box2D sees are within metres of the origin. The
// broadphase alone keeps world coordinates, where its 0.1 m fattened AABBs make float harmless.
#include <box2d/box2d.h>
// box2d.h leaves out the collision internals this adapter uses.
#include <box2d/b2_distance.h>
#include <box2d/b2_dynamic_tree.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sim/world/error.hpp"
#include "sim/score/scorer.hpp"

namespace bevsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_actor(const Actor& a, const char* role) {
  // Spelled out rather than Pose::is_finite(), which is out of line: this runs for every actor.
  if (!std::isfinite(a.pose.x) || !std::isfinite(a.pose.y) || !std::isfinite(a.pose.yaw) ||
      !std::isfinite(a.speed)) {
    throw Error(std::string("scorer: ") + role + " '" + a.id + "' has a non-finite pose or speed");
  }
  // Box2D needs boxes of positive area (its centroid computation asserts otherwise).
  if (!std::isfinite(a.length) || !std::isfinite(a.width) || !(a.length > 0.01) ||
      !(a.width > 0.01)) {
    throw Error(std::string("scorer: ") + role + " '" + a.id + "' has a size of " +
                std::to_string(a.length) + " x " + std::to_string(a.width) +
                " m (must exceed 1 cm)");
  }
}

// `b`'s footprint as a box in the body frame of `frame_pose`.
b2Transform relative_transform(const Pose& frame_pose, const Pose& b) {
  const Pose rel = body_from_world(frame_pose, b);
  return b2Transform(b2Vec2(static_cast<float>(rel.x), static_cast<float>(rel.y)),
                     b2Rot(static_cast<float>(rel.yaw)));
}

b2PolygonShape box_shape(const Actor& a) {
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(0.5 * a.length), static_cast<float>(0.5 * a.width));
  return shape;
}

double distance_between(const b2PolygonShape& a, const b2Transform& xa, const b2PolygonShape& b,
                        const b2Transform& xb) {
  b2DistanceInput input;
  input.proxyA.Set(&a, 0);
  input.proxyB.Set(&b, 0);
  input.transformA = xa;
  input.transformB = xb;
  input.useRadii = false;  // the geometric boxes, without Box2D's skin
  b2SimplexCache cache;
  cache.count = 0;
  b2DistanceOutput output;
  b2Distance(&output, &cache, &input);
  return output.distance;
}

double bounding_radius(const Actor& a) {
  return 0.5 * std::sqrt(a.length * a.length + a.width * a.width);
}

// Whether the bounding circles of two boxes, at relative position dc and velocity v, touch
// within the horizon. Boxes lie inside their circles, so a "no" here is a "no" for the boxes.
bool circles_meet(const Vec2& dc, const Vec2& v, double r, double horizon_s) {
  const double c = dc.squaredNorm() - r * r;
  if (c <= 0.0) return true;
  const double a = v.squaredNorm(), b = 2.0 * dc.dot(v);
  if (a <= 0.0 || b >= 0.0) return false;  // not approaching
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return false;
  return (-b - std::sqrt(disc)) / (2.0 * a) <= horizon_s;
}

}  // namespace

double footprint_contact_margin_m() { return 2.0 * b2_polygonRadius; }

namespace {

// The two footprints in the frame of a's pose: a's shape at the identity, b's shape and where it is.
struct FootprintPair {
  b2PolygonShape a, b;
  b2Transform identity, b_in_a;
  FootprintPair(const Actor& first, const Actor& second) {
    check_actor(first, "actor");
    check_actor(second, "actor");
    a = box_shape(first);
    b = box_shape(second);
    identity.SetIdentity();
    b_in_a = relative_transform(first.pose, second.pose);
  }
};

}  // namespace

bool footprints_overlap(const Actor& a, const Actor& b) {
  const FootprintPair p(a, b);
  return b2TestOverlap(&p.a, 0, &p.b, 0, p.identity, p.b_in_a);
}

double footprint_distance(const Actor& a, const Actor& b) {
  const FootprintPair p(a, b);
  return distance_between(p.a, p.identity, p.b, p.b_in_a);
}

// ---- ActorContacts --------------------------------------------------------------------------

struct ActorContacts::Impl {
  ScoreConfig config;
  b2DynamicTree tree;

  struct Tracked {
    std::string id;
    std::int32_t proxy = b2_nullNode;
    b2AABB fat;  // world frame, float: the box the proxy was inserted with
  };
  std::vector<Tracked> tracked, next;       // ordered by id
  std::vector<std::size_t> actor_of_proxy;  // proxy id -> index into this frame's actors
  std::vector<std::int32_t> candidates;     // proxies found by the query
  std::vector<std::size_t> order;           // actors by id, when a frame is not sorted
  bool frame_sorted = true;                 // whether this frame's actors are ordered by id
  std::vector<ActorContact> computed;

  // b2DynamicTree::Query's callback.
  bool QueryCallback(std::int32_t proxy) {
    candidates.push_back(proxy);
    return true;
  }

  void sync(const Frame& frame);
  void narrow_phase(const Frame& frame, std::vector<ActorContact>& out);
};

ActorContacts::ActorContacts(const ScoreConfig& config) : impl_(std::make_unique<Impl>()) {
  config.validate();
  impl_->config = config;
}
ActorContacts::~ActorContacts() = default;
ActorContacts::ActorContacts(ActorContacts&&) noexcept = default;
ActorContacts& ActorContacts::operator=(ActorContacts&&) noexcept = default;

// The box a proxy is inserted with: its footprint's box grown by kFatMarginM all round and
// stretched along its velocity over kFatPredictionS.
//
// Why not b2DynamicTree's own fattening: it is tuned for 60 Hz physics steps (0.1 m margin, 4
// steps of predicted displacement, and a proxy is re-inserted once its box trails more than
// 0.4 m behind). At 10 Hz a car moves 1.5 m a tick, so MoveProxy re-inserted nearly every actor
// on every tick (60% of a tick's cost in the benchmark). Scoring queries tens of metres around
// the ego, so boxes metres too large cost nothing there, and with these a constant-velocity
// actor is re-inserted about every 2 s instead.
constexpr float kFatMarginM = 1.0f;
constexpr double kFatPredictionS = 2.0;

b2AABB fattened(const b2AABB& tight, const Actor& a) {
  b2AABB fat;
  fat.lowerBound = tight.lowerBound - b2Vec2(kFatMarginM, kFatMarginM);
  fat.upperBound = tight.upperBound + b2Vec2(kFatMarginM, kFatMarginM);
  const double reach = a.speed * kFatPredictionS;
  const float dx = static_cast<float>(reach * std::cos(a.pose.yaw));
  const float dy = static_cast<float>(reach * std::sin(a.pose.yaw));
  (dx < 0.0f ? fat.lowerBound.x : fat.upperBound.x) += dx;
  (dy < 0.0f ? fat.lowerBound.y : fat.upperBound.y) += dy;
  return fat;
}

// Brings the tree in line with the frame by merging two id-ordered lists: actors that stay are
// left alone while their footprint is inside the box they were inserted with (and re-inserted
// otherwise), new ones are inserted and vanished ones removed. Nothing is rebuilt.
void ActorContacts::Impl::sync(const Frame& frame) {
  const std::vector<Actor>& actors = frame.actors;
  // 1. Checks, before anything changes, so that a bad frame leaves the tree consistent. The
  // common case, the same actors as last tick, is detected on the way: then the frame is
  // ordered by id and has no duplicates, since `tracked` has neither.
  bool same_actors = tracked.size() == actors.size();
  for (std::size_t k = 0; k < actors.size(); ++k) {
    const Actor& a = actors[k];
    // One sum is not finite if any term is not (overflow aside, which check_actor sorts out).
    const double sum = a.pose.x + a.pose.y + a.pose.yaw + a.speed + a.length + a.width;
    if (!std::isfinite(sum) || !(std::min(a.length, a.width) > 0.01)) check_actor(a, "actor");
    same_actors = same_actors && tracked[k].id == a.id;
  }
  auto update = [&](Tracked& t, const Actor& a, std::size_t k, bool known) {
    const b2Vec2 centre(static_cast<float>(a.pose.x), static_cast<float>(a.pose.y));
    // The bounding circle's box needs no trigonometry and holds the box at any heading.
    const float r = static_cast<float>(bounding_radius(a));
    b2AABB tight;
    tight.lowerBound = centre - b2Vec2(r, r);
    tight.upperBound = centre + b2Vec2(r, r);
    if (!known || !t.fat.Contains(tight)) {
      t.fat = fattened(tight, a);
      if (known)
        tree.MoveProxy(t.proxy, t.fat, b2Vec2(0.0f, 0.0f));
      else
        t.proxy = tree.CreateProxy(t.fat, nullptr);
    }
    if (static_cast<std::size_t>(t.proxy) >= actor_of_proxy.size())
      actor_of_proxy.resize(t.proxy + 1);
    actor_of_proxy[t.proxy] = k;
  };
  frame_sorted = true;
  if (same_actors) {
    for (std::size_t k = 0; k < actors.size(); ++k) update(tracked[k], actors[k], k, true);
    return;
  }

  // 2. Actors came or went: merge the two id-ordered lists.
  order.resize(actors.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t k = 1; k < actors.size() && frame_sorted; ++k)
    frame_sorted = actors[k - 1].id < actors[k].id;
  if (!frame_sorted) {
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return actors[a].id < actors[b].id; });
    for (std::size_t k = 1; k < order.size(); ++k) {
      if (actors[order[k - 1]].id == actors[order[k]].id) {
        throw Error("scorer: two actors share the id '" + actors[order[k]].id + "'");
      }
    }
  }
  next.clear();
  std::size_t i = 0;
  for (std::size_t k : order) {
    const Actor& a = actors[k];
    int cmp = -1;
    while (i < tracked.size() && (cmp = tracked[i].id.compare(a.id)) < 0)
      tree.DestroyProxy(tracked[i++].proxy);
    const bool known = i < tracked.size() && cmp == 0;
    Tracked t;
    if (known)
      t = std::move(tracked[i++]);
    else
      t.id = a.id;
    update(t, a, k, known);
    next.push_back(std::move(t));
  }
  while (i < tracked.size()) tree.DestroyProxy(tracked[i++].proxy);
  std::swap(tracked, next);
}

void ActorContacts::Impl::narrow_phase(const Frame& frame, std::vector<ActorContact>& out) {
  const Actor& ego = frame.ego;
  const double r_ego = bounding_radius(ego);
  const double search = config.search_radius_m;

  candidates.clear();
  b2AABB query;
  const float reach = static_cast<float>(r_ego + search);
  const b2Vec2 ego_centre(static_cast<float>(ego.pose.x), static_cast<float>(ego.pose.y));
  query.lowerBound = ego_centre - b2Vec2(reach, reach);
  query.upperBound = ego_centre + b2Vec2(reach, reach);
  tree.Query(this, query);

  const b2PolygonShape ego_shape = box_shape(ego);
  b2Transform identity;
  identity.SetIdentity();
  const double ce = std::cos(ego.pose.yaw), se = std::sin(ego.pose.yaw);
  const Vec2 ego_velocity = ego.speed * Vec2(ce, se);
  const double margin = footprint_contact_margin_m();
  const double horizon = config.ttc_horizon_s;

  computed.clear();
  double nearest = kInf;
  std::size_t nearest_at = 0;
  for (std::int32_t proxy : candidates) {
    const std::size_t k = actor_of_proxy[proxy];
    const Actor& a = frame.actors[k];
    const Vec2 dc = a.pose.position() - ego.pose.position();
    const double r = r_ego + bounding_radius(a);
    const double lower_bound = dc.norm() - r;  // footprints are at least this far apart
    if (lower_bound > search) continue;
    // b2Distance only where its answer can matter: a possible contact or near miss, a possible
    // collision within the TTC horizon, or a possible new nearest actor. The first test needs
    // no trigonometry: the closing speed is at most the sum of the speeds.
    const bool maybe_relevant = lower_bound < config.near_miss_m || lower_bound < nearest;
    if (!maybe_relevant && lower_bound > (std::abs(a.speed) + std::abs(ego.speed)) * horizon)
      continue;
    const double ca = std::cos(a.pose.yaw), sa = std::sin(a.pose.yaw);
    const Vec2 v_rel = a.speed * Vec2(ca, sa) - ego_velocity;
    const bool may_meet = circles_meet(dc, v_rel, r, horizon);
    if (!maybe_relevant && !may_meet) continue;

    ActorContact c;
    c.actor_index = k;
    const b2PolygonShape shape = box_shape(a);
    // The actor in the ego's body frame, from the two headings' sines and cosines.
    b2Transform xf;
    xf.p.Set(static_cast<float>(ce * dc.x() + se * dc.y()),
             static_cast<float>(-se * dc.x() + ce * dc.y()));
    xf.q.c = static_cast<float>(ca * ce + sa * se);
    xf.q.s = static_cast<float>(sa * ce - ca * se);
    c.distance_m = distance_between(ego_shape, identity, shape, xf);
    if (c.distance_m < 2.0 * margin) {
      c.overlapping = b2TestOverlap(&ego_shape, 0, &shape, 0, identity, xf);
    }
    if (c.overlapping) {
      c.distance_m = 0.0;
      c.ttc_s = 0.0;
    } else if (may_meet) {
      c.ttc_s = constant_velocity_ttc(ego, a, horizon);
    }
    if (c.distance_m < nearest) {
      nearest = c.distance_m;
      nearest_at = computed.size();
    }
    computed.push_back(c);
  }

  out.clear();
  for (std::size_t i = 0; i < computed.size(); ++i) {
    const ActorContact& c = computed[i];
    if (c.overlapping || c.distance_m < config.near_miss_m || std::isfinite(c.ttc_s) ||
        i == nearest_at) {
      out.push_back(c);
    }
  }
  // By id (the order the scorer's episode merges rely on), which is by index in a sorted frame.
  if (frame_sorted) {
    std::sort(out.begin(), out.end(), [](const ActorContact& a, const ActorContact& b) {
      return a.actor_index < b.actor_index;
    });
  } else {
    std::sort(out.begin(), out.end(), [&](const ActorContact& a, const ActorContact& b) {
      return frame.actors[a.actor_index].id < frame.actors[b.actor_index].id;
    });
  }
}

void ActorContacts::find(const Frame& frame, std::vector<ActorContact>& out) {
  check_actor(frame.ego, "ego");
  impl_->sync(frame);
  impl_->narrow_phase(frame, out);
}

}  // namespace bevsim
