#include "sim/world/world.hpp"

#include <algorithm>
#include <cmath>

namespace bevsim {

double wrap_angle(double rad) {
  constexpr double kTwoPi = 2.0 * M_PI;
  double wrapped = std::fmod(rad + M_PI, kTwoPi);
  if (wrapped <= 0.0) wrapped += kTwoPi;
  return wrapped - M_PI;
}

double fade_out(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return 1.0 - u * u * (3.0 - 2.0 * u);
}

Vec2 Pose::heading() const { return {std::cos(yaw), std::sin(yaw)}; }

bool Pose::is_finite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw); }

Vec2 world_from_body(const Pose& pose, const Vec2& p_body) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  return {pose.x + c * p_body.x() - s * p_body.y(), pose.y + s * p_body.x() + c * p_body.y()};
}

Vec2 body_from_world(const Pose& pose, const Vec2& p_world) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double dx = p_world.x() - pose.x, dy = p_world.y() - pose.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

Pose body_from_world(const Pose& pose, const Pose& other) {
  const Vec2 p = body_from_world(pose, other.position());
  return {p.x(), p.y(), wrap_angle(other.yaw - pose.yaw)};
}

const char* to_string(ActorKind kind) {
  switch (kind) {
    case ActorKind::vehicle: return "vehicle";
    case ActorKind::pedestrian: return "pedestrian";
    case ActorKind::cyclist: return "cyclist";
  }
  return "vehicle";
}

std::optional<ActorKind> actor_kind_from_string(const std::string& s) {
  if (s == "vehicle") return ActorKind::vehicle;
  if (s == "pedestrian") return ActorKind::pedestrian;
  if (s == "cyclist") return ActorKind::cyclist;
  return std::nullopt;
}

const char* to_string(SignalColor color) {
  switch (color) {
    case SignalColor::red: return "red";
    case SignalColor::yellow: return "yellow";
    case SignalColor::green: return "green";
  }
  return "red";
}

std::optional<SignalColor> signal_color_from_string(const std::string& s) {
  if (s == "red") return SignalColor::red;
  if (s == "yellow") return SignalColor::yellow;
  if (s == "green") return SignalColor::green;
  return std::nullopt;
}

std::vector<Vec2> Actor::corners() const {
  const double hl = 0.5 * length, hw = 0.5 * width;
  return {world_from_body(pose, {hl, hw}), world_from_body(pose, {-hl, hw}),
          world_from_body(pose, {-hl, -hw}), world_from_body(pose, {hl, -hw})};
}

double Lane::length() const {
  double total = 0.0;
  for (std::size_t i = 1; i < centreline.size(); ++i) total += (centreline[i] - centreline[i - 1]).norm();
  return total;
}

Polyline offset_polyline(const Polyline& line, double offset) {
  Polyline out;
  const std::size_t n = line.size();
  if (n < 2) return line;
  out.reserve(n);
  auto left_normal = [&](std::size_t a, std::size_t b) -> Vec2 {
    Vec2 d = line[b] - line[a];
    const double len = d.norm();
    if (len < 1e-9) return {0.0, 0.0};
    return Vec2(-d.y(), d.x()) / len;
  };
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 normal;
    if (i == 0) {
      normal = left_normal(0, 1);
    } else if (i == n - 1) {
      normal = left_normal(n - 2, n - 1);
    } else {
      const Vec2 n0 = left_normal(i - 1, i), n1 = left_normal(i, i + 1);
      Vec2 mitre = n0 + n1;
      const double len = mitre.norm();
      if (len < 1e-6) {
        normal = n1;
      } else {
        mitre /= len;
        // Mitre length grows as 1/cos(half angle); cap it so hairpins do not spike.
        const double cos_half = std::max(mitre.dot(n1), 0.25);
        normal = mitre / cos_half;
      }
    }
    out.push_back(line[i] + offset * normal);
  }
  return out;
}

namespace {
Polygon band_polygon(const Polyline& left, const Polyline& right) {
  Polygon poly(left.begin(), left.end());
  poly.insert(poly.end(), right.rbegin(), right.rend());
  return poly;
}
}  // namespace

std::optional<std::size_t> RoadMap::lane_index(const std::string& lane_id) const {
  const auto it = lane_index_.find(lane_id);
  if (it == lane_index_.end()) return std::nullopt;
  return it->second;
}

void RoadMap::finalize() {
  auto by_id = [](const auto& a, const auto& b) { return a.id < b.id; };
  std::sort(lanes.begin(), lanes.end(), by_id);
  std::sort(junctions.begin(), junctions.end(), by_id);
  std::sort(crosswalks.begin(), crosswalks.end(), by_id);
  std::sort(stop_lines.begin(), stop_lines.end(),
            [](const StopLine& a, const StopLine& b) { return a.lane_id < b.lane_id; });
  lane_index_.clear();
  bool any = false;
  Vec2 lo(0, 0), hi(0, 0);
  auto grow = [&](const Vec2& p) {
    if (!any) {
      lo = hi = p;
      any = true;
    }
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    Lane& lane = lanes[i];
    lane_index_[lane.id] = i;
    lane.left_boundary = offset_polyline(lane.centreline, 0.5 * lane.width);
    lane.right_boundary = offset_polyline(lane.centreline, -0.5 * lane.width);
    lane.polygon = band_polygon(lane.left_boundary, lane.right_boundary);
    for (const Vec2& p : lane.polygon) grow(p);
  }
  for (Crosswalk& cw : crosswalks) {
    cw.polygon = band_polygon(offset_polyline(cw.centreline, 0.5 * cw.width),
                              offset_polyline(cw.centreline, -0.5 * cw.width));
    for (const Vec2& p : cw.polygon) grow(p);
  }
  for (const Junction& j : junctions)
    for (const Vec2& p : j.polygon) grow(p);
  min_corner = lo;
  max_corner = hi;
}

}  // namespace bevsim
