#include "sim/bev/kernels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#if defined(__x86_64__) && defined(__GNUC__)
// GCC 12's AVX-512 intrinsics start vectors from _mm512_undefined_*, which -Wmaybe-uninitialized
// reports from inside the system header (a known false positive, GCC bug 105593).
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>
#define BEVSIM_BEV_X86 1
#endif

namespace bevsim::bev_detail {

namespace {

// The widest instruction set the kernels may use: AVX-512 (with BW and VL), AVX2 (with FMA) or
// none, as the CPU allows, capped by $BEVSIM_BEV_SIMD ("avx512", "avx2" or "scalar"), which
// lets tests check that every version gives the same bytes.
enum class Simd { scalar = 0, avx2 = 1, avx512 = 2 };

Simd simd_level() {
  static const Simd level = [] {
    Simd best = Simd::scalar;
#ifdef BEVSIM_BEV_X86
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) best = Simd::avx2;
    if (best == Simd::avx2 && __builtin_cpu_supports("avx512f") &&
        __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl"))
      best = Simd::avx512;
#endif
    if (const char* cap = std::getenv("BEVSIM_BEV_SIMD")) {
      const std::string c = cap;
      const Simd limit = c == "scalar" ? Simd::scalar : c == "avx2" ? Simd::avx2 : Simd::avx512;
      if (static_cast<int>(limit) < static_cast<int>(best)) best = limit;
    }
    return best;
  }();
  return level;
}

}  // namespace

std::shared_ptr<const Tile> TileCache::find(int tx, int ty) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(key(tx, ty));
  if (it == entries_.end()) return nullptr;
  it->second.last_use = ++clock_;
  return it->second.tile;
}

std::shared_ptr<const Tile> TileCache::insert(int tx, int ty, std::shared_ptr<const Tile> tile) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto [it, fresh] = entries_.try_emplace(key(tx, ty));
  it->second.last_use = ++clock_;
  if (!fresh) return it->second.tile;
  it->second.tile = std::move(tile);
  if (entries_.size() > capacity_) {
    // Evicting scans the cache, but it happens at most once per rendered tile, and rendering a
    // tile costs far more than the scan.
    auto oldest = entries_.end();
    for (auto e = entries_.begin(); e != entries_.end(); ++e)
      if (e != it && (oldest == entries_.end() || e->second.last_use < oldest->second.last_use))
        oldest = e;
    if (oldest != entries_.end()) entries_.erase(oldest);
  }
  return it->second.tile;
}

std::size_t TileCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

