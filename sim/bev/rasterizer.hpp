// BEV rasterizer: the agent's eye. Turns the static road map and one Frame into a
// bird's-eye-view raster centred on the ego (docs/DESIGN.md, "BEV raster").
//
// Raster conventions (pinned by golden tests in tests/sim/bev/rasterizer_test.cpp):
//   - H x W pixels (default 224 x 224) of pixel_size_m metres (default 0.5 m/px).
//   - The ego centre sits at pixel (u0, v0) = (ego_u_frac * W, ego_v_frac * H), default
//     (0.25 W, 0.5 H), and faces +u (right). A point (x, y) in the ego frame (x forward,
//     y left, metres) lands at u = u0 + x / ps, v = v0 - y / ps (the ego's left is up).
//     Integer pixel coordinates are pixel centres (OpenCV's convention), so the ego's centre is
//     the centre of pixel (56, 112) by default.
//   - 3 channels, disjoint by design so that bev = env + dyn exactly:
//       ch0 road    (static, env): drivable area 0.4, lane boundaries 0.8, crosswalks 0.6,
//                                   painted in that order, each overwriting the last
//       ch1 actors  (dynamic):     other vehicles 1.0, pedestrians and cyclists 0.7, ego 0.5
//       ch2 signals (dynamic):     lanes controlled by a signal: red 1.0, yellow 0.6, green 0.3
//     Drawing is anti-aliased with sub-pixel precision, so edge pixels hold fractional values
//     between the background and the element's intensity; interior pixels hold the intensity
//     exactly (see "How it draws").
//   - The output buffer is float (3, H, W), channel-major then row-major, in [0, 1]: element
//     (c, v, u) is data[(c * H + v) * W + u]. It can be copied into a (3, H, W) tensor as is.
//
// Quantization (the 8-bit variant): every channel is drawn into an 8-bit plane whose value q
// means q / 250 (kBevLevels). 250 rather than 255 makes every default intensity an integer
// level (0.3 = 75, 0.4 = 100, 0.5 = 125, ...), so the float output holds exactly the float
// nearest to each configured intensity (0.4f, 0.8f, ...). Intensities that are not multiples of
// 1/250 are rounded to the nearest level. The float value of level q is bev_level_value(q).
//
// The static layer depends only on the map and a pose: `env(ego_pose)` never looks at a Frame
// or at SUMO, so it renders the map at any pose, including one the ego has not reached yet (a
// predicted or planned pose). This is the paper's experience rasterizer.
//
// How it draws.
//   Static layer (ch0), BevEnvSource::tiles (the default). The map is drawn once, lazily, into
//   world-aligned tiles of 128 x 128 px at the raster's pixel size (OpenCV's LINE_AA polygons
//   and lines, as `polygons` draws a view), kept in a cache that copies of the rasterizer share
//   (1024 tiles, 16 MB, least recently used out). A view takes each pixel from the tile pixel
//   under its centre (nearest, no blending), through a mosaic of the tiles it needs that only
//   changes when the ego reaches new tiles (sim/bev/kernels.hpp). Why this design: drawing the
//   polygons every frame (`polygons`) cost 57 us of a 90 us frame; one pre-rendered picture of
//   the whole map warped by cv::warpAffine costs 100 us (nearest) to 170 us (bilinear), more
//   than drawing; bilinear resampling also blurs the 1 px lane boundaries; and a cache by pose
//   only helps when the same pose comes back (the loop draws each tick at a new one).
//   Tolerance against `polygons` (tests/sim/bev/rasterizer_test.cpp, BevTiles.*): the view's
//   pixel grid is up to half a pixel off the world's, so element edges move by up to half a
//   pixel and their anti-aliased pixels change; interiors do not. Measured on 60 poses of the
//   demo intersection: 88.5% of ch0 pixels bit for bit equal (at least 80% in every frame),
//   99.997% of interior pixels (3 x 3 uniform), no pixel off by more than 0.8 (a lane boundary
//   moved by a pixel); on the 1054 expert frames of the smoke scenarios 89.3% equal, mean
//   |difference| 0.009. With the ego on the world's pixel grid facing east the two are equal.
//   BevEnvSource::polygons keeps drawing every frame, for reference; views with a diagonal over
//   1900 px (squares over 1356 px) draw that way too, since their mosaic would not stay cached.
//   Dynamic layer (ch1, ch2). Every actor's box (and each segment of a signal stretch) is a
//   convex quad filled by the rasterizer's own SIMD code, only over the pixels it reaches:
//   alpha = clamp(1.15 + d, 0, 1), d the signed distance in pixels from the pixel centre to the
//   quad (> 0 inside), so pixel centres inside or within 0.15 px of the quad get the intensity
//   exactly and the fringe fades out linearly to 1.15 px outside; a later quad is blended over
//   an earlier one as p += ((level - p) a + 128) >> 8, a = round(256 alpha). That is the edge
//   profile of OpenCV's LINE_AA fill, which drew the boxes before (0.5 at 0.65 px outside, the
//   tail at 1.1 to 1.5 px clipped): on the smoke scenarios' frames 99.0% (ch1) and 99.4% (ch2)
//   of the pixels are as OpenCV drew them. The 8-bit planes are cleared only where the last
//   frame painted, and only painted spans are converted to floats (the rest of ch1 and ch2 is
//   one memset of zeros).
//   Every kernel has AVX-512, AVX2 and scalar versions, picked at run time ($BEVSIM_BEV_SIMD
//   caps the choice), and they give the same bytes.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/world/route.hpp"
#include "sim/world/world.hpp"

