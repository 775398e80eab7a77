#include "sim/bev/rasterizer.hpp"

#include <cassert>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/bev/kernels.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"

namespace bevsim {

namespace {

// OpenCV's sub-pixel drawing: coordinates are fixed point with this many fraction bits (L5Kit
// uses the same 8). 1/256 px is far below anything visible and leaves 23 integer bits.
constexpr int kShift = 8;
constexpr double kFixedOne = 1 << kShift;
// Fixed-point coordinates are clamped to this many pixels from the raster so that int32 never
// overflows; culling keeps real elements within a few hundred metres, far inside it.
constexpr double kMaxAbsPx = 1 << 20;
// Lanes are cut into pieces of at most this length / number of segments, so that a long,
// finely sampled lane only costs the pieces near the ego.
constexpr double kMaxPieceLengthM = 50.0;
constexpr int kMaxPieceSegments = 32;
// Grid cell size of the spatial index, in m. About a quarter of the default raster.
constexpr double kCellSizeM = 32.0;
constexpr std::size_t kMaxCells = 1u << 20;
// Culling margin in pixels: the anti-aliased fringe of an element reaches about 1 px past it.
constexpr double kCullMarginPx = 2.0;
// Tiles are drawn on a canvas this much larger on every side, so that OpenCV never clips an
// element near a tile's edge (its anti-aliased fringe reaches about 1 px past the element).
constexpr int kTileMarginPx = 8;
// Tiles kept by one map's cache (16 KB each): 16 MB, a strip about 2 km long and 250 m wide at
// 0.5 m/px; a view needs at most 16.
constexpr std::size_t kTileCacheCapacity = 1024;
// Views larger than this many mosaic pixels a side draw the static layer from polygons: the
// mosaic would not stay in cache (2048^2 levels = 4 MB).
constexpr int kMaxMosaicSide = 2048;

// An 8-bit level of an intensity in (0, 1].
std::uint8_t level_of(float intensity) {
  return static_cast<std::uint8_t>(std::lround(static_cast<double>(intensity) * kBevLevels));
}

enum class Layer : std::uint8_t { drivable = 0, boundary = 1, crosswalk = 2 };

}  // namespace

// Box, View and RasterFromWorld are named by BevRasterizer's private members, so they live in
// bev_detail (forward-declared in the header) rather than in an anonymous namespace.
namespace bev_detail {

// Axis-aligned box in world coordinates.
struct Box {
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();
  void grow(const Vec2& p) {
    min_x = std::min(min_x, p.x());
    min_y = std::min(min_y, p.y());
    max_x = std::max(max_x, p.x());
    max_y = std::max(max_y, p.y());
  }
  bool valid() const { return min_x <= max_x && min_y <= max_y; }
};

// A polygon (filled) or an open polyline (stroked) of the static map.
struct Element {
  Layer layer = Layer::drivable;
  std::uint32_t begin = 0;  // first point in StaticMap::points
  std::uint32_t count = 0;
  bool convex = false;  // a convex polygon: drawn with the cheaper cv::fillConvexPoly
  Box box;
};

// The part of the raster's footprint in the world that culling tests against: the rectangle
// [x_lo, x_hi] x [y_lo, y_hi] in the ego frame of `pose`, and its world bounding box.
struct View {
  Pose pose;
  double c = 1.0, s = 0.0;  // cos and sin of pose.yaw
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  Box world;

  View(const Pose& p, const BevConfig& cfg) : pose(p), c(std::cos(p.yaw)), s(std::sin(p.yaw)) {
    const double ps = cfg.pixel_size_m;
    const double u0 = cfg.ego_u_frac * cfg.width_px, v0 = cfg.ego_v_frac * cfg.height_px;
    const double lo_px = -0.5 - kCullMarginPx;
    x_lo = (lo_px - u0) * ps;
    x_hi = (cfg.width_px - 1 + 0.5 + kCullMarginPx - u0) * ps;
    y_lo = (v0 - (cfg.height_px - 1 + 0.5 + kCullMarginPx)) * ps;  // v grows to the ego's right
    y_hi = (v0 - lo_px) * ps;
    for (double x : {x_lo, x_hi})
      for (double y : {y_lo, y_hi}) world.grow(world_from_body(pose, {x, y}));
  }

  // Separating-axis test of a world box against the rotated view rectangle.
  bool overlaps(const Box& b) const {
    if (b.max_x < world.min_x || b.min_x > world.max_x || b.max_y < world.min_y ||
        b.min_y > world.max_y)
      return false;
    const double cx = 0.5 * (b.min_x + b.max_x) - pose.x, cy = 0.5 * (b.min_y + b.max_y) - pose.y;
    const double hx = 0.5 * (b.max_x - b.min_x), hy = 0.5 * (b.max_y - b.min_y);
    const double ex = c * cx + s * cy, ey = -s * cx + c * cy;  // box centre in the ego frame
    const double rx = hx * std::abs(c) + hy * std::abs(s);     // box half-extent along ego x
    const double ry = hx * std::abs(s) + hy * std::abs(c);     // and along ego y
    return ex + rx >= x_lo && ex - rx <= x_hi && ey + ry >= y_lo && ey - ry <= y_hi;
  }
};

// raster_from_world in fixed point: (U, V) = 256 * (u, v).
struct RasterFromWorld {
  double a00, a01, a02, a10, a11, a12;