namespace {

// Two ways to get the correctly rounded float q / 250 without a division, each checked against
// bev_level_value for all 256 levels by tests/sim/bev/rasterizer_test.cpp:
//  - scalar: through double, q * (1.0 / 250) rounded to float;
//  - SIMD: r = q * m (m = 1 / 250.f) is at most one ulp off, and one FMA step,
//    r + (q - 250 r) m with both products fused, corrects it. Explicit FMA instructions give the
//    same bits on every CPU that has them (-ffp-contract=off only stops implicit fusing).
constexpr double kInvLevels = 1.0 / 250.0;
constexpr float kInvLevelsF = 1.0f / 250.0f;

// The value of every level, for the sixteen pixels of a uniform chunk.
struct LevelValues {
  float value[256];
  LevelValues() {
    for (int q = 0; q < 256; ++q) value[q] = static_cast<float>(q * kInvLevels);
  }
};
const LevelValues kLevelValues;

// The level shared by the uniform squares of the chunk of 16 pixels starting at (x, y) in 16.16
// mosaic pixels (steps dx, dy per pixel), or -1. Lanes 0 and 15 are the chunk's extremes along
// both axes, and the chunk spans less than 16 pixels each way, so the squares of those two
// lanes' columns and rows are all the squares it touches. The fixed-point values are not yet
// wrapped; the square indices are.
inline int chunk_level(const MosaicView& m, std::int32_t x, std::int32_t y, std::int32_t dx,
                       std::int32_t dy) {
  const int log2_squares = m.log2_side - 4;  // kUniformPx = 16
  const std::int32_t smask = (1 << log2_squares) - 1;
  const std::int32_t sx0 = (x >> 20) & smask, sx1 = ((x + 15 * dx) >> 20) & smask;
  const std::int32_t sy0 = (y >> 20) & smask, sy1 = ((y + 15 * dy) >> 20) & smask;
  const std::int32_t* u = m.uniform;
  const int a = u[(sy0 << log2_squares) | sx0], b = u[(sy0 << log2_squares) | sx1];
  const int c = u[(sy1 << log2_squares) | sx0], d = u[(sy1 << log2_squares) | sx1];
  return (a == b && a == c && a == d) ? a : -1;
}

template <typename Out, typename Convert>
void sample_scalar(const MosaicView& m, const NearestMap& map, int width, int height, Out* out,
                   Convert convert) {
  const int log2_side = m.log2_side;
  const std::int32_t mask = (1 << log2_side) - 1;
  for (int v = 0; v < height; ++v) {
    const std::int32_t fx = map.fx0 + v * map.dxv, fy = map.fy0 + v * map.dyv;
    Out* row = out + static_cast<std::size_t>(v) * width;
    for (int u = 0; u < width; ++u) {
      const std::int32_t col = ((fx + u * map.dxu) >> 16) & mask;
      const std::int32_t r = ((fy + u * map.dyu) >> 16) & mask;
      row[u] = convert(m.levels[mosaic_offset(log2_side, col, r)]);
    }
  }
}

void sample_float_scalar(const MosaicView& m, const NearestMap& map, int width, int height,
                         float* out) {
  sample_scalar(m, map, width, height, out,
                [](std::uint8_t q) { return static_cast<float>(q * kInvLevels); });
}

#ifdef BEVSIM_BEV_X86
__attribute__((target("avx512f"))) void sample_float_avx512(const MosaicView& m,
                                                            const NearestMap& map, int width,
                                                            int height, float* out) {
  const int log2_side = m.log2_side;
  const std::int32_t mask = (1 << log2_side) - 1;
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512i step_x = _mm512_mullo_epi32(lane, _mm512_set1_epi32(map.dxu));
  const __m512i step_y = _mm512_mullo_epi32(lane, _mm512_set1_epi32(map.dyu));
  const __m512i vmask = _mm512_set1_epi32(mask);
  const __m512i seven = _mm512_set1_epi32(7);
  const __m512i byte = _mm512_set1_epi32(0xff);
  const __m128i block_row_shift = _mm_cvtsi32_si128(log2_side - 3 + 6);
  const __m512 inv = _mm512_set1_ps(kInvLevelsF), levels = _mm512_set1_ps(250.0f);
  // Chunk classification, vectorized: sixteen chunks (256 pixels) of a row at once, lane j the
  // chunk starting at pixel 16 j. A chunk's squares are the 2 x 2 from the one under its
  // smallest column and row (lane 0 or lane 15, by the signs of the steps), so one gather of
  // uniform_quad classifies sixteen chunks and gives their values. It is done for a block of
  // rows before they are sampled, so that its latency overlaps instead of stalling every row.
  const int log2_squares = log2_side - 4;
  const __m512i smask = _mm512_set1_epi32((1 << log2_squares) - 1);
  const __m512i chunk_x =
      _mm512_add_epi32(_mm512_mullo_epi32(lane, _mm512_set1_epi32(16 * map.dxu)),
                       _mm512_set1_epi32(map.dxu < 0 ? 15 * map.dxu : 0));
  const __m512i chunk_y =
      _mm512_add_epi32(_mm512_mullo_epi32(lane, _mm512_set1_epi32(16 * map.dyu)),
                       _mm512_set1_epi32(map.dyu < 0 ? 15 * map.dyu : 0));
  const __m128i square_row_shift = _mm_cvtsi32_si128(log2_squares);
  constexpr int kRowBlock = 8, kMaxGroups = 16;  // widths up to 4096 px
  const int groups = (width / 16 + 15) / 16;
  alignas(64) float block_values[kRowBlock][kMaxGroups][16];
  __mmask16 block_uniform[kRowBlock][kMaxGroups];
  for (int v0 = 0; v0 < height; v0 += kRowBlock) {
    const int rows = std::min(kRowBlock, height - v0);
    for (int r = 0; r < rows; ++r) {
      const int v = v0 + r;
      const std::int32_t fx = map.fx0 + v * map.dxv, fy = map.fy0 + v * map.dyv;
      for (int g = 0; g < groups; ++g) {
        const int u = 256 * g;
        const __m512i x0 = _mm512_add_epi32(_mm512_set1_epi32(fx + u * map.dxu), chunk_x);
        const __m512i y0 = _mm512_add_epi32(_mm512_set1_epi32(fy + u * map.dyu), chunk_y);
        const __m512i sx = _mm512_and_si512(_mm512_srai_epi32(x0, 20), smask);
        const __m512i sy =
            _mm512_sll_epi32(_mm512_and_si512(_mm512_srai_epi32(y0, 20), smask), square_row_shift);
        const __m512 value = _mm512_i32gather_ps(_mm512_or_si512(sy, sx), m.uniform_quad, 4);
        block_uniform[r][g] = _mm512_cmp_ps_mask(value, _mm512_setzero_ps(), _CMP_GE_OQ);
        _mm512_store_ps(block_values[r][g], value);
      }
    }
    for (int r = 0; r < rows; ++r) {
      const int v = v0 + r;
      const std::int32_t fx = map.fx0 + v * map.dxv, fy = map.fy0 + v * map.dyv;
      float* row = out + static_cast<std::size_t>(v) * width;
      int u = 0;
      for (; u + 16 <= width; u += 16) {
        const int chunk = (u >> 4) & 15, g = u >> 8;
        if ((block_uniform[r][g] >> chunk) & 1) {
          _mm512_storeu_ps(row + u, _mm512_set1_ps(block_values[r][g][chunk]));
          continue;
        }
        const std::int32_t x0 = fx + u * map.dxu, y0 = fy + u * map.dyu;
        const __m512i x = _mm512_add_epi32(_mm512_set1_epi32(x0), step_x);
        const __m512i y = _mm512_add_epi32(_mm512_set1_epi32(y0), step_y);
        const __m512i col = _mm512_and_si512(_mm512_srai_epi32(x, 16), vmask);
        const __m512i mrow = _mm512_and_si512(_mm512_srai_epi32(y, 16), vmask);
        // mosaic_offset: ((row >> 3) << (log2 - 3 + 6)) + ((col >> 3) << 6) + ((row & 7) << 3)
        // + (col & 7)
        const __m512i blocks =
            _mm512_add_epi32(_mm512_sll_epi32(_mm512_srli_epi32(mrow, 3), block_row_shift),
                             _mm512_slli_epi32(_mm512_srli_epi32(col, 3), 6));
        const __m512i inner = _mm512_or_si512(_mm512_slli_epi32(_mm512_and_si512(mrow, seven), 3),
                                              _mm512_and_si512(col, seven));
        const __m512i idx = _mm512_or_si512(blocks, inner);
        const __m512i q = _mm512_and_si512(_mm512_i32gather_epi32(idx, m.levels, 1), byte);
        const __m512 qf = _mm512_cvtepi32_ps(q);
        const __m512 r0 = _mm512_mul_ps(qf, inv);
        _mm512_storeu_ps(row + u, _mm512_fmadd_ps(_mm512_fnmadd_ps(r0, levels, qf), inv, r0));
      }
      for (; u < width; ++u) {
        const std::int32_t col = ((fx + u * map.dxu) >> 16) & mask;
        const std::int32_t rr = ((fy + u * map.dyu) >> 16) & mask;
        row[u] = static_cast<float>(m.levels[mosaic_offset(log2_side, col, rr)] * kInvLevels);
      }
    }
  }
}

__attribute__((target("avx2,fma"))) void sample_float_avx2(const MosaicView& m,
                                                           const NearestMap& map, int width,
                                                           int height, float* out) {
  const int log2_side = m.log2_side;
  const std::int32_t mask = (1 << log2_side) - 1;
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i step_x = _mm256_mullo_epi32(lane, _mm256_set1_epi32(map.dxu));
  const __m256i step_y = _mm256_mullo_epi32(lane, _mm256_set1_epi32(map.dyu));
  const __m256i eight_x = _mm256_set1_epi32(8 * map.dxu), eight_y = _mm256_set1_epi32(8 * map.dyu);
  const __m256i vmask = _mm256_set1_epi32(mask);
  const __m256i seven = _mm256_set1_epi32(7);
  const __m256i byte = _mm256_set1_epi32(0xff);
  const __m128i block_row_shift = _mm_cvtsi32_si128(log2_side - 3 + 6);
  const __m256 inv = _mm256_set1_ps(kInvLevelsF), levels = _mm256_set1_ps(250.0f);
  const int* base = reinterpret_cast<const int*>(m.levels);
  for (int v = 0; v < height; ++v) {
    const std::int32_t fx = map.fx0 + v * map.dxv, fy = map.fy0 + v * map.dyv;
    float* row = out + static_cast<std::size_t>(v) * width;
    int u = 0;
    for (; u + 16 <= width; u += 16) {
      const std::int32_t x0 = fx + u * map.dxu, y0 = fy + u * map.dyu;
      const int level = chunk_level(m, x0, y0, map.dxu, map.dyu);
      if (level >= 0) {
        const __m256 value = _mm256_set1_ps(kLevelValues.value[level]);
        _mm256_storeu_ps(row + u, value);
        _mm256_storeu_ps(row + u + 8, value);
        continue;
      }
      __m256i x = _mm256_add_epi32(_mm256_set1_epi32(x0), step_x);
      __m256i y = _mm256_add_epi32(_mm256_set1_epi32(y0), step_y);
      for (int half = 0; half < 2; ++half) {
        const __m256i col = _mm256_and_si256(_mm256_srai_epi32(x, 16), vmask);
        const __m256i r = _mm256_and_si256(_mm256_srai_epi32(y, 16), vmask);
        const __m256i blocks =
            _mm256_add_epi32(_mm256_sll_epi32(_mm256_srli_epi32(r, 3), block_row_shift),
                             _mm256_slli_epi32(_mm256_srli_epi32(col, 3), 6));
        const __m256i inner = _mm256_or_si256(_mm256_slli_epi32(_mm256_and_si256(r, seven), 3),
                                              _mm256_and_si256(col, seven));
        const __m256i idx = _mm256_or_si256(blocks, inner);
        const __m256i q = _mm256_and_si256(_mm256_i32gather_epi32(base, idx, 1), byte);
        const __m256 qf = _mm256_cvtepi32_ps(q);
        const __m256 r0 = _mm256_mul_ps(qf, inv);
        _mm256_storeu_ps(row + u + 8 * half,
                         _mm256_fmadd_ps(_mm256_fnmadd_ps(r0, levels, qf), inv, r0));
        x = _mm256_add_epi32(x, eight_x);
        y = _mm256_add_epi32(y, eight_y);
      }
    }
    for (; u < width; ++u) {
      const std::int32_t col = ((fx + u * map.dxu) >> 16) & mask;
      const std::int32_t r = ((fy + u * map.dyu) >> 16) & mask;
      row[u] = static_cast<float>(m.levels[mosaic_offset(log2_side, col, r)] * kInvLevels);
    }
  }
}
#endif

using SampleFn = void (*)(const MosaicView&, const NearestMap&, int, int, float*);

SampleFn pick_sampler() {
#ifdef BEVSIM_BEV_X86
  if (simd_level() == Simd::avx512) return sample_float_avx512;
  if (simd_level() == Simd::avx2) return sample_float_avx2;
#endif
  return sample_float_scalar;
}

void levels_scalar(const std::uint8_t* src, float* dst, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) dst[i] = static_cast<float>(src[i] * kInvLevels);
}

