#include "sim/bev/rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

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

// An 8-bit level of an intensity in (0, 1].
std::uint8_t level_of(float intensity) {
  return static_cast<std::uint8_t>(std::lround(static_cast<double>(intensity) * kBevLevels));
}

enum class Layer : std::uint8_t { drivable = 0, boundary = 1, crosswalk = 2 };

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

  RasterFromWorld(const Pose& ego, const BevConfig& cfg) {
    const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
    const double k = kFixedOne / cfg.pixel_size_m;
    const double u0 = cfg.ego_u_frac * cfg.width_px, v0 = cfg.ego_v_frac * cfg.height_px;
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

// Converts one 8-bit plane to floats. Division, not multiplication by 1/250, so that every
// level maps to the correctly rounded q / 250 (175 * (1/250.f) is one ulp off 0.7f); division
// is exact in every instruction set, so the AVX2 clone gives the same bits as the default one
// and halves the time. Most blocks of 32 pixels hold a single level (empty space, lane
// interiors), and those are filled with that level's value instead of divided.
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target_clones("avx2", "default")))
#endif
void levels_to_float(const std::uint8_t* src, float* dst, std::size_t n) {
  constexpr float kLevels = static_cast<float>(kBevLevels);
  std::size_t i = 0;
  for (; i + 32 <= n; i += 32) {
    std::uint64_t w[4];
    std::memcpy(w, src + i, sizeof w);
    const std::uint64_t splat = src[i] * 0x0101010101010101ull;
    if (w[0] == splat && w[1] == splat && w[2] == splat && w[3] == splat) {
      const float value = static_cast<float>(src[i]) / kLevels;
      for (int k = 0; k < 32; ++k) dst[i + k] = value;
    } else {
      for (int k = 0; k < 32; ++k) dst[i + k] = static_cast<float>(src[i + k]) / kLevels;
    }
  }
  for (; i < n; ++i) dst[i] = static_cast<float>(src[i]) / kLevels;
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
  for (auto& p : planes_) p.assign(plane, 0);
  visit_stamp_.assign(map_->elements.size(), 0);
}

void BevRasterizer::draw_env(const Pose& ego_pose) {
  const int w = config_.width_px, h = config_.height_px;
  std::vector<std::uint8_t>& plane = planes_[Bev::kRoad];
  std::fill(plane.begin(), plane.end(), 0);
  cv::Mat road(h, w, CV_8UC1, plane.data());

  // 1. Cull: grid cells under the view's world box, then an exact box-versus-view test. A stamp
  // per element drops the duplicates of elements that span several cells.
  const View view(ego_pose, config_);
  const StaticMap& m = *map_;
  visible_.clear();
  if (++query_ == 0) {  // the stamp wrapped: forget every old visit
    std::fill(visit_stamp_.begin(), visit_stamp_.end(), 0);
    query_ = 1;
  }
  if (m.nx > 0) {
    const int i0 =
        std::max(0, static_cast<int>(std::floor((view.world.min_x - m.grid_x0) / m.cell_m)));
    const int i1 =
        std::min(m.nx - 1, static_cast<int>(std::floor((view.world.max_x - m.grid_x0) / m.cell_m)));
    const int j0 =
        std::max(0, static_cast<int>(std::floor((view.world.min_y - m.grid_y0) / m.cell_m)));
    const int j1 =
        std::min(m.ny - 1, static_cast<int>(std::floor((view.world.max_y - m.grid_y0) / m.cell_m)));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const std::size_t cell = static_cast<std::size_t>(j) * m.nx + i;
        for (std::uint32_t k = m.cell_start[cell]; k < m.cell_start[cell + 1]; ++k) {
          const std::uint32_t id = m.cell_items[k];
          if (visit_stamp_[id] == query_) continue;
          visit_stamp_[id] = query_;
          if (view.overlaps(m.elements[id].box)) visible_.push_back(id);
        }
      }
    }
  }
  // Element ids are in painting order (drivable, boundaries, crosswalks), so sorting restores
  // the priority and makes the result independent of the grid's visiting order.
  std::sort(visible_.begin(), visible_.end());
  stats_.map_elements_drawn = static_cast<int>(visible_.size());

  // 2. Transform and draw, each layer with its own level; a later layer overwrites.
  const RasterFromWorld t(ego_pose, config_);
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
      cv::polylines(road, &pts, &n, 1, /*isClosed=*/false, color, 1, cv::LINE_AA, kShift);
    } else if (e.convex) {
      cv::fillConvexPoly(road, pts, n, color, cv::LINE_AA, kShift);
    } else {
      cv::fillPoly(road, &pts, &n, 1, color, cv::LINE_AA, kShift);
    }
  }
}