namespace bevsim {

// An 8-bit level q stands for the intensity q / kBevLevels.
constexpr int kBevLevels = 250;

// The float intensity of 8-bit level q (q / 250, correctly rounded). q in [0, 255].
float bev_level_value(std::uint8_t q);

// Where the static layer (ch0) comes from.
enum class BevEnvSource : std::uint8_t {
  // The map is drawn once, lazily, into world-aligned tiles at the raster's pixel size, and each
  // view samples them at the nearest pixel (see "How it draws" above). The default.
  tiles,
  // Every call draws the map's polygons at the exact pose: the reference that `tiles` is tested
  // against, and the fallback for views with a diagonal over 1900 px (their mosaic would not fit
  // in cache).
  polygons,
};

// How a BEV raster is laid out and painted. Defaults follow docs/DESIGN.md.
struct BevConfig {
  int width_px = 224;         // W, pixels along +u (the ego's forward axis)
  int height_px = 224;        // H, pixels along +v (the ego's right)
  double pixel_size_m = 0.5;  // metres per pixel, the same along u and v
  double ego_u_frac = 0.25;   // ego centre at u = ego_u_frac * W, in [0, 1]
  double ego_v_frac = 0.5;    // ego centre at v = ego_v_frac * H, in [0, 1]

  // ch0 road intensities, each in (0, 1].
  float drivable = 0.4f;       // lanes that allow cars, and junction areas
  float lane_boundary = 0.8f;  // left and right boundaries of non-internal drivable lanes
  float crosswalk = 0.6f;      // pedestrian crossings
  // ch1 actor intensities, each in (0, 1].
  float vehicle = 1.0f;     // ActorKind::vehicle
  float vulnerable = 0.7f;  // ActorKind::pedestrian and ActorKind::cyclist
  float ego = 0.5f;         // the ego's own footprint
  // ch2 signal intensities, each in (0, 1].
  float red = 1.0f;
  float yellow = 0.6f;
  float green = 0.3f;
  // The route channel (BevRasterizer::route), in (0, 1].
  float route = 1.0f;

  BevEnvSource env_source = BevEnvSource::tiles;  // how env draws ch0

  bool draw_ego = true;  // paint the ego's footprint in ch1
  // Length of the end of a signal-controlled lane that ch2 colours, in m (> 0); the whole lane
  // when it is shorter. The stretch ends at the stop line, where the signal applies.
  double signal_length_m = 20.0;
  // Actor footprints smaller than this are enlarged to it in both dimensions, in m (>= 0), so
  // that a pedestrian (about 0.5 m) stays visible at 0.5 m/px.
  double min_actor_extent_m = 1.0;

  // Throws bevsim::Error naming the first bad field ("BevConfig.pixel_size_m: ...").
  void validate() const;
};

// One BEV raster: float (3, H, W), channel-major then row-major, values in [0, 1].
struct Bev {
  int height = 0;           // H, rows
  int width = 0;            // W, columns
  std::vector<float> data;  // 3 * H * W values; (c, v, u) at (c * H + v) * W + u

  static constexpr int kChannels = 3;
  static constexpr int kRoad = 0;     // ch0, static
  static constexpr int kActors = 1;   // ch1, dynamic
  static constexpr int kSignals = 2;  // ch2, dynamic