#ifdef BEVSIM_BEV_X86
__attribute__((target("avx512f"))) void levels_avx512(const std::uint8_t* src, float* dst,
                                                      std::size_t n) {
  const __m512 inv = _mm512_set1_ps(kInvLevelsF), levels = _mm512_set1_ps(250.0f);
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m512 qf = _mm512_cvtepi32_ps(
        _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i))));
    const __m512 r0 = _mm512_mul_ps(qf, inv);
    _mm512_storeu_ps(dst + i, _mm512_fmadd_ps(_mm512_fnmadd_ps(r0, levels, qf), inv, r0));
  }
  levels_scalar(src + i, dst + i, n - i);
}

__attribute__((target("avx512f"))) void levels_over_zeros_avx512(const std::uint8_t* src,
                                                                 float* dst, std::size_t n) {
  const __m512 inv = _mm512_set1_ps(kInvLevelsF), levels = _mm512_set1_ps(250.0f);
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m128i q = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i));
    if (_mm_testz_si128(q, q)) continue;
    const __m512 qf = _mm512_cvtepi32_ps(_mm512_cvtepu8_epi32(q));
    const __m512 r0 = _mm512_mul_ps(qf, inv);
    _mm512_storeu_ps(dst + i, _mm512_fmadd_ps(_mm512_fnmadd_ps(r0, levels, qf), inv, r0));
  }
  levels_scalar(src + i, dst + i, n - i);
}

