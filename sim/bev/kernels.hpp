// Internal to sim/bev/: the cache of pre-rendered map tiles behind BevRasterizer's static layer,
// the nearest-pixel sampler that takes an ego-centred view out of them, the conversion of 8-bit
// levels to floats, and the anti-aliased row fill of the dynamic layer. Only
// sim/bev/rasterizer.cpp uses it. The SIMD versions (AVX-512, AVX2) are picked at run time and
// give the same bytes as the scalar ones.
//
// Tile geometry. The world is cut into square tiles of kTilePx x kTilePx pixels at the raster's
// pixel size ps, anchored at the world origin so that a tile's content does not depend on the
// rest of the map. Global pixel (gx, gy) is the square [gx ps, (gx + 1) ps) x (-(gy + 1) ps,
// -gy ps] in world metres (gy grows southwards, like the rows of an image); tile (tx, ty) holds
// the global pixels tx T <= gx < (tx + 1) T and ty T <= gy < (ty + 1) T, T = kTilePx.
//
// The mosaic. A view reads its tiles from a square mosaic of N x N tile slots (N a power of two,
// M = N T pixels a side), addressed modulo M in both directions: global pixel (gx, gy) lives at
// mosaic pixel (gx mod M, gy mod M), so tile (tx, ty) goes to slot (tx mod N, ty mod N). As long
// as a view spans at most N tiles each way, every pixel it needs is in the mosaic, and moving
// the ego only replaces the slots of tiles it newly reaches; nothing is copied per frame.
// The mosaic holds 8-bit levels in blocks of 8 x 8 pixels (one 64-byte cache line each, blocks
// row-major, pixels row-major inside a block), so that a view row reads about as few cache lines
// whatever the ego's heading: in a row-major mosaic, a view facing north walks down a column
// and touches a new line at every pixel.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace bevsim::bev_detail {

constexpr int kTilePx = 128;  // tile side, px (a power of two)

// One rendered tile: kTilePx x kTilePx 8-bit levels (kBevLevels), row-major, rows southwards.
// `empty` tiles hold no map element and no pixels.
struct Tile {
  bool empty = true;
  std::vector<std::uint8_t> levels;
  // Per 16 x 16 pixel square (kTilePx / 16 squared, row-major): its level when every pixel of it
  // has that level, else -1. Lets the sampler skip the empty road-free areas and big interiors.
  std::vector<std::int16_t> uniform;
};

constexpr int kUniformPx = 16;  // side of the squares of Tile::uniform, px

// Rendered tiles by index, the least recently used one evicted when more than `capacity` are
// held. Thread-safe: copies of a rasterizer (one per thread) share one cache. Tiles are
// immutable once inserted and handed out by shared_ptr, so eviction never invalidates a tile in
// use.
class TileCache {
 public:
  explicit TileCache(std::size_t capacity) : capacity_(capacity) {}

  // The cached tile, or null.
  std::shared_ptr<const Tile> find(int tx, int ty);
  // Inserts a freshly rendered tile and returns the cached one (another thread may have
  // inserted the same tile first; both are equal, since rendering is deterministic).
  std::shared_ptr<const Tile> insert(int tx, int ty, std::shared_ptr<const Tile> tile);
  std::size_t size() const;

 private:
  struct Entry {
    std::shared_ptr<const Tile> tile;
    std::uint64_t last_use = 0;
  };
  static std::uint64_t key(int tx, int ty) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(tx)) << 32) |
           static_cast<std::uint32_t>(ty);
  }

  mutable std::mutex mutex_;
  std::size_t capacity_;
  std::uint64_t clock_ = 0;
  std::unordered_map<std::uint64_t, Entry> entries_;
};

// Where row v, column u of a view reads the mosaic, in 16.16 fixed point of mosaic pixels:
// column = ((fx0 + u dxu + v dxv) >> 16) mod M, row = ((fy0 + u dyu + v dyv) >> 16) mod M.
// Integer arithmetic, so every implementation (AVX-512, AVX2, scalar) picks the same pixels.
struct NearestMap {
  std::int32_t fx0 = 0, dxu = 0, dxv = 0;
  std::int32_t fy0 = 0, dyu = 0, dyv = 0;
};