  // Resizes to (3, H, W); keeps the allocation when the size does not change.
  void resize(int h, int w) {
    height = h;
    width = w;
    data.resize(static_cast<std::size_t>(kChannels) * h * w);
  }
  float at(int c, int v, int u) const {
    return data[(static_cast<std::size_t>(c) * height + v) * width + u];
  }
  const float* channel(int c) const {
    return data.data() + static_cast<std::size_t>(c) * height * width;
  }
  float* channel(int c) { return data.data() + static_cast<std::size_t>(c) * height * width; }
};

// A navigation route prepared for drawing: the polygon of every lane of RouteLanes, with the
// route step it belongs to and its bounding box (world frame).
struct BevRoute {
  struct Piece {
    Polygon polygon;
    std::size_t step = 0;
    Vec2 min_corner{0.0, 0.0}, max_corner{0.0, 0.0};
  };
  std::vector<Piece> pieces;  // ordered by step
  bool empty() const { return pieces.empty(); }
};
BevRoute make_bev_route(const RoadMap& map, const RouteLanes& lanes);

// Counters of the last call, for tests and profiling.
struct BevStats {
  int map_elements_drawn = 0;  // static elements (lane pieces, junctions, boundaries,
                               // crosswalks) that survived culling in the last env
  int actors_drawn = 0;        // actors (and the ego) that survived culling in the last dyn
  int signals_drawn = 0;       // signal states painted in the last dyn
  int signals_skipped = 0;     // signal states on lanes the map lacks or that are not drivable
  int dyn_pixels = 0;          // ch1 and ch2 pixels the last dyn visited (actors and signals)
  int tiles_rendered = 0;      // map tiles drawn from polygons in the last env (0 once the
                               // tiles around a pose are cached; always 0 with `polygons`)
};

namespace bev_detail {  // internals of the rasterizer (sim/bev/rasterizer.cpp, kernels.hpp)
struct Box;
struct View;
struct RasterFromWorld;
struct Tile;
class TileCache;
struct NearestMap;
struct MosaicView;
}  // namespace bev_detail

// Rasterizes one road map at any ego pose, and frames on top of it.
//
// Built once per RoadMap. The constructor prepares the map so that drawing only transforms and
// draws what it shows: side-by-side lanes of one edge become one band, internal lanes that their
// junction's polygon covers are left to it, duplicate boundaries (two neighbouring lanes share
// one) are dropped, long lanes are cut into pieces, the signal stretches are precomputed, and
// every element is indexed in a uniform grid (32 m cells) for culling; the static layer is then
// drawn into tiles as views need them (see "How it draws" above).
//
// The rasterizer keeps its own scratch planes and mosaic, so calls on one object must not run
// concurrently; copies share the immutable map data and the tile cache (which is thread-safe)
// and get their own scratch (use one copy per thread). It keeps no reference to the RoadMap.
class BevRasterizer {
 public:
  // Validates `config` (bevsim::Error naming the field). The map must be finalized.
  explicit BevRasterizer(const RoadMap& map, const BevConfig& config = BevConfig{});

  const BevConfig& config() const { return config_; }

  // The static layer (ch0 only; ch1 and ch2 are zero) at `ego_pose`, a world pose of the ego
  // centre. Throws bevsim::Error when the pose is not finite.
  void env(const Pose& ego_pose, Bev& out);
  Bev env(const Pose& ego_pose);

  // The dynamic layer (ch1 and ch2; ch0 is zero) of `frame` seen from `ego_pose`. The ego's
  // footprint is frame.ego at frame.ego.pose (it sits at the raster's ego point when
  // ego_pose == frame.ego.pose). Throws bevsim::Error on a non-finite pose or actor.
  void dyn(const Frame& frame, const Pose& ego_pose, Bev& out);
  Bev dyn(const Frame& frame, const Pose& ego_pose);
  Bev dyn(const Frame& frame) { return dyn(frame, frame.ego.pose); }

  // env + dyn in one pass: all three channels. Equal bit for bit to the element-wise sum of
  // env(ego_pose) and dyn(frame, ego_pose).
  void full(const Frame& frame, const Pose& ego_pose, Bev& out);
  Bev full(const Frame& frame, const Pose& ego_pose);
  Bev full(const Frame& frame) { return full(frame, frame.ego.pose); }
  // The same into `out`, which holds 3 * H * W floats (channel-major, as Bev::data): for callers
  // that keep more channels after these in one buffer (the model's input, agent/model_input.hpp).
  void full(const Frame& frame, const Pose& ego_pose, float* out);