__attribute__((target("avx2,fma"))) void levels_avx2(const std::uint8_t* src, float* dst,
                                                     std::size_t n) {
  const __m256 inv = _mm256_set1_ps(kInvLevelsF), levels = _mm256_set1_ps(250.0f);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 qf = _mm256_cvtepi32_ps(
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(src + i))));
    const __m256 r0 = _mm256_mul_ps(qf, inv);
    _mm256_storeu_ps(dst + i, _mm256_fmadd_ps(_mm256_fnmadd_ps(r0, levels, qf), inv, r0));
  }
  levels_scalar(src + i, dst + i, n - i);
}
#endif

using LevelsFn = void (*)(const std::uint8_t*, float*, std::size_t);

LevelsFn pick_levels_over_zeros() {
#ifdef BEVSIM_BEV_X86
  if (simd_level() == Simd::avx512) return levels_over_zeros_avx512;
  if (simd_level() == Simd::avx2) return levels_avx2;
#endif
  return levels_scalar;
}

LevelsFn pick_levels() {
#ifdef BEVSIM_BEV_X86
  if (simd_level() == Simd::avx512) return levels_avx512;
  if (simd_level() == Simd::avx2) return levels_avx2;
#endif
  return levels_scalar;
}

}  // namespace

void uniform_quads(const std::int32_t* uniform, int log2_side, float* uniform_quad) {
  const int log2_squares = log2_side - 4, n = 1 << log2_squares;
  for (int sy = 0; sy < n; ++sy)
    for (int sx = 0; sx < n; ++sx) {
      const int right = (sx + 1) & (n - 1), down = (sy + 1) & (n - 1);
      const std::int32_t a = uniform[(sy << log2_squares) | sx];
      const bool same = a >= 0 && uniform[(sy << log2_squares) | right] == a &&
                        uniform[(down << log2_squares) | sx] == a &&
                        uniform[(down << log2_squares) | right] == a;
      uniform_quad[(sy << log2_squares) | sx] = same ? kLevelValues.value[a] : -1.0f;
    }
}