  RasterFromWorld(const Pose& ego, const BevConfig& cfg)
      : RasterFromWorld(ego, cfg.ego_u_frac * cfg.width_px, cfg.ego_v_frac * cfg.height_px,
                        cfg.pixel_size_m) {}
  // The ego centre at pixel (u0, v0), ps metres per pixel.
  RasterFromWorld(const Pose& ego, double u0, double v0, double ps) {
    const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
    const double k = kFixedOne / ps;
    // u = u0 + ( c dx + s dy) / ps      (ego x forward -> +u)
    // v = v0 + ( s dx - c dy) / ps      (ego y left    -> -v)
    a00 = c * k;
    a01 = s * k;
    a02 = u0 * kFixedOne - (c * ego.x + s * ego.y) * k;
    a10 = s * k;
    a11 = -c * k;
    a12 = v0 * kFixedOne - (s * ego.x - c * ego.y) * k;
  }
};

}  // namespace bev_detail

namespace {

using bev_detail::Box;
using bev_detail::Element;
using bev_detail::RasterFromWorld;
using bev_detail::View;

// Rounds a fixed-point coordinate to int, clamped so that the int never overflows. The bias
// makes the truncating cast a floor for every clamped value, which is faster than lround.
inline int to_fixed(double f) {
  constexpr double kLimit = kMaxAbsPx * kFixedOne;
  constexpr double kBias = 4.0 * kLimit;
  f = std::min(std::max(f, -kLimit), kLimit);
  return static_cast<int>(static_cast<std::int64_t>(f + kBias + 0.5) -
                          static_cast<std::int64_t>(kBias));
}

void check_finite_pose(const Pose& pose, const char* where) {
  if (!pose.is_finite())
    throw Error(std::string("BevRasterizer::") + where + ": ego pose is not finite");
}

void check_intensity(const char* name, float value) {
  if (!(std::isfinite(value) && value > 0.0f && value <= 1.0f))
    throw Error(std::string("BevConfig.") + name + ": must be in (0, 1], got " +
                std::to_string(value));
}

}  // namespace

float bev_level_value(std::uint8_t q) {
  return static_cast<float>(q) / static_cast<float>(kBevLevels);
}

void BevConfig::validate() const {
  auto fail = [](const char* field, const std::string& why) {
    throw Error(std::string("BevConfig.") + field + ": " + why);
  };
  if (width_px < 8 || width_px > 4096)
    fail("width_px", "must be in [8, 4096], got " + std::to_string(width_px));
  if (height_px < 8 || height_px > 4096)
    fail("height_px", "must be in [8, 4096], got " + std::to_string(height_px));
  if (!(std::isfinite(pixel_size_m) && pixel_size_m > 0.0))
    fail("pixel_size_m", "must be finite and > 0, got " + std::to_string(pixel_size_m));
  if (!(ego_u_frac >= 0.0 && ego_u_frac <= 1.0))
    fail("ego_u_frac", "must be in [0, 1], got " + std::to_string(ego_u_frac));
  if (!(ego_v_frac >= 0.0 && ego_v_frac <= 1.0))
    fail("ego_v_frac", "must be in [0, 1], got " + std::to_string(ego_v_frac));
  check_intensity("drivable", drivable);
  check_intensity("lane_boundary", lane_boundary);
  check_intensity("crosswalk", crosswalk);
  check_intensity("vehicle", vehicle);
  check_intensity("vulnerable", vulnerable);
  check_intensity("ego", ego);
  check_intensity("red", red);
  check_intensity("yellow", yellow);
  check_intensity("green", green);
  check_intensity("route", route);
  if (!(std::isfinite(signal_length_m) && signal_length_m > 0.0))
    fail("signal_length_m", "must be finite and > 0, got " + std::to_string(signal_length_m));
  if (!(std::isfinite(min_actor_extent_m) && min_actor_extent_m >= 0.0))
    fail("min_actor_extent_m",
         "must be finite and >= 0, got " + std::to_string(min_actor_extent_m));
}

// ---------------------------------------------------------------------------------------------
// The static map, prepared once per RoadMap.

struct BevRasterizer::StaticMap {
  std::vector<Vec2> points;       // world frame, shared by all elements
  std::vector<Element> elements;  // in painting order: drivable, boundaries, crosswalks
  // Uniform grid over element boxes (CSR: the elements of cell i are
  // cell_items[cell_start[i] .. cell_start[i + 1])).
  double grid_x0 = 0, grid_y0 = 0, cell_m = kCellSizeM;
  int nx = 0, ny = 0;
  std::vector<std::uint32_t> cell_start, cell_items;
  // The signal stretch of each lane id: an element (a polygon in `points`), or -1 when the lane
  // is not drivable and is never coloured.
  std::vector<Element> stretches;
  std::unordered_map<std::string, int> stretch_of_lane;

  std::uint32_t add_points(const std::vector<Vec2>& pts, Layer layer, std::vector<Element>& out) {
    Element e;
    e.layer = layer;
    e.begin = static_cast<std::uint32_t>(points.size());
    e.count = static_cast<std::uint32_t>(pts.size());
    for (const Vec2& p : pts) {
      points.push_back(p);
      e.box.grow(p);
    }
    if (layer != Layer::boundary && pts.size() >= 3) {
      // Relative to the first point, so that float keeps centimetres in a large network.
      std::vector<cv::Point2f> rel;
      for (const Vec2& p : pts)
        rel.emplace_back(static_cast<float>(p.x() - pts[0].x()),
                         static_cast<float>(p.y() - pts[0].y()));
      e.convex = cv::isContourConvex(rel);
    }
    out.push_back(e);
    return static_cast<std::uint32_t>(out.size() - 1);
  }

  void build(const RoadMap& map, const BevConfig& cfg);
  void build_grid();
};

namespace {

// Splits segment indices [0, n-1) of a polyline into runs of at most kMaxPieceSegments segments
// and about kMaxPieceLengthM metres. Returns the vertex index where each run starts, plus n-1.
std::vector<std::size_t> piece_breaks(const Polyline& line) {
  std::vector<std::size_t> breaks{0};
  double length = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) {
    length += (line[i] - line[i - 1]).norm();
    const bool last = i + 1 == line.size();
    if (!last && (length >= kMaxPieceLengthM || i - breaks.back() >= kMaxPieceSegments)) {
      breaks.push_back(i);
      length = 0.0;
    }
  }
  breaks.push_back(line.size() - 1);
  return breaks;
}

bool all_finite(const std::vector<Vec2>& pts) {
  return std::all_of(pts.begin(), pts.end(), [](const Vec2& p) { return p.allFinite(); });
}

// The last `length_m` metres of a polyline (the whole line when shorter).
Polyline tail_of(const Polyline& line, double length_m) {
  double remaining = length_m;
  for (std::size_t i = line.size() - 1; i > 0; --i) {
    const double seg = (line[i] - line[i - 1]).norm();
    if (seg >= remaining) {
      Polyline tail;
      const double t = seg > 0.0 ? remaining / seg : 0.0;
      tail.push_back(line[i] + t * (line[i - 1] - line[i]));
      tail.insert(tail.end(), line.begin() + static_cast<std::ptrdiff_t>(i), line.end());
      return tail;
    }
    remaining -= seg;
  }
  return line;
}

// Identity of a boundary up to direction, for dropping the copy that neighbouring lanes share.
// Points are compared on a 5 cm grid.
std::string boundary_key(const Polyline& line) {
  auto q = [](double v) { return static_cast<long long>(std::llround(v * 20.0)); };
  std::vector<long long> fwd, bwd;
  for (const Vec2& p : line) {
    fwd.push_back(q(p.x()));
    fwd.push_back(q(p.y()));
  }
  for (auto it = line.rbegin(); it != line.rend(); ++it) {
    bwd.push_back(q(it->x()));
    bwd.push_back(q(it->y()));
  }
  const std::vector<long long>& key = std::min(fwd, bwd);
  return std::string(reinterpret_cast<const char*>(key.data()), key.size() * sizeof(long long));
}

// SUMO names lane k of edge E "E_k", k = 0 the rightmost. -1 when `lane` is not named so.
int lane_number(const Lane& lane) {
  const std::string prefix = lane.edge_id + "_";
  if (lane.id.size() <= prefix.size() || lane.id.compare(0, prefix.size(), prefix) != 0) return -1;
  int k = 0;
  for (std::size_t i = prefix.size(); i < lane.id.size(); ++i) {
    if (lane.id[i] < '0' || lane.id[i] > '9' || k > 100000) return -1;
    k = 10 * k + (lane.id[i] - '0');
  }
  return k;
}

// Two polylines that are the same line, point by point, within 10 cm.
bool same_line(const Polyline& a, const Polyline& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if ((a[i] - b[i]).squaredNorm() > 0.01) return false;
  return true;
}

bool band_ok(const Lane& lane) {
  return lane.left_boundary.size() >= 2 &&
         lane.left_boundary.size() == lane.right_boundary.size() &&
         all_finite(lane.left_boundary) && all_finite(lane.right_boundary);
}

// A junction polygon prepared for point-in-polygon tests: its box, and its outline relative
// to its first vertex (float keeps centimetres there even in a large network).
struct JunctionArea {
  const Polygon* polygon = nullptr;
  Box box;
  Vec2 origin;
  std::vector<cv::Point2f> outline;