void BevRasterizer::draw_dyn(const Frame& frame, const Pose& ego_pose) {
  const int w = config_.width_px, h = config_.height_px;
  for (int c : {Bev::kActors, Bev::kSignals}) std::fill(planes_[c].begin(), planes_[c].end(), 0);
  cv::Mat actors(h, w, CV_8UC1, planes_[Bev::kActors].data());
  cv::Mat signals(h, w, CV_8UC1, planes_[Bev::kSignals].data());
  const RasterFromWorld t(ego_pose, config_);
  const double ps = config_.pixel_size_m;
  stats_.actors_drawn = stats_.signals_drawn = stats_.signals_skipped = 0;

  // 1. ch2: the stretch of each controlled lane, coloured by its signal.
  const StaticMap& m = *map_;
  const View view(ego_pose, config_);
  const std::uint8_t red = level_of(config_.red), yellow = level_of(config_.yellow),
                     green = level_of(config_.green);
  for (const SignalState& sig : frame.signals) {
    const auto it = m.stretch_of_lane.find(sig.lane_id);
    if (it == m.stretch_of_lane.end() || it->second < 0) {
      ++stats_.signals_skipped;
      continue;
    }
    const Element& e = m.stretches[static_cast<std::size_t>(it->second)];
    if (!view.overlaps(e.box)) continue;
    points_.resize(2 * static_cast<std::size_t>(e.count));
    for (std::uint32_t i = 0; i < e.count; ++i) {
      const Vec2& p = m.points[e.begin + i];
      points_[2 * i] = to_fixed(t.a00 * p.x() + t.a01 * p.y() + t.a02);
      points_[2 * i + 1] = to_fixed(t.a10 * p.x() + t.a11 * p.y() + t.a12);
    }
    const cv::Point* pts = reinterpret_cast<const cv::Point*>(points_.data());
    const int n = static_cast<int>(e.count);
    const std::uint8_t level = sig.color == SignalColor::red      ? red
                               : sig.color == SignalColor::yellow ? yellow
                                                                  : green;
    if (e.convex) {
      cv::fillConvexPoly(signals, pts, n, cv::Scalar(level), cv::LINE_AA, kShift);
    } else {
      cv::fillPoly(signals, &pts, &n, 1, cv::Scalar(level), cv::LINE_AA, kShift);
    }
    ++stats_.signals_drawn;
  }

  // 2. ch1: every actor's footprint, then the ego's on top.
  const double min_extent = config_.min_actor_extent_m;
  const double cull_u_lo = -kCullMarginPx, cull_u_hi = w - 1 + kCullMarginPx;
  const double cull_v_lo = -kCullMarginPx, cull_v_hi = h - 1 + kCullMarginPx;
  auto draw_box = [&](const Actor& a, std::uint8_t level) {
    if (!a.pose.is_finite() || !std::isfinite(a.length) || !std::isfinite(a.width))
      throw Error("BevRasterizer::dyn: actor '" + a.id + "': pose or size is not finite");
    // Centre and axes in pixels (fixed point); the actor's heading in the raster is
    // (cos r, -sin r) because v points to the ego's right.
    const double cu = t.a00 * a.pose.x + t.a01 * a.pose.y + t.a02;
    const double cv_ = t.a10 * a.pose.x + t.a11 * a.pose.y + t.a12;
    const double hl = 0.5 * std::max(a.length, min_extent) / ps * kFixedOne;
    const double hw = 0.5 * std::max(a.width, min_extent) / ps * kFixedOne;
    const double radius = std::hypot(hl, hw);
    if (cu + radius < cull_u_lo * kFixedOne || cu - radius > cull_u_hi * kFixedOne ||
        cv_ + radius < cull_v_lo * kFixedOne || cv_ - radius > cull_v_hi * kFixedOne)
      return;
    const double r = a.pose.yaw - ego_pose.yaw;
    const double fu = std::cos(r), fv = -std::sin(r);  // forward
    const double lu = fv, lv = -fu;                    // left: forward turned by +90 deg
    const cv::Point corners[4] = {
        {to_fixed(cu + hl * fu + hw * lu), to_fixed(cv_ + hl * fv + hw * lv)},
        {to_fixed(cu - hl * fu + hw * lu), to_fixed(cv_ - hl * fv + hw * lv)},
        {to_fixed(cu - hl * fu - hw * lu), to_fixed(cv_ - hl * fv - hw * lv)},
        {to_fixed(cu + hl * fu - hw * lu), to_fixed(cv_ + hl * fv - hw * lv)}};
    cv::fillConvexPoly(actors, corners, 4, cv::Scalar(level), cv::LINE_AA, kShift);
    ++stats_.actors_drawn;
  };
  const std::uint8_t vehicle = level_of(config_.vehicle), vulnerable = level_of(config_.vulnerable);
  for (const Actor& a : frame.actors)
    draw_box(a, a.kind == ActorKind::vehicle ? vehicle : vulnerable);
  if (config_.draw_ego) draw_box(frame.ego, level_of(config_.ego));
}

void BevRasterizer::env(const Pose& ego_pose, Bev& out) {
  check_finite_pose(ego_pose, "env");
  draw_env(ego_pose);
  out.resize(config_.height_px, config_.width_px);
  const std::size_t n = planes_[0].size();
  levels_to_float(planes_[Bev::kRoad].data(), out.channel(Bev::kRoad), n);
  std::fill(out.channel(Bev::kActors), out.channel(Bev::kActors) + 2 * n, 0.0f);
}

void BevRasterizer::dyn(const Frame& frame, const Pose& ego_pose, Bev& out) {
  check_finite_pose(ego_pose, "dyn");
  draw_dyn(frame, ego_pose);
  out.resize(config_.height_px, config_.width_px);
  const std::size_t n = planes_[0].size();
  std::fill(out.channel(Bev::kRoad), out.channel(Bev::kRoad) + n, 0.0f);
  levels_to_float(planes_[Bev::kActors].data(), out.channel(Bev::kActors), n);
  levels_to_float(planes_[Bev::kSignals].data(), out.channel(Bev::kSignals), n);
}

void BevRasterizer::full(const Frame& frame, const Pose& ego_pose, Bev& out) {
  check_finite_pose(ego_pose, "full");
  draw_env(ego_pose);
  draw_dyn(frame, ego_pose);
  out.resize(config_.height_px, config_.width_px);
  const std::size_t n = planes_[0].size();
  for (int c = 0; c < Bev::kChannels; ++c) levels_to_float(planes_[c].data(), out.channel(c), n);
}

void BevRasterizer::full_u8(const Frame& frame, const Pose& ego_pose,
                            std::vector<std::uint8_t>& out) {
  check_finite_pose(ego_pose, "full_u8");
  draw_env(ego_pose);
  draw_dyn(frame, ego_pose);
  const std::size_t n = planes_[0].size();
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