void sample_nearest(const MosaicView& mosaic, const NearestMap& map, int width, int height,
                    float* out) {
  static const SampleFn fn = pick_sampler();
  fn(mosaic, map, width, height, out);
}

namespace {

// The columns [ua, ub] of row v where every e_k >= 0 (empty when ua > ub).
inline void row_range(const QuadCoverage& q, int v, int width, int& ua, int& ub) {
  if (q.narrow) {  // the whole box's columns: one SIMD step anyway
    ua = std::max(0, static_cast<int>(std::ceil(q.u_lo)));
    ub = std::min(width - 1, static_cast<int>(std::floor(q.u_hi)));
    return;
  }
  double lo = q.u_lo, hi = q.u_hi;
  for (int k = 0; k < 4; ++k) {
    const double t = -(q.ny[k] * v + q.c[k]);  // e_k >= 0 <=> nx u >= t
    if (q.nx[k] > 1e-9)
      lo = std::max(lo, t * q.inv_nx[k]);
    else if (q.nx[k] < -1e-9)
      hi = std::min(hi, t * q.inv_nx[k]);
    else if (t > 0.0)
      hi = lo - 1.0;
  }
  ua = std::max(0, static_cast<int>(std::ceil(lo)));
  ub = std::min(width - 1, static_cast<int>(std::floor(hi)));
}

// Per row, e_k at the first visited column (base) and its step along u, both in float. The
// same expressions in the same order in both versions (mul, then add; min(a, b) is
// a < b ? a : b, as _mm256_min_ps), so that they give the same bytes.
inline void row_start(const QuadCoverage& q, int v, int ua, float base[4], float step[4]) {
  for (int k = 0; k < 4; ++k) {
    base[k] = static_cast<float>(q.nx[k] * ua + q.ny[k] * v + q.c[k]);
    step[k] = static_cast<float>(q.nx[k]);
  }
}

inline std::uint8_t blend_pixel(const float base[4], const float step[4], int i, std::uint8_t level,
                                std::uint8_t p) {
  const float x = static_cast<float>(i);
  const float d0 = base[0] + step[0] * x, d1 = base[1] + step[1] * x;
  const float d2 = base[2] + step[2] * x, d3 = base[3] + step[3] * x;
  const float d01 = d0 < d1 ? d0 : d1, d23 = d2 < d3 ? d2 : d3;
  float alpha = d01 < d23 ? d01 : d23;
  alpha = alpha > 0.0f ? alpha : 0.0f;
  alpha = alpha < 1.0f ? alpha : 1.0f;
  const std::int32_t a = static_cast<std::int32_t>(alpha * 256.0f + 0.5f);
  return static_cast<std::uint8_t>(p + (((level - p) * a + 128) >> 8));
}

// Blends `level` into the n pixels of one row from px on, with coverage alpha = the clamped min
// of e_k = base[k] + step[k] * i at pixel i; one version per instruction set.
void blend_row_scalar(std::uint8_t* px, int n, const float base[4], const float step[4], std::uint8_t level) {
  for (int i = 0; i < n; ++i) px[i] = blend_pixel(base, step, i, level, px[i]);
}

#ifdef BEVSIM_BEV_X86
// Eight pixels at a time; lanes past the row's end get a = 0, which leaves their bytes as they
// are (((level - p) 0 + 128) >> 8 = 0), so whole groups of 8 are written back.
__attribute__((target("avx2"))) void blend_row_avx2(std::uint8_t* px, int n, const float base[4],
                                                    const float step[4], std::uint8_t level) {
  const __m256 lane = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i lane_i = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  const __m256 scale = _mm256_set1_ps(256.0f), half = _mm256_set1_ps(0.5f);
  const __m256i lvl = _mm256_set1_epi32(level), round = _mm256_set1_epi32(128);
  __m256 b[4], st[4];
  for (int k = 0; k < 4; ++k) {
    b[k] = _mm256_set1_ps(base[k]);
    st[k] = _mm256_set1_ps(step[k]);
  }
  for (int i = 0; i < n; i += 8) {
    const __m256 x = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(i)), lane);
    __m256 d[4];
    for (int k = 0; k < 4; ++k) d[k] = _mm256_add_ps(b[k], _mm256_mul_ps(st[k], x));
    __m256 alpha = _mm256_min_ps(_mm256_min_ps(d[0], d[1]), _mm256_min_ps(d[2], d[3]));
    alpha = _mm256_min_ps(_mm256_max_ps(alpha, zero), one);
    __m256i a = _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(alpha, scale), half));
    const __m256i inside = _mm256_cmpgt_epi32(_mm256_set1_epi32(n - i), lane_i);
    a = _mm256_and_si256(a, inside);
    const __m256i p =
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(px + i)));
    const __m256i delta = _mm256_srai_epi32(
        _mm256_add_epi32(_mm256_mullo_epi32(_mm256_sub_epi32(lvl, p), a), round), 8);
    const __m256i out = _mm256_add_epi32(p, delta);  // in [0, 255]
    const __m128i out16 =
        _mm_packus_epi32(_mm256_castsi256_si128(out), _mm256_extracti128_si256(out, 1));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(px + i), _mm_packus_epi16(out16, out16));
  }
}