  explicit JunctionArea(const Polygon& p) : polygon(&p), origin(p.front()) {
    for (const Vec2& v : p) {
      box.grow(v);
      outline.emplace_back(static_cast<float>(v.x() - origin.x()),
                           static_cast<float>(v.y() - origin.y()));
    }
  }

  // Whether every vertex of `poly` lies inside the junction, or within 0.3 m of it.
  bool covers(const Polygon& poly) const {
    constexpr double kTolM = 0.3;
    for (const Vec2& p : poly)
      if (p.x() < box.min_x - kTolM || p.x() > box.max_x + kTolM || p.y() < box.min_y - kTolM ||
          p.y() > box.max_y + kTolM)
        return false;
    for (const Vec2& p : poly) {
      const cv::Point2f q(static_cast<float>(p.x() - origin.x()),
                          static_cast<float>(p.y() - origin.y()));
      if (cv::pointPolygonTest(outline, q, /*measureDist=*/true) < -kTolM) return false;
    }
    return true;
  }
};

}  // namespace

void BevRasterizer::StaticMap::build(const RoadMap& map, const BevConfig& cfg) {
  // 1. Drivable area. Filling is the costliest part of a frame, mostly in the anti-aliased
  // edges, so the area is drawn with as few polygon edges as the map allows:
  //  - the lanes of one edge that lie side by side become one band (its outer boundaries),
  //  - internal lanes inside their junction's polygon are left out: the junction covers them.
  auto add_band = [&](const Polyline& right, const Polyline& left, const Polyline& centre) {
    const std::vector<std::size_t> breaks =
        piece_breaks(centre.size() == left.size() ? centre : left);
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
      std::vector<Vec2> poly(left.begin() + breaks[k], left.begin() + breaks[k + 1] + 1);
      for (std::size_t i = breaks[k + 1] + 1; i-- > breaks[k];) poly.push_back(right[i]);
      add_points(poly, Layer::drivable, elements);
    }
  };
  std::vector<JunctionArea> junction_areas;
  for (const Junction& j : map.junctions)
    if (j.polygon.size() >= 3 && all_finite(j.polygon)) junction_areas.emplace_back(j.polygon);
  std::unordered_map<std::string, std::vector<std::pair<int, const Lane*>>> edges;
  std::vector<std::string> edge_order;
  for (const Lane& lane : map.lanes) {
    if (!lane.drivable) continue;
    const int number = lane.internal ? -1 : lane_number(lane);
    if (band_ok(lane) && number >= 0) {
      auto [it, fresh] = edges.try_emplace(lane.edge_id);
      if (fresh) edge_order.push_back(lane.edge_id);
      it->second.emplace_back(number, &lane);
      continue;
    }
    if (band_ok(lane)) {
      const bool covered =
          lane.internal &&
          std::any_of(junction_areas.begin(), junction_areas.end(),
                      [&](const JunctionArea& j) { return j.covers(lane.polygon); });
      if (!covered) add_band(lane.right_boundary, lane.left_boundary, lane.centreline);
    } else if (lane.polygon.size() >= 3 && all_finite(lane.polygon)) {
      add_points(lane.polygon, Layer::drivable, elements);
    }
  }
  for (const std::string& edge_id : edge_order) {
    auto& lanes = edges[edge_id];
    std::sort(lanes.begin(), lanes.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    // Runs of neighbours: lane k+1 starts where lane k's left boundary is.
    std::size_t first = 0;
    for (std::size_t k = 1; k <= lanes.size(); ++k) {
      const bool joined =
          k < lanes.size() && lanes[k].first == lanes[k - 1].first + 1 &&
          same_line(lanes[k - 1].second->left_boundary, lanes[k].second->right_boundary);
      if (joined) continue;
      const Lane& rightmost = *lanes[first].second;
      const Lane& leftmost = *lanes[k - 1].second;
      add_band(rightmost.right_boundary, leftmost.left_boundary, rightmost.centreline);
      first = k;
    }
  }
  for (const JunctionArea& j : junction_areas) add_points(*j.polygon, Layer::drivable, elements);

  // 2. Lane boundaries of the drivable lanes outside junctions. Inside a junction the internal
  // lanes cross each other and their boundaries would be a web of lines that marks nothing on
  // the ground; the junction reads as plain drivable area instead.
  std::unordered_set<std::string> seen;
  for (const Lane& lane : map.lanes) {
    if (!lane.drivable || lane.internal) continue;
    for (const Polyline* side : {&lane.left_boundary, &lane.right_boundary}) {
      if (side->size() < 2 || !all_finite(*side)) continue;
      if (!seen.insert(boundary_key(*side)).second) continue;
      const std::vector<std::size_t> breaks = piece_breaks(*side);
      for (std::size_t k = 0; k + 1 < breaks.size(); ++k)
        add_points(std::vector<Vec2>(side->begin() + breaks[k], side->begin() + breaks[k + 1] + 1),
                   Layer::boundary, elements);
    }
  }

  // 3. Crosswalks, painted last.
  for (const Crosswalk& cw : map.crosswalks)
    if (cw.polygon.size() >= 3 && all_finite(cw.polygon))
      add_points(cw.polygon, Layer::crosswalk, elements);

  // Signal stretches: the last signal_length_m of each drivable lane, ending at its stop line.
  for (const Lane& lane : map.lanes) {
    int index = -1;
    if (lane.drivable && lane.centreline.size() >= 2 && all_finite(lane.centreline)) {
      const Polyline tail = tail_of(lane.centreline, cfg.signal_length_m);
      const Polyline left = offset_polyline(tail, 0.5 * lane.width);
      const Polyline right = offset_polyline(tail, -0.5 * lane.width);
      std::vector<Vec2> poly(left.begin(), left.end());
      poly.insert(poly.end(), right.rbegin(), right.rend());
      index = static_cast<int>(add_points(poly, Layer::drivable, stretches));
    }
    stretch_of_lane[lane.id] = index;
  }

  build_grid();
}