  // The route channel: the lanes of the route's steps from `from_step` on, seen from
  // `ego_pose`, into `out` (H * W floats, row-major): `config().route` inside a lane, 0 outside,
  // the edges anti-aliased like the map's (OpenCV LINE_AA, 8-bit levels as the other channels).
  // Drawn from polygons every call: a route is a few lanes in view, so a cache would not pay.
  // Throws bevsim::Error on a non-finite pose.
  void route(const Pose& ego_pose, const BevRoute& route, std::size_t from_step, float* out);

  // The 8-bit variant of `full`: (3, H, W) levels, value = bev_level_value(q). `out` is resized.
  void full_u8(const Frame& frame, const Pose& ego_pose, std::vector<std::uint8_t>& out);

  const BevStats& last_stats() const { return stats_; }

  struct StaticMap;  // immutable, shared between copies (defined in bev.cpp)

  // Whether env samples map tiles (BevEnvSource::tiles and a view small enough for them).
  bool uses_tiles() const;

 private:
  struct SlotTag {
    int tx = 0, ty = 0;  // the tile held by a mosaic slot
    bool filled = false;
  };
  void cull(const bev_detail::Box& world_box, const bev_detail::View* view);
  void draw_elements(const bev_detail::RasterFromWorld& t, cv::Mat& target);
  void draw_env(const Pose& ego_pose);
  std::shared_ptr<const bev_detail::Tile> render_tile(int tx, int ty);
  bev_detail::NearestMap fill_mosaic(const Pose& ego_pose);
  bev_detail::MosaicView mosaic_view() const;
  void env_to_float(const Pose& ego_pose, float* out);
  void draw_dyn(const Frame& frame, const Pose& ego_pose);
  void dyn_to_float(float* out) const;

  BevConfig config_;
  std::shared_ptr<const StaticMap> map_;
  // Map tiles, shared by copies (thread-safe), and this copy's mosaic of them: mosaic_tiles_ x
  // mosaic_tiles_ slots of kTilePx^2 8-bit levels, 2^mosaic_log2_ pixels a side (kernels.hpp).
  std::shared_ptr<bev_detail::TileCache> tiles_;
  std::vector<std::uint8_t> mosaic_;
  std::vector<std::int32_t> mosaic_uniform_;  // Tile::uniform of the slots, (side / 16)^2
  std::vector<float> mosaic_uniform_quad_;    // MosaicView::uniform_quad of those
  int mosaic_tiles_ = 0;
  int mosaic_log2_ = 0;
  std::vector<SlotTag> slot_tags_;
  std::vector<std::uint8_t> canvas_;  // a tile being rendered, with its margin
  // Scratch, one 8-bit H x W plane per channel (ch0, ch1, ch2), and culling state.
  std::vector<std::uint8_t> planes_[3];
  std::vector<std::uint8_t> route_plane_;  // scratch of `route`
  // Per row of ch1 and ch2, the columns [lo, hi] the last dyn painted (lo > hi: none): only
  // those are cleared and converted.
  struct DynSpans {
    std::vector<int> lo, hi;
  };
  DynSpans spans_[2];
  std::vector<std::uint32_t> visit_stamp_;  // per static element, last query that saw it
  std::uint32_t query_ = 0;
  std::vector<std::uint32_t> visible_;  // element ids of the current query
  std::vector<int> points_;             // fixed-point pixel coordinates (u, v, u, v, ...)
  BevStats stats_;
};

// A colour picture of a BEV for people: 8-bit BGR, H*scale x W*scale (nearest-neighbour
// upscaling). Road in greys (drivable, lane boundaries and crosswalks in rising brightness),
// signal stretches tinted red/yellow/green, vehicles blue, pedestrians and cyclists orange and
// the ego in bright magenta. Classes are recovered from the intensities of `config`, so it
// also works on predicted rasters.
cv::Mat to_rgb(const Bev& bev, const BevConfig& config = BevConfig{}, int scale = 1);

// Writes an 8-bit image as PNG, atomically (temporary file, then rename). Throws
// bevsim::Error naming `path` when encoding or writing fails.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace bevsim