// Sixteen pixels at a time with masked byte loads and stores, so that a row of up to 16 pixels
// (most of an actor's) is one step.
__attribute__((target("avx512f,avx512bw,avx512vl"))) void blend_row_avx512(std::uint8_t* px, int n,
                                                                           const float base[4],
                                                                           const float step[4],
                                                                           std::uint8_t level) {
  const __m512 lane = _mm512_setr_ps(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f);
  const __m512 scale = _mm512_set1_ps(256.0f), half = _mm512_set1_ps(0.5f);
  const __m512i lvl = _mm512_set1_epi32(level), round = _mm512_set1_epi32(128);
  __m512 b[4], st[4];
  for (int k = 0; k < 4; ++k) {
    b[k] = _mm512_set1_ps(base[k]);
    st[k] = _mm512_set1_ps(step[k]);
  }
  for (int i = 0; i < n; i += 16) {
    const __mmask16 inside = static_cast<__mmask16>(n - i >= 16 ? 0xffff : (1u << (n - i)) - 1u);
    const __m512 x = _mm512_add_ps(_mm512_set1_ps(static_cast<float>(i)), lane);
    __m512 d[4];
    for (int k = 0; k < 4; ++k) d[k] = _mm512_add_ps(b[k], _mm512_mul_ps(st[k], x));
    __m512 alpha = _mm512_min_ps(_mm512_min_ps(d[0], d[1]), _mm512_min_ps(d[2], d[3]));
    alpha = _mm512_min_ps(_mm512_max_ps(alpha, zero), one);
    const __m512i a = _mm512_cvttps_epi32(_mm512_add_ps(_mm512_mul_ps(alpha, scale), half));
    const __m512i p = _mm512_cvtepu8_epi32(_mm_maskz_loadu_epi8(inside, px + i));
    const __m512i delta = _mm512_srai_epi32(
        _mm512_add_epi32(_mm512_mullo_epi32(_mm512_sub_epi32(lvl, p), a), round), 8);
    _mm_mask_storeu_epi8(px + i, inside, _mm512_cvtepi32_epi8(_mm512_add_epi32(p, delta)));
  }
}
#endif