void BevRasterizer::StaticMap::build_grid() {
  Box all;
  for (const Element& e : elements) {
    all.grow({e.box.min_x, e.box.min_y});
    all.grow({e.box.max_x, e.box.max_y});
  }
  if (!all.valid()) {
    nx = ny = 0;
    cell_start.assign(1, 0);
    return;
  }
  // Coarsen the grid for very large maps so that the index stays small.
  cell_m = kCellSizeM;
  const double w = all.max_x - all.min_x, h = all.max_y - all.min_y;
  while ((std::floor(w / cell_m) + 1) * (std::floor(h / cell_m) + 1) >
         static_cast<double>(kMaxCells))
    cell_m *= 2.0;
  grid_x0 = all.min_x;
  grid_y0 = all.min_y;
  nx = static_cast<int>(w / cell_m) + 1;
  ny = static_cast<int>(h / cell_m) + 1;
  auto cell_range = [&](const Box& b, int& i0, int& i1, int& j0, int& j1) {
    i0 = std::clamp(static_cast<int>((b.min_x - grid_x0) / cell_m), 0, nx - 1);
    i1 = std::clamp(static_cast<int>((b.max_x - grid_x0) / cell_m), 0, nx - 1);
    j0 = std::clamp(static_cast<int>((b.min_y - grid_y0) / cell_m), 0, ny - 1);
    j1 = std::clamp(static_cast<int>((b.max_y - grid_y0) / cell_m), 0, ny - 1);
  };
  std::vector<std::uint32_t> counts(static_cast<std::size_t>(nx) * ny + 1, 0);
  for (const Element& e : elements) {
    int i0, i1, j0, j1;
    cell_range(e.box, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) ++counts[static_cast<std::size_t>(j) * nx + i + 1];
  }
  for (std::size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
  cell_start = counts;
  cell_items.assign(counts.back(), 0);
  for (std::uint32_t id = 0; id < elements.size(); ++id) {
    int i0, i1, j0, j1;
    cell_range(elements[id].box, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        cell_items[counts[static_cast<std::size_t>(j) * nx + i]++] = id;
  }
}

// ---------------------------------------------------------------------------------------------

BevRasterizer::BevRasterizer(const RoadMap& map, const BevConfig& config) : config_(config) {
  config_.validate();
  auto built = std::make_shared<StaticMap>();
  built->build(map, config_);
  map_ = std::move(built);
  const std::size_t plane = static_cast<std::size_t>(config_.width_px) * config_.height_px;
  planes_[Bev::kRoad].assign(plane, 0);
  for (int c : {Bev::kActors, Bev::kSignals}) planes_[c].assign(plane + bev_detail::kPlanePad, 0);
  for (DynSpans& spans : spans_) {  // nothing painted yet
    spans.lo.assign(config_.height_px, config_.width_px);
    spans.hi.assign(config_.height_px, -1);
  }
  visit_stamp_.assign(map_->elements.size(), 0);
  if (config_.env_source == BevEnvSource::tiles) {
    // The mosaic needs as many tiles a side as the view's rotated footprint can touch: its
    // diagonal, the sampler's margin and one tile for the misalignment (a power of two).
    const double diag = std::hypot(config_.width_px - 1.0, config_.height_px - 1.0);
    const int needed = static_cast<int>(std::floor((diag + 3.0) / bev_detail::kTilePx)) + 2;
    int n = 1, log2 = 0;
    while (n < needed) {
      n *= 2;
      ++log2;
    }
    if (n * bev_detail::kTilePx <= kMaxMosaicSide) {
      mosaic_tiles_ = n;
      mosaic_log2_ = log2 + 7;  // kTilePx = 2^7
      static_assert(bev_detail::kTilePx == 128, "mosaic_log2_ assumes 128 px tiles");
      const std::size_t side = static_cast<std::size_t>(n) * bev_detail::kTilePx;
      mosaic_.assign(side * side + bev_detail::kMosaicPad, 0);
      const std::size_t squares = side / bev_detail::kUniformPx;
      mosaic_uniform_.assign(squares * squares, 0);
      mosaic_uniform_quad_.assign(squares * squares, 0.0f);
      slot_tags_.assign(static_cast<std::size_t>(n) * n, SlotTag{});
      tiles_ = std::make_shared<bev_detail::TileCache>(kTileCacheCapacity);
    }
  }
}

bool BevRasterizer::uses_tiles() const { return tiles_ != nullptr; }

bev_detail::MosaicView BevRasterizer::mosaic_view() const {
  return {mosaic_.data(), mosaic_uniform_.data(), mosaic_uniform_quad_.data(), mosaic_log2_};
}

void BevRasterizer::cull(const Box& world_box, const View* view) {
  // Grid cells under the box, then an exact test: the view's rotated rectangle when given, else
  // the box itself. A stamp per element drops the duplicates of elements that span several
  // cells.
  const StaticMap& m = *map_;
  visible_.clear();
  if (++query_ == 0) {  // the stamp wrapped: forget every old visit
    std::fill(visit_stamp_.begin(), visit_stamp_.end(), 0);
    query_ = 1;
  }
  if (m.nx == 0) return;
  const int i0 =
      std::max(0, static_cast<int>(std::floor((world_box.min_x - m.grid_x0) / m.cell_m)));
  const int i1 =
      std::min(m.nx - 1, static_cast<int>(std::floor((world_box.max_x - m.grid_x0) / m.cell_m)));
  const int j0 =
      std::max(0, static_cast<int>(std::floor((world_box.min_y - m.grid_y0) / m.cell_m)));
  const int j1 =
      std::min(m.ny - 1, static_cast<int>(std::floor((world_box.max_y - m.grid_y0) / m.cell_m)));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const std::size_t cell = static_cast<std::size_t>(j) * m.nx + i;
      for (std::uint32_t k = m.cell_start[cell]; k < m.cell_start[cell + 1]; ++k) {
        const std::uint32_t id = m.cell_items[k];
        if (visit_stamp_[id] == query_) continue;
        visit_stamp_[id] = query_;
        const Box& b = m.elements[id].box;
        const bool hit = view ? view->overlaps(b)
                              : !(b.max_x < world_box.min_x || b.min_x > world_box.max_x ||
                                  b.max_y < world_box.min_y || b.min_y > world_box.max_y);
        if (hit) visible_.push_back(id);
      }
    }
  }
}

void BevRasterizer::draw_elements(const RasterFromWorld& t, cv::Mat& target) {
  // Element ids are in painting order (drivable, boundaries, crosswalks), so sorting restores
  // the priority and makes the result independent of the grid's visiting order. Each layer has
  // its own level; a later layer overwrites.
  std::sort(visible_.begin(), visible_.end());
  const StaticMap& m = *map_;
  const std::uint8_t levels[3] = {level_of(config_.drivable), level_of(config_.lane_boundary),
                                  level_of(config_.crosswalk)};
  for (const std::uint32_t id : visible_) {
    const Element& e = m.elements[id];
    points_.resize(2 * static_cast<std::size_t>(e.count));
    const Vec2* src = m.points.data() + e.begin;
    for (std::uint32_t i = 0; i < e.count; ++i) {
      const double x = src[i].x(), y = src[i].y();
      points_[2 * i] = to_fixed(t.a00 * x + t.a01 * y + t.a02);
      points_[2 * i + 1] = to_fixed(t.a10 * x + t.a11 * y + t.a12);
    }
    const cv::Point* pts = reinterpret_cast<const cv::Point*>(points_.data());
    const int n = static_cast<int>(e.count);
    const cv::Scalar color(levels[static_cast<int>(e.layer)]);
    if (e.layer == Layer::boundary) {
      cv::polylines(target, &pts, &n, 1, /*isClosed=*/false, color, 1, cv::LINE_AA, kShift);
    } else if (e.convex) {
      cv::fillConvexPoly(target, pts, n, color, cv::LINE_AA, kShift);
    } else {
      cv::fillPoly(target, &pts, &n, 1, color, cv::LINE_AA, kShift);
    }
  }
}