constexpr int kBlockPx = 8;             // mosaic block side, px
constexpr std::size_t kMosaicPad = 64;  // bytes past the mosaic that the samplers may read

// Byte offset of mosaic pixel (col, row) in an M x M blocked mosaic, M = 1 << log2_side.
inline std::size_t mosaic_offset(int log2_side, int col, int row) {
  return (static_cast<std::size_t>(((row >> 3) << (log2_side - 3)) + (col >> 3)) << 6) |
         static_cast<std::size_t>(((row & 7) << 3) | (col & 7));
}

// The mosaic as the samplers read it: M x M blocked levels (followed by kMosaicPad readable
// bytes), M = 1 << log2_side, and the uniform squares of its tiles, (M / 16)^2 row-major.
struct MosaicView {
  const std::uint8_t* levels = nullptr;
  const std::int32_t* uniform = nullptr;
  // Per square s, the value (level / 250) shared by s and its neighbours to the right, below
  // and below right (indices mod M / 16), or -1: one lookup covers a chunk's 2 x 2 squares.
  const float* uniform_quad = nullptr;
  int log2_side = 0;
};

// Fills MosaicView::uniform_quad from MosaicView::uniform, (M / 16)^2 squares.
void uniform_quads(const std::int32_t* uniform, int log2_side, float* uniform_quad);

// Fills the H x W float view `out` (row-major) with the values q / 250 of the levels q picked
// from the mosaic. Sixteen pixels of a row span less than 16 mosaic pixels each way, so they lie
// in at most 2 x 2 uniform squares: when those hold one level, the sixteen get it without a
// gather.
void sample_nearest(const MosaicView& mosaic, const NearestMap& map, int width, int height,
                    float* out);
// The same, as levels.
void sample_nearest_levels(const MosaicView& mosaic, const NearestMap& map, int width, int height,
                           std::uint8_t* out);

// dst[i] = q / 250 for q = src[i], correctly rounded: equal to bev_level_value(src[i]).
void levels_to_values(const std::uint8_t* src, float* dst, std::size_t n);
// The same where dst already holds zeros: runs of 16 zero levels are skipped, not written.
void levels_to_values_over_zeros(const std::uint8_t* src, float* dst, std::size_t n);

// A convex quad (a triangle repeats an edge) prepared for fill_quad, in raster pixels:
// e_k(u, v) = nx[k] u + ny[k] v + c[k] is the signed distance to edge k (> 0 inside) plus the
// fringe's reach, so that alpha = clamp(min_k e_k, 0, 1). inv_nx[k] is 1 / nx[k], or 0 for an
// edge along u. Rows v0..v1 and columns within [u_lo, u_hi] can be touched.
struct QuadCoverage {
  double nx[4], ny[4], c[4], inv_nx[4];
  double u_lo = 0, u_hi = 0;
  int v0 = 0, v1 = -1;
  // The quad spans at most 16 columns: every row visits all of them (alpha is 0 where it does
  // not reach) instead of computing its exact span, which costs more than the pixels it saves.
  bool narrow = false;
};

// Paints `level` over the quad into the W-column plane (rows v0..v1 must exist, and 16 bytes past
// the plane must be writable): per pixel, a = (int)(256 alpha + 0.5) and
// p += ((level - p) a + 128) >> 8. Widens span_lo[v], span_hi[v] to the columns it visits and
// returns how many pixels it visited.
int fill_quad(const QuadCoverage& quad, std::uint8_t level, std::uint8_t* plane, int width,
              int* span_lo, int* span_hi);
constexpr std::size_t kPlanePad = 16;  // bytes past a plane that fill_quad may rewrite unchanged

}  // namespace bevsim::bev_detail