using BlendRowFn = void (*)(std::uint8_t*, int, const float[4], const float[4], std::uint8_t);

// The rows of the quad that it covers: each row's span is recorded and BlendRow blends it.
// Returns the pixels visited. Inlined into each fill_quad_<isa>, so that the row body is too.
template <BlendRowFn BlendRow>
__attribute__((always_inline)) inline int fill_rows(const QuadCoverage& q, std::uint8_t level, std::uint8_t* plane,
                                                    int width, int* span_lo, int* span_hi) {
  int visited = 0;
  for (int v = q.v0; v <= q.v1; ++v) {
    int ua, ub;
    row_range(q, v, width, ua, ub);
    if (ua > ub) continue;
    visited += ub - ua + 1;
    span_lo[v] = std::min(span_lo[v], ua);
    span_hi[v] = std::max(span_hi[v], ub);
    float base[4], step[4];
    row_start(q, v, ua, base, step);
    BlendRow(plane + static_cast<std::size_t>(v) * width + ua, ub - ua + 1, base, step, level);
  }
  return visited;
}

int fill_quad_scalar(const QuadCoverage& q, std::uint8_t level, std::uint8_t* plane, int width, int* span_lo,
                     int* span_hi) {
  return fill_rows<blend_row_scalar>(q, level, plane, width, span_lo, span_hi);
}

#ifdef BEVSIM_BEV_X86
__attribute__((target("avx2"))) int fill_quad_avx2(const QuadCoverage& q, std::uint8_t level, std::uint8_t* plane,
                                                   int width, int* span_lo, int* span_hi) {
  return fill_rows<blend_row_avx2>(q, level, plane, width, span_lo, span_hi);
}

__attribute__((target("avx512f,avx512bw,avx512vl"))) int fill_quad_avx512(const QuadCoverage& q, std::uint8_t level,
                                                                          std::uint8_t* plane, int width,
                                                                          int* span_lo, int* span_hi) {
  return fill_rows<blend_row_avx512>(q, level, plane, width, span_lo, span_hi);
}
#endif

using FillFn = int (*)(const QuadCoverage&, std::uint8_t, std::uint8_t*, int, int*, int*);

FillFn pick_fill() {
#ifdef BEVSIM_BEV_X86
  if (simd_level() == Simd::avx512) return fill_quad_avx512;
  if (simd_level() == Simd::avx2) return fill_quad_avx2;
#endif
  return fill_quad_scalar;
}

}  // namespace

int fill_quad(const QuadCoverage& quad, std::uint8_t level, std::uint8_t* plane, int width,
              int* span_lo, int* span_hi) {
  static const FillFn fn = pick_fill();
  return fn(quad, level, plane, width, span_lo, span_hi);
}

void levels_to_values(const std::uint8_t* src, float* dst, std::size_t n) {
  static const LevelsFn fn = pick_levels();
  fn(src, dst, n);
}

void levels_to_values_over_zeros(const std::uint8_t* src, float* dst, std::size_t n) {
  static const LevelsFn fn = pick_levels_over_zeros();
  fn(src, dst, n);
}

void sample_nearest_levels(const MosaicView& mosaic, const NearestMap& map, int width, int height,
                           std::uint8_t* out) {
  sample_scalar(mosaic, map, width, height, out, [](std::uint8_t q) { return q; });
}

}  // namespace bevsim::bev_detail