void BevRasterizer::draw_env(const Pose& ego_pose) {
  const int w = config_.width_px, h = config_.height_px;
  std::vector<std::uint8_t>& plane = planes_[Bev::kRoad];
  std::fill(plane.begin(), plane.end(), 0);
  cv::Mat road(h, w, CV_8UC1, plane.data());
  const View view(ego_pose, config_);
  cull(view.world, &view);
  stats_.map_elements_drawn = static_cast<int>(visible_.size());
  stats_.tiles_rendered = 0;
  draw_elements(RasterFromWorld(ego_pose, config_), road);
}

std::shared_ptr<const bev_detail::Tile> BevRasterizer::render_tile(int tx, int ty) {
  // The tile is drawn on a canvas kTileMarginPx larger on every side and cut out of it, so that
  // no element is clipped near the tile's edge and neighbouring tiles join without a seam.
  constexpr int T = bev_detail::kTilePx, margin = kTileMarginPx, side = T + 2 * margin;
  const double ps = config_.pixel_size_m;
  const double gx0 = static_cast<double>(tx) * T - margin;  // global pixel of canvas column 0
  const double gy0 = static_cast<double>(ty) * T - margin;
  Box box;  // the canvas in world metres, plus the culling margin
  box.grow({(gx0 - kCullMarginPx) * ps, -(gy0 + side + kCullMarginPx) * ps});
  box.grow({(gx0 + side + kCullMarginPx) * ps, -(gy0 - kCullMarginPx) * ps});
  cull(box, nullptr);
  auto tile = std::make_shared<bev_detail::Tile>();
  if (visible_.empty()) return tile;
  canvas_.assign(static_cast<std::size_t>(side) * side, 0);
  cv::Mat canvas(side, side, CV_8UC1, canvas_.data());
  // Global pixel (gx, gy) has its centre at world ((gx + 0.5) ps, -(gy + 0.5) ps), so the world
  // origin sits at canvas pixel (-0.5 - gx0, -0.5 - gy0), the canvas facing east (+u) like an
  // ego at yaw 0.
  draw_elements(RasterFromWorld(Pose{0.0, 0.0, 0.0}, -0.5 - gx0, -0.5 - gy0, ps), canvas);
  tile->empty = false;
  tile->levels.resize(static_cast<std::size_t>(T) * T);
  for (int r = 0; r < T; ++r)
    std::memcpy(tile->levels.data() + static_cast<std::size_t>(r) * T,
                canvas_.data() + static_cast<std::size_t>(r + margin) * side + margin, T);
  constexpr int U = bev_detail::kUniformPx, squares = T / U;
  tile->uniform.assign(static_cast<std::size_t>(squares) * squares, -1);
  for (int sr = 0; sr < squares; ++sr)
    for (int sc = 0; sc < squares; ++sc) {
      const std::uint8_t* first =
          tile->levels.data() + static_cast<std::size_t>(sr * U) * T + sc * U;
      bool same = true;
      for (int r = 0; r < U && same; ++r)
        for (int c = 0; c < U && same; ++c) same = first[r * T + c] == first[0];
      if (same) tile->uniform[static_cast<std::size_t>(sr) * squares + sc] = first[0];
    }
  ++stats_.tiles_rendered;
  return tile;
}

bev_detail::NearestMap BevRasterizer::fill_mosaic(const Pose& ego_pose) {
  constexpr int T = bev_detail::kTilePx;
  const int w = config_.width_px, h = config_.height_px, n = mosaic_tiles_;
  const std::int64_t side = static_cast<std::int64_t>(n) * T;
  const double ps = config_.pixel_size_m;
  const double c = std::cos(ego_pose.yaw), s = std::sin(ego_pose.yaw);
  const double u0 = config_.ego_u_frac * w, v0 = config_.ego_v_frac * h;
  // View pixel (u, v) is the world point ego + R(yaw) ((u - u0) ps, (v0 - v) ps), which lies in
  // global pixel (floor(lx), floor(ly)) with
  //   lx = ex + c (u - u0) - s (v0 - v),  ly = ey - s (u - u0) - c (v0 - v),
  // ex = x / ps and ey = -y / ps the ego's position in global pixels: the nearest tile pixel.
  const double ex = ego_pose.x / ps, ey = -ego_pose.y / ps;
  const double lx00 = ex - c * u0 - s * v0, ly00 = ey + s * u0 - c * v0;  // at (u, v) = (0, 0)
  // 1. The tiles under the view: its corners, one pixel of margin for the fixed-point rounding.
  double lx_lo = lx00, lx_hi = lx00, ly_lo = ly00, ly_hi = ly00;
  for (const double u : {0.0, w - 1.0})
    for (const double v : {0.0, h - 1.0}) {
      const double lx = lx00 + c * u + s * v, ly = ly00 - s * u + c * v;
      lx_lo = std::min(lx_lo, lx);
      lx_hi = std::max(lx_hi, lx);
      ly_lo = std::min(ly_lo, ly);
      ly_hi = std::max(ly_hi, ly);
    }
  auto tile_of = [](double px) {
    return static_cast<int>(std::floor(px / static_cast<double>(bev_detail::kTilePx)));
  };
  const int tx0 = tile_of(std::floor(lx_lo) - 1), tx1 = tile_of(std::floor(lx_hi) + 1);
  const int ty0 = tile_of(std::floor(ly_lo) - 1), ty1 = tile_of(std::floor(ly_hi) + 1);
  assert(tx1 - tx0 < n && ty1 - ty0 < n);  // the constructor sized the mosaic for this
  // 2. Every tile in its slot: only the tiles the view newly reaches are fetched (and rendered
  // the first time any copy of this rasterizer needs them).
  stats_.tiles_rendered = 0;
  bool slots_changed = false;
  for (int ty = ty0; ty <= ty1; ++ty)
    for (int tx = tx0; tx <= tx1; ++tx) {
      const int sx = tx & (n - 1), sy = ty & (n - 1);
      SlotTag& tag = slot_tags_[static_cast<std::size_t>(sy) * n + sx];
      if (tag.filled && tag.tx == tx && tag.ty == ty) continue;
      std::shared_ptr<const bev_detail::Tile> tile = tiles_->find(tx, ty);
      if (!tile) tile = tiles_->insert(tx, ty, render_tile(tx, ty));
      // The slot's 16 x 16 blocks of 8 x 8 pixels, one 8-byte row at a time.
      constexpr int B = bev_detail::kBlockPx;
      for (int br = 0; br < T / B; ++br)
        for (int bc = 0; bc < T / B; ++bc) {
          std::uint8_t* dst = mosaic_.data() + bev_detail::mosaic_offset(
                                                   mosaic_log2_, sx * T + bc * B, sy * T + br * B);
          if (tile->empty) {
            std::memset(dst, 0, B * B);
            continue;
          }
          for (int r = 0; r < B; ++r)
            std::memcpy(dst + r * B,
                        tile->levels.data() + static_cast<std::size_t>(br * B + r) * T + bc * B, B);
        }
      constexpr int U = bev_detail::kUniformPx, squares = T / U;
      const int row_squares = n * squares;
      for (int sr = 0; sr < squares; ++sr)
        for (int sc = 0; sc < squares; ++sc)
          mosaic_uniform_[static_cast<std::size_t>(sy * squares + sr) * row_squares + sx * squares +
                          sc] =
              tile->empty ? 0 : tile->uniform[static_cast<std::size_t>(sr) * squares + sc];
      tag = {tx, ty, true};
      slots_changed = true;
    }
  if (slots_changed)
    bev_detail::uniform_quads(mosaic_uniform_.data(), mosaic_log2_, mosaic_uniform_quad_.data());
  // 3. Sample. Fixed point relative to a multiple of the mosaic side, so that the numbers stay
  // small anywhere in a large network and "mod side" is a mask.
  const double base_x = std::floor(tx0 / static_cast<double>(n)) * static_cast<double>(side);
  const double base_y = std::floor(ty0 / static_cast<double>(n)) * static_cast<double>(side);
  constexpr double kOne = 65536.0;
  bev_detail::NearestMap map;
  map.fx0 = static_cast<std::int32_t>(std::llround((lx00 - base_x) * kOne));
  map.fy0 = static_cast<std::int32_t>(std::llround((ly00 - base_y) * kOne));
  map.dxu = static_cast<std::int32_t>(std::llround(c * kOne));
  map.dxv = static_cast<std::int32_t>(std::llround(s * kOne));
  map.dyu = static_cast<std::int32_t>(std::llround(-s * kOne));
  map.dyv = static_cast<std::int32_t>(std::llround(c * kOne));
  // 4. The stats still count the map elements in view, as drawing would.
  const View view(ego_pose, config_);
  cull(view.world, &view);
  stats_.map_elements_drawn = static_cast<int>(visible_.size());
  return map;
}

