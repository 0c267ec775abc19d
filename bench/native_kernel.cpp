// One compilation of the native reference; bench/CMakeLists.txt builds this file once per
// variant with different instruction-set flags and defines SBN_VARIANT (symbol),
// SBN_VARIANT_NAME and SBN_VARIANT_FLAGS. Everything else is in an anonymous namespace, so
// the variants never share a (differently compiled) function.
//
// The arithmetic is shaders/accel.comp's and shaders/move.comp's, operation for operation,
// in float32, with no fused multiply-add (the project builds with -ffp-contract=off and
// lavapipe does not fuse either). The pair weight is the shader's own function
// (law_weight_over_sin, kahan_add, safe_length and rotate_by_axis in shaders/sim_float.h,
// on the lanes' components); the push values come from sim_push(), as the
// device's do. In short:
//   dv = x_j - x_i, c = cross(dv, x_i), s2 = dot(c, c), s = sqrt(s2), cos = dot(x_i, x_j);
//   inverse square: theta = own atan2 (A&S 4.4.49), no floor; s_far = max(s, -cos * antipode)
//     when the antipode rounding is on (ROUND_ANTIPODE), else s; w/s = 1 / (theta * theta * s_far);
//   cosine: w/s = max(cos, 0) / s; cosine-all: w/s = cos / s; chord: w/s = 1 / sqrt(dot(dv, dv));
//   0 where s2 <= MIN_S2 (1e-24, kMinSin2);
//   32 terms per partial sum, partial sums added with Kahan compensation;
//   |total| = m * length(total / m), m the largest |component| (0 if m = 0);
//   a = (|total| * qs2 > cap ? cap / |total| : qs2) * total.
// Each SIMD lane is one target i and adds its j terms in the shader's order, so a lane
// computes what one shader invocation computes. sbn-speed checks this to the bit against the
// device on inputs that reach every branch (docs/speed.md).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include "native_kernel.h"
#include "shaders/sim_float.h"

#ifndef SBN_VARIANT
#error "define SBN_VARIANT, SBN_VARIANT_NAME and SBN_VARIANT_FLAGS"
#endif