namespace {

constexpr double kFringeReachPx = 1.15;

// Prepares the polygon (u[i], v[i]), i < n (n = 3 or 4, either winding) for fill_quad on an
// h-row raster, with the anti-aliasing of the dynamic layer: alpha = clamp(kFringeReachPx + d,
// 0, 1), d the signed distance in pixels from the pixel centre to the polygon (its smallest edge
// distance, > 0 inside). Every pixel centre inside the polygon or within 0.15 px of it gets the
// level exactly, and the fringe fades out linearly to 1.15 px outside. That is the edge profile
// of OpenCV's LINE_AA fill, which the rasterizer used before (measured on rotated boxes: 0.5 at
// 0.65 px outside, 0.1 to 0.15 at 1.1 px, nothing past 1.5 px). The blend is OpenCV's too.
// False when the polygon is degenerate (no area) or, for n = 4, not convex.
bool prepare_quad(const double* u, const double* v, int n, int h, bev_detail::QuadCoverage& q) {
  double area2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    area2 += u[i] * v[j] - u[j] * v[i];
  }
  if (!(std::abs(area2) > 1e-9)) return false;
  const double side = area2 > 0.0 ? 1.0 : -1.0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n, k = (i + 2) % n;
    const double ex = u[j] - u[i], ey = v[j] - v[i];
    // Convex: every turn goes the way of the winding.
    if (side * (ex * (v[k] - v[j]) - ey * (u[k] - u[j])) < 0.0) return false;
    const double len = std::hypot(ex, ey);
    if (!(len > 0.0)) return false;
    q.nx[i] = -side * ey / len;
    q.ny[i] = side * ex / len;
    q.c[i] = kFringeReachPx - (q.nx[i] * u[i] + q.ny[i] * v[i]);
  }
  for (int i = n; i < 4; ++i) {
    q.nx[i] = q.nx[0];
    q.ny[i] = q.ny[0];
    q.c[i] = q.c[0];
  }
  for (int i = 0; i < 4; ++i) q.inv_nx[i] = std::abs(q.nx[i]) > 1e-9 ? 1.0 / q.nx[i] : 0.0;
  q.u_lo = *std::min_element(u, u + n) - kFringeReachPx;
  q.u_hi = *std::max_element(u, u + n) + kFringeReachPx;
  q.narrow = std::floor(q.u_hi) - std::ceil(q.u_lo) < 16.0;
  q.v0 = std::max(0, static_cast<int>(std::ceil(*std::min_element(v, v + n) - kFringeReachPx)));
  q.v1 =
      std::min(h - 1, static_cast<int>(std::floor(*std::max_element(v, v + n) + kFringeReachPx)));
  return true;
}

// The same for a box: centre (cu, cv), half length hl along the unit forward axis (fu, fv) and
// half width hw along the unit left axis (lu, lv), all in pixels. The edge normals are the axes,
// so this needs no square roots.
void prepare_box(double cu, double cv, double hl, double hw, double fu, double fv, double lu,
                 double lv, int h, bev_detail::QuadCoverage& q) {
  const double fc = fu * cu + fv * cv, lc = lu * cu + lv * cv;
  const double nx[4] = {-fu, fu, -lu, lu}, ny[4] = {-fv, fv, -lv, lv};
  const double c[4] = {hl + fc, hl - fc, hw + lc, hw - lc};
  for (int k = 0; k < 4; ++k) {
    q.nx[k] = nx[k];
    q.ny[k] = ny[k];
    q.c[k] = c[k] + kFringeReachPx;
    q.inv_nx[k] = std::abs(nx[k]) > 1e-9 ? 1.0 / nx[k] : 0.0;
  }
  const double eu = std::abs(fu) * hl + std::abs(lu) * hw + kFringeReachPx;
  const double ev = std::abs(fv) * hl + std::abs(lv) * hw + kFringeReachPx;
  q.u_lo = cu - eu;
  q.u_hi = cu + eu;
  q.narrow = std::floor(q.u_hi) - std::ceil(q.u_lo) < 16.0;
  q.v0 = std::max(0, static_cast<int>(std::ceil(cv - ev)));
  q.v1 = std::min(h - 1, static_cast<int>(std::floor(cv + ev)));
}

}  // namespace

void BevRasterizer::draw_dyn(const Frame& frame, const Pose& ego_pose) {
  const int w = config_.width_px, h = config_.height_px;
  // Clear only what the last frame painted.
  for (int c : {Bev::kActors, Bev::kSignals}) {
    std::vector<std::uint8_t>& plane = planes_[c];
    DynSpans& spans = spans_[c - 1];
    for (int v = 0; v < h; ++v)
      if (spans.lo[v] <= spans.hi[v])
        std::memset(plane.data() + static_cast<std::size_t>(v) * w + spans.lo[v], 0,
                    static_cast<std::size_t>(spans.hi[v] - spans.lo[v] + 1));
    spans.lo.assign(h, w);
    spans.hi.assign(h, -1);
  }
  const RasterFromWorld t(ego_pose, config_);
  const double ps = config_.pixel_size_m;
  stats_.actors_drawn = stats_.signals_drawn = stats_.signals_skipped = stats_.dyn_pixels = 0;
  std::uint8_t* const actors = planes_[Bev::kActors].data();
  std::uint8_t* const signals = planes_[Bev::kSignals].data();
  DynSpans& actor_spans = spans_[Bev::kActors - 1];
  DynSpans& signal_spans = spans_[Bev::kSignals - 1];

  // 1. ch2: the stretch of each controlled lane, coloured by its signal. A stretch is a strip
  // (its left side, then its right side reversed) filled as one quad per segment; a quad that
  // a sharp bend makes non-convex is filled as two triangles.
  const StaticMap& m = *map_;
  const View view(ego_pose, config_);
  const std::uint8_t red = level_of(config_.red), yellow = level_of(config_.yellow),
                     green = level_of(config_.green);
  constexpr double kInvFixed = 1.0 / kFixedOne;
  for (const SignalState& sig : frame.signals) {
    const auto it = m.stretch_of_lane.find(sig.lane_id);
    if (it == m.stretch_of_lane.end() || it->second < 0) {
      ++stats_.signals_skipped;
      continue;
    }
    const Element& e = m.stretches[static_cast<std::size_t>(it->second)];
    if (!view.overlaps(e.box)) continue;
    const std::uint8_t level = sig.color == SignalColor::red      ? red
                               : sig.color == SignalColor::yellow ? yellow
                                                                  : green;
    const Vec2* pts = m.points.data() + e.begin;
    const std::uint32_t count = e.count;
    for (std::uint32_t i = 0; i + 1 < count / 2; ++i) {
      const Vec2* corner[4] = {&pts[i], &pts[i + 1], &pts[count - 2 - i], &pts[count - 1 - i]};
      double u[4], v[4];
      for (int k = 0; k < 4; ++k) {
        u[k] = (t.a00 * corner[k]->x() + t.a01 * corner[k]->y() + t.a02) * kInvFixed;
        v[k] = (t.a10 * corner[k]->x() + t.a11 * corner[k]->y() + t.a12) * kInvFixed;
      }
      bev_detail::QuadCoverage q;
      if (prepare_quad(u, v, 4, h, q)) {
        stats_.dyn_pixels += bev_detail::fill_quad(q, level, signals, w, signal_spans.lo.data(),
                                                   signal_spans.hi.data());
        continue;
      }
      static constexpr int kTriangles[2][3] = {{0, 1, 2}, {0, 2, 3}};
      for (const auto& tri : kTriangles) {
        const double tu[3] = {u[tri[0]], u[tri[1]], u[tri[2]]};
        const double tv[3] = {v[tri[0]], v[tri[1]], v[tri[2]]};
        if (prepare_quad(tu, tv, 3, h, q))
          stats_.dyn_pixels += bev_detail::fill_quad(q, level, signals, w, signal_spans.lo.data(),
                                                     signal_spans.hi.data());
      }
    }
    ++stats_.signals_drawn;
  }

  // 2. ch1: every actor's footprint, then the ego's on top. Culling needs only the centre and
  // the half diagonal, so the corners are computed for the actors that are drawn.
  const double min_extent = config_.min_actor_extent_m;
  const double cull_u_lo = -kCullMarginPx, cull_u_hi = w - 1 + kCullMarginPx;
  const double cull_v_lo = -kCullMarginPx, cull_v_hi = h - 1 + kCullMarginPx;
  const double inv_ps = 1.0 / ps;
  auto draw_box = [&](const Actor& a, std::uint8_t level) {
    if (!a.pose.is_finite() || !std::isfinite(a.length) || !std::isfinite(a.width))
      throw Error("BevRasterizer::dyn: actor '" + a.id + "': pose or size is not finite");
    // Centre and axes in pixels; the actor's heading in the raster is (cos r, -sin r) because v
    // points to the ego's right.
    const double cu = (t.a00 * a.pose.x + t.a01 * a.pose.y + t.a02) * kInvFixed;
    const double cv_ = (t.a10 * a.pose.x + t.a11 * a.pose.y + t.a12) * kInvFixed;
    const double hl = 0.5 * std::max(a.length, min_extent) * inv_ps;
    const double hw = 0.5 * std::max(a.width, min_extent) * inv_ps;
    const double radius = hl + hw;  // >= the half diagonal
    if (cu + radius < cull_u_lo || cu - radius > cull_u_hi || cv_ + radius < cull_v_lo ||
        cv_ - radius > cull_v_hi)
      return;
    const double r = a.pose.yaw - ego_pose.yaw;
    const double fu = std::cos(r), fv = -std::sin(r);  // forward
    const double lu = fv, lv = -fu;                    // left: forward turned by +90 deg
    bev_detail::QuadCoverage q;
    prepare_box(cu, cv_, hl, hw, fu, fv, lu, lv, h, q);
    stats_.dyn_pixels +=
        bev_detail::fill_quad(q, level, actors, w, actor_spans.lo.data(), actor_spans.hi.data());
    ++stats_.actors_drawn;
  };
  const std::uint8_t vehicle = level_of(config_.vehicle), vulnerable = level_of(config_.vulnerable);
  for (const Actor& a : frame.actors)
    draw_box(a, a.kind == ActorKind::vehicle ? vehicle : vulnerable);
  if (config_.draw_ego) draw_box(frame.ego, level_of(config_.ego));
}

void BevRasterizer::dyn_to_float(float* out) const {
  // Zeros everywhere (one memset per channel, the fastest way to write them), then the painted
  // spans, skipping their blank stretches.
  const int w = config_.width_px, h = config_.height_px;
  for (int c : {Bev::kActors, Bev::kSignals}) {
    float* dst = out + static_cast<std::size_t>(c) * w * h;
    const std::uint8_t* src = planes_[c].data();
    const DynSpans& spans = spans_[c - 1];
    std::memset(dst, 0, sizeof(float) * static_cast<std::size_t>(w) * h);
    for (int v = 0; v < h; ++v)
      if (spans.lo[v] <= spans.hi[v]) {
        const std::size_t at = static_cast<std::size_t>(v) * w + spans.lo[v];
        bev_detail::levels_to_values_over_zeros(
            src + at, dst + at, static_cast<std::size_t>(spans.hi[v] - spans.lo[v] + 1));
      }
  }
}

void BevRasterizer::env_to_float(const Pose& ego_pose, float* out) {
  if (uses_tiles()) {
    const bev_detail::NearestMap map = fill_mosaic(ego_pose);
    bev_detail::sample_nearest(mosaic_view(), map, config_.width_px, config_.height_px, out);
  } else {
    draw_env(ego_pose);
    bev_detail::levels_to_values(planes_[Bev::kRoad].data(), out, planes_[Bev::kRoad].size());
  }
}

void BevRasterizer::env(const Pose& ego_pose, Bev& out) {
  check_finite_pose(ego_pose, "env");
  out.resize(config_.height_px, config_.width_px);
  env_to_float(ego_pose, out.channel(Bev::kRoad));
  const std::size_t n = planes_[0].size();
  std::memset(out.channel(Bev::kActors), 0, 2 * n * sizeof(float));
}

void BevRasterizer::dyn(const Frame& frame, const Pose& ego_pose, Bev& out) {
  check_finite_pose(ego_pose, "dyn");
  draw_dyn(frame, ego_pose);
  out.resize(config_.height_px, config_.width_px);
  const std::size_t n = planes_[0].size();
  std::memset(out.channel(Bev::kRoad), 0, sizeof(float) * n);
  dyn_to_float(out.data.data());
}

void BevRasterizer::full(const Frame& frame, const Pose& ego_pose, Bev& out) {
  out.resize(config_.height_px, config_.width_px);
  full(frame, ego_pose, out.data.data());
}