namespace sbn::bench {
namespace {

namespace si = sim_interface;

constexpr uint32_t kBlock = si::BLOCK;
#ifndef SBN_TILE
#define SBN_TILE 32
#endif
constexpr int kTile = SBN_TILE;  // targets per tile (SIMD lanes x unroll)

using si::max;
inline float fsqrt_(float a) { return __builtin_sqrtf(a); }
inline uint32_t umin_(uint32_t a, uint32_t b) { return b < a ? b : a; }

// accel.comp's weight_over_sin: the shader's own function (shaders/sim_float.h) at a fixed
// law and SPEC_ROUND_ANTIPODE, so each instantiation folds to one law's branch.
template <Law LAW, bool ROUND>
inline float weight_over_sin(float s2, float cosv, float chord2, float antipode) {
  return si::law_weight_over_sin(uint32_t(LAW), ROUND, s2, cosv, chord2, antipode);
}

// Targets i0 .. i0 + kTile - 1 (clamped to n - 1 like the shader, stored only when < n).
template <Law LAW, bool ROUND>
void accel_tile(const float* __restrict x, const float* __restrict y, const float* __restrict z, uint32_t n,
                uint32_t i0, float qs2, float cap, float antipode, float* __restrict ax, float* __restrict ay,
                float* __restrict az) {
  alignas(64) float xi[kTile], yi[kTile], zi[kTile];
  alignas(64) float tx[kTile], ty[kTile], tz[kTile], cx[kTile], cy[kTile], cz[kTile];
  for (int t = 0; t < kTile; ++t) {
    uint32_t k = umin_(i0 + uint32_t(t), n - 1u);
    xi[t] = x[k];
    yi[t] = y[k];
    zi[t] = z[k];
    tx[t] = ty[t] = tz[t] = 0.0f;
    cx[t] = cy[t] = cz[t] = 0.0f;
  }
  for (uint32_t j0 = 0; j0 < n; j0 += kBlock) {
    alignas(64) float px[kTile], py[kTile], pz[kTile];
    for (int t = 0; t < kTile; ++t) px[t] = py[t] = pz[t] = 0.0f;
    const uint32_t j1 = umin_(j0 + kBlock, n);
    for (uint32_t j = j0; j < j1; ++j) {
      const float xj = x[j], yj = y[j], zj = z[j];
#pragma omp simd aligned(xi, yi, zi, px, py, pz : 64)
      for (int t = 0; t < kTile; ++t) {
        const float dx = xj - xi[t], dy = yj - yi[t], dz = zj - zi[t];
        // cross(d, x_i)
        const float ccx = dy * zi[t] - dz * yi[t];
        const float ccy = dz * xi[t] - dx * zi[t];
        const float ccz = dx * yi[t] - dy * xi[t];
        const float s2 = ccx * ccx + ccy * ccy + ccz * ccz;
        const float cosv = xi[t] * xj + yi[t] * yj + zi[t] * zj;
        const float chord2 = LAW == Law::Chord ? dx * dx + dy * dy + dz * dz : 1.0f;
        const float w = weight_over_sin<LAW, ROUND>(s2, cosv, chord2, antipode);
        px[t] += ccx * w;
        py[t] += ccy * w;
        pz[t] += ccz * w;
      }
    }
    // The shader's kahan_add (no reassociation: no -ffast-math here).
#pragma omp simd aligned(tx, ty, tz, cx, cy, cz, px, py, pz : 64)
    for (int t = 0; t < kTile; ++t) {
      si::vec3 total{tx[t], ty[t], tz[t]}, comp{cx[t], cy[t], cz[t]};
      si::kahan_add(total, comp, si::vec3{px[t], py[t], pz[t]});
      tx[t] = total.x, ty[t] = total.y, tz[t] = total.z;
      cx[t] = comp.x, cy[t] = comp.y, cz[t] = comp.z;
    }
  }
  for (int t = 0; t < kTile; ++t) {
    uint32_t i = i0 + uint32_t(t);
    if (i >= n) break;
    const float len = si::safe_length(si::vec3{tx[t], ty[t], tz[t]});  // no overflow in the squares
    float f = len * qs2 > cap ? cap / len : qs2;
    ax[i] = f * tx[t];
    ay[i] = f * ty[t];
    az[i] = f * tz[t];
  }
}

template <Law LAW, bool ROUND = false>
void accelerate_law(const NativeState& s, float* ax, float* ay, float* az) {
  const uint32_t n = s.pc.n;
  const long tiles = long((n + kTile - 1) / kTile);
  // Dynamic: like lavapipe handing workgroups to its threads, and robust when another
  // process takes a core for a while (a static split then waits for the slow thread).
#pragma omp parallel for schedule(dynamic, 1)
  for (long k = 0; k < tiles; ++k)
    accel_tile<LAW, ROUND>(s.x.data(), s.y.data(), s.z.data(), n, uint32_t(k) * kTile, s.pc.qs2, s.pc.accel_cap,
                           s.pc.antipode, ax, ay, az);
}

// One instantiation per row of kLaws, found by a fold over the list rather than a switch:
// a law added to src/simulation/laws.h gets its kernel without a line here. The inverse-
// square law also has the antipode rounding variant (SPEC_ROUND_ANTIPODE).
template <Law LAW>
void accelerate_one(const NativeState& s, float* ax, float* ay, float* az) {
  if constexpr (LAW == Law::InverseSquare) {
    if (s.round_antipode) return accelerate_law<LAW, true>(s, ax, ay, az);
  }
  accelerate_law<LAW>(s, ax, ay, az);
}

template <size_t... K>
void accelerate_by_law(const NativeState& s, float* ax, float* ay, float* az, std::index_sequence<K...>) {
  const bool found = ((s.law == kLaws[K].law ? (accelerate_one<kLaws[K].law>(s, ax, ay, az), true) : false) || ...);
  if (!found) throw std::logic_error("native kernel: law " + std::to_string(uint32_t(s.law)) + " is not in kLaws");
}

void accelerate(const NativeState& s, float* ax, float* ay, float* az) {
  accelerate_by_law(s, ax, ay, az, std::make_index_sequence<kLaws.size()>());
}

float iterate(NativeState& s) {
  const long n = long(s.pc.n);
  const float dt = s.pc.dt, max_step = s.pc.max_step, h = 0.5f * dt * dt;
  float largest = 0.0f;
  // Step 1 (move.comp). The O(N) steps run on one thread (vectorised): at these N they cost
  // less than another fork-join would.
#pragma omp simd reduction(max : largest)
  for (long i = 0; i < n; ++i) {
    float dx = s.vx[i] * dt + s.ax[i] * h, dy = s.vy[i] * dt + s.ay[i] * h, dz = s.vz[i] * dt + s.az[i] * h;
    float len = fsqrt_(dx * dx + dy * dy + dz * dz);
    if (len > max_step) {
      float f = max_step / len;
      dx *= f;
      dy *= f;
      dz *= f;
      len = max_step;
    }
    const si::vec3 r = si::rotate_by_axis(si::vec3{s.x[i], s.y[i], s.z[i]}, si::vec3{dx, dy, dz}, len);
    s.x[i] = r.x, s.y[i] = r.y, s.z[i] = r.z;
    largest = max(largest, len);
  }
  // Step 2 (accel.comp, all pairs).
  accelerate(s, s.nx.data(), s.ny.data(), s.nz.data());
  // Step 3 (the tail of accel.comp).
  const float half_dt = 0.5f * dt, wmax = max_step / dt;
#pragma omp simd
  for (long i = 0; i < n; ++i) {
    float wx = s.pc.damping * s.vx[i] + half_dt * (s.ax[i] + s.nx[i]);
    float wy = s.pc.damping * s.vy[i] + half_dt * (s.ay[i] + s.ny[i]);
    float wz = s.pc.damping * s.vz[i] + half_dt * (s.az[i] + s.nz[i]);
    float len = fsqrt_(wx * wx + wy * wy + wz * wz);
    if (len > wmax) {
      float f = wmax / len;
      wx *= f;
      wy *= f;
      wz *= f;
    }
    s.vx[i] = wx;
    s.vy[i] = wy;
    s.vz[i] = wz;
  }
  s.ax.swap(s.nx);
  s.ay.swap(s.ny);
  s.az.swap(s.nz);
  return largest;
}

}  // namespace

extern const NativeKernel SBN_VARIANT;
const NativeKernel SBN_VARIANT = {SBN_VARIANT_NAME, SBN_VARIANT_FLAGS, &accelerate, &iterate};

}  // namespace sbn::bench