void BevRasterizer::full(const Frame& frame, const Pose& ego_pose, float* out) {
  check_finite_pose(ego_pose, "full");
  env_to_float(ego_pose, out);
  draw_dyn(frame, ego_pose);
  dyn_to_float(out);
}

BevRoute make_bev_route(const RoadMap& map, const RouteLanes& lanes) {
  BevRoute route;
  for (const RouteLanes::Piece& piece : lanes.pieces) {
    const Lane& lane = map.lanes.at(piece.lane);
    if (lane.polygon.size() < 3) continue;
    BevRoute::Piece out;
    out.polygon = lane.polygon;
    out.step = piece.step;
    bev_detail::Box box;
    for (const Vec2& p : lane.polygon) box.grow(p);
    out.min_corner = {box.min_x, box.min_y};
    out.max_corner = {box.max_x, box.max_y};
    route.pieces.push_back(std::move(out));
  }
  return route;
}

void BevRasterizer::route(const Pose& ego_pose, const BevRoute& route, std::size_t from_step,
                          float* out) {
  check_finite_pose(ego_pose, "route");
  const int w = config_.width_px, h = config_.height_px;
  route_plane_.assign(static_cast<std::size_t>(w) * h, 0);
  cv::Mat plane(h, w, CV_8UC1, route_plane_.data());
  const View view(ego_pose, config_);
  const RasterFromWorld t(ego_pose, config_);
  const cv::Scalar color(level_of(config_.route));
  for (const BevRoute::Piece& piece : route.pieces) {
    if (piece.step < from_step) continue;
    bev_detail::Box box;
    box.grow(piece.min_corner);
    box.grow(piece.max_corner);
    if (!view.overlaps(box)) continue;
    points_.resize(2 * piece.polygon.size());
    for (std::size_t i = 0; i < piece.polygon.size(); ++i) {
      const double x = piece.polygon[i].x(), y = piece.polygon[i].y();
      points_[2 * i] = to_fixed(t.a00 * x + t.a01 * y + t.a02);
      points_[2 * i + 1] = to_fixed(t.a10 * x + t.a11 * y + t.a12);
    }
    const cv::Point* pts = reinterpret_cast<const cv::Point*>(points_.data());
    const int n = static_cast<int>(piece.polygon.size());
    cv::fillPoly(plane, &pts, &n, 1, color, cv::LINE_AA, kShift);
  }
  bev_detail::levels_to_values(route_plane_.data(), out, route_plane_.size());
}

void BevRasterizer::full_u8(const Frame& frame, const Pose& ego_pose,
                            std::vector<std::uint8_t>& out) {
  check_finite_pose(ego_pose, "full_u8");
  const std::size_t n = planes_[0].size();
  if (uses_tiles()) {
    const bev_detail::NearestMap map = fill_mosaic(ego_pose);
    bev_detail::sample_nearest_levels(mosaic_view(), map, config_.width_px, config_.height_px,
                                      planes_[Bev::kRoad].data());
  } else {
    draw_env(ego_pose);
  }
  draw_dyn(frame, ego_pose);
  out.resize(3 * n);
  for (int c = 0; c < Bev::kChannels; ++c) std::memcpy(out.data() + c * n, planes_[c].data(), n);
}

Bev BevRasterizer::env(const Pose& ego_pose) {
  Bev out;
  env(ego_pose, out);
  return out;
}

Bev BevRasterizer::dyn(const Frame& frame, const Pose& ego_pose) {
  Bev out;
  dyn(frame, ego_pose, out);
  return out;
}

Bev BevRasterizer::full(const Frame& frame, const Pose& ego_pose) {
  Bev out;
  full(frame, ego_pose, out);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Pictures for people.

cv::Mat to_rgb(const Bev& bev, const BevConfig& config, int scale) {
  if (bev.height <= 0 || bev.width <= 0 ||
      bev.data.size() != static_cast<std::size_t>(Bev::kChannels) * bev.height * bev.width)
    throw Error("to_rgb: the BEV is empty or its data does not hold 3 x H x W values");
  if (scale < 1 || scale > 16)
    throw Error("to_rgb: scale must be in [1, 16], got " + std::to_string(scale));
  const int h = bev.height, w = bev.width;
  auto plane = [&](int c) { return cv::Mat(h, w, CV_32F, const_cast<float*>(bev.channel(c))); };
  // Anti-aliased edges hold fractions of an intensity, so a class is read off the largest value
  // in the 3x3 neighbourhood (the element's interior), and the pixel's own value sets the alpha.
  cv::Mat actors_max, signals_max;
  cv::dilate(plane(Bev::kActors), actors_max, cv::Mat());
  cv::dilate(plane(Bev::kSignals), signals_max, cv::Mat());
  struct Class {
    float level;
    cv::Vec3f bgr;
  };
  const Class actor_classes[] = {{config.vehicle, {255, 150, 40}},
                                 {config.vulnerable, {0, 150, 255}},
                                 {config.ego, {255, 0, 255}}};
  const Class signal_classes[] = {
      {config.red, {40, 40, 230}}, {config.yellow, {0, 210, 240}}, {config.green, {60, 200, 60}}};
  auto nearest = [](const Class* classes, float v) -> const Class& {
    const Class* best = classes;
    for (int i = 1; i < 3; ++i)
      if (std::abs(classes[i].level - v) < std::abs(best->level - v)) best = classes + i;
    return *best;
  };
  cv::Mat rgb(h, w, CV_8UC3);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float road = bev.at(Bev::kRoad, v, u);
      const float grey = 30.0f + 210.0f * std::clamp(road, 0.0f, 1.0f);
      cv::Vec3f px(grey, grey, grey);
      const float s = bev.at(Bev::kSignals, v, u);
      if (s > 0.0f) {
        const Class& k = nearest(signal_classes, signals_max.at<float>(v, u));
        const float alpha = 0.8f * std::clamp(s / k.level, 0.0f, 1.0f);
        px = (1.0f - alpha) * px + alpha * k.bgr;
      }
      const float a = bev.at(Bev::kActors, v, u);
      if (a > 0.0f) {
        const Class& k = nearest(actor_classes, actors_max.at<float>(v, u));
        const float alpha = std::clamp(a / k.level, 0.0f, 1.0f);
        px = (1.0f - alpha) * px + alpha * k.bgr;
      }
      rgb.at<cv::Vec3b>(v, u) =
          cv::Vec3b(cv::saturate_cast<std::uint8_t>(px[0]), cv::saturate_cast<std::uint8_t>(px[1]),
                    cv::saturate_cast<std::uint8_t>(px[2]));
    }
  }
  if (scale == 1) return rgb;
  cv::Mat big;
  cv::resize(rgb, big, cv::Size(w * scale, h * scale), 0, 0, cv::INTER_NEAREST);
  return big;
}

void write_png(const std::string& path, const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw Error(path + ": cannot write PNG: the image must be non-empty 8-bit grey or BGR");
  std::vector<std::uint8_t> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(".png", image, bytes);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot encode PNG: " + e.what());
  }
  if (!ok) throw Error(path + ": cannot encode PNG");
  write_file_atomic(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace bevsim
