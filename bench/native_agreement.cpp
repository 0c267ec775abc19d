#include "native_agreement.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "sets/basic_sets.h"
#include "shaders/sim_float.h"
#include "simulation/gpu_simulation.h"

namespace sbn::bench {
namespace {

namespace si = sim_interface;

constexpr uint32_t kIterations = 5;

glm::dvec3 as_float(const glm::dvec3& p) { return glm::dvec3(glm::vec3(p)); }

// 40 random points, then pairs that reach the edge branches (every coordinate a float32):
// 6 exact antipodal pairs (|c|^2 = 0), 4 near-antipodal pairs 3e-4..2e-2 rad off (inside and
// outside an antipode radius of 1e-2), 3 pairs whose |c|^2 is 9e-26..2.5e-25 (<= MIN_S2 but
// not 0; 1e-13..5e-13 off an antipode, so prepare_start leaves them) and one at 4e-24 (just
// above MIN_S2).
Points edge_points() {
  Points x = random_points(40, 11);
  for (auto& p : x) p = as_float(p);
  Points extra = random_points(10, 12);
  for (int k = 0; k < 6; ++k) {
    glm::dvec3 p = as_float(extra[k]);
    x.push_back(p);
    x.push_back(-p);
  }
  const double offsets[4] = {3e-4, 1e-3, 3e-3, 2e-2};
  for (int k = 0; k < 4; ++k) {
    glm::dvec3 p = as_float(extra[6 + k]);
    glm::dvec3 t = glm::normalize(glm::cross(p, glm::dvec3(0.36, 0.48, 0.8)));
    x.push_back(p);
    x.push_back(as_float(-(std::cos(offsets[k]) * p + std::sin(offsets[k]) * t)));
  }
  x.push_back({0, 0, 1});
  x.push_back({double(1e-13f), 0, -1});
  x.push_back({0, 1, 0});
  x.push_back({0, -1, double(3e-13f)});
  x.push_back({1, 0, 0});
  x.push_back({-1, double(5e-13f), 0});
  x.push_back({double(0.6f), double(0.8f), 0});
  x.push_back({-double(0.6f), -double(0.8f), double(2e-12f)});
  return x;
}

// accel.comp's initial accelerations one target at a time, with no SIMD layout (the pair
// weight is the shader's own law_weight_over_sin, shaders/sim_float.h):
// the reference the native kernel is also checked against on starts the device path never
// gets (prepare_start jitters pairs closer than 1e-6, where a theta floor would act).
std::vector<float> scalar_accelerations(const NativeState& s) {
  const uint32_t n = s.pc.n;
  std::vector<float> out(3 * n);
  for (uint32_t i = 0; i < n; ++i) {
    const float xi[3] = {s.x[i], s.y[i], s.z[i]};
    si::vec3 total{0, 0, 0}, comp{0, 0, 0};
    for (uint32_t j0 = 0; j0 < n; j0 += si::BLOCK) {
      float part[3] = {0, 0, 0};
      for (uint32_t j = j0; j < std::min(j0 + si::BLOCK, n); ++j) {
        const float xj[3] = {s.x[j], s.y[j], s.z[j]};
        const float dv[3] = {xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]};
        const float c[3] = {dv[1] * xi[2] - dv[2] * xi[1], dv[2] * xi[0] - dv[0] * xi[2],
                            dv[0] * xi[1] - dv[1] * xi[0]};
        const float s2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        const float cosv = xi[0] * xj[0] + xi[1] * xj[1] + xi[2] * xj[2];
        const float chord2 = dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2];
        const float w = si::law_weight_over_sin(uint32_t(s.law), s.round_antipode, s2, cosv, chord2, s.pc.antipode);
        for (int k = 0; k < 3; ++k) part[k] += c[k] * w;
      }
      si::kahan_add(total, comp, si::vec3{part[0], part[1], part[2]});
    }
    const float len = si::safe_length(total);
    float f = len * s.pc.qs2 > s.pc.accel_cap ? s.pc.accel_cap / len : s.pc.qs2;
    out[3 * i] = f * total.x;
    out[3 * i + 1] = f * total.y;
    out[3 * i + 2] = f * total.z;
  }
  return out;
}

int64_t ordered(float f) {
  int32_t i;
  std::memcpy(&i, &f, 4);
  return i < 0 ? int64_t(INT32_MIN) - i : i;
}

void compare(float a, float b, Difference& row) {
  ++row.floats;
  uint32_t ua, ub;
  std::memcpy(&ua, &a, 4);
  std::memcpy(&ub, &b, 4);
  if (ua == ub) return;
  ++row.differing;
  int64_t d = std::llabs(ordered(a) - ordered(b));
  row.max_ulps = std::max<uint32_t>(row.max_ulps, uint32_t(std::min<int64_t>(d, UINT32_MAX)));
}

void compare_state(const GpuSimulation& gpu, const NativeState& s, bool positions, Difference& row) {
  std::vector<glm::dvec3> a = gpu.accelerations();
  for (uint32_t i = 0; i < s.pc.n; ++i) {
    compare(float(a[i].x), s.ax[i], row);
    compare(float(a[i].y), s.ay[i], row);
    compare(float(a[i].z), s.az[i], row);
  }
  if (!positions) return;
  Points x = gpu.positions();
  for (uint32_t i = 0; i < s.pc.n; ++i) {
    compare(float(x[i].x), s.x[i], row);
    compare(float(x[i].y), s.y[i], row);
    compare(float(x[i].z), s.z[i], row);
  }
}

// Pair and target branches on the start, move branches of the first iteration (v = 0, so
// d = a dt^2 / 2), in the shaders' float32 operations.
BranchCensus count_branches(const NativeState& s) {
  BranchCensus c;
  const uint32_t n = s.pc.n;
  for (uint32_t i = 0; i < n; ++i) {
    for (uint32_t j = 0; j < n; ++j) {
      if (j == i) continue;
      float dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i], dz = s.z[j] - s.z[i];
      float cx = dy * s.z[i] - dz * s.y[i], cy = dz * s.x[i] - dx * s.z[i], cz = dx * s.y[i] - dy * s.x[i];
      float s2 = cx * cx + cy * cy + cz * cz;
      float cosv = s.x[i] * s.x[j] + s.y[i] * s.y[j] + s.z[i] * s.z[j];
      if (s2 == 0.0f)
        ++c.zero_pairs;
      else if (!(s2 > si::MIN_S2))
        ++c.tiny_pairs;
      else if (s.round_antipode && -cosv * s.pc.antipode > std::sqrt(s2))
        ++c.rounded_pairs;
    }
    double len = glm::length(glm::dvec3(s.ax[i], s.ay[i], s.az[i]));
    if (len == 0.0) ++c.zero_totals;
    if (len >= double(s.pc.accel_cap) * (1.0 - 1e-5)) ++c.capped;
    const float h = 0.5f * s.pc.dt * s.pc.dt;
    float mx = s.ax[i] * h, my = s.ay[i] * h, mz = s.az[i] * h;
    float m = std::sqrt(mx * mx + my * my + mz * mz);
    if (m > s.pc.max_step) ++c.moves_clamped;
    if (m == 0.0f) ++c.moves_zero;
  }
  return c;
}

AgreementRow run_case(const Device& device, const NativeKernel& kernel, const std::string& name, Law law,
                      const Points& start, SimParams p) {
  p.law = law;
  p.tolerance = 0.0;  // every iteration runs
  AgreementRow row;
  row.name = name;
  row.n = uint32_t(start.size());
  row.law = uint32_t(law);
  row.iterations = kIterations;
  GpuSimulation gpu(device, p, start);
  NativeState s;
  native_init(s, kernel, to_float_xyz(gpu.positions()), p, gpu.qs(), gpu.antipode());
  row.census = count_branches(s);
  compare_state(gpu, s, false, row.native);
  {
    std::vector<float> ref = scalar_accelerations(s);
    std::vector<glm::dvec3> a = gpu.accelerations();
    for (uint32_t i = 0; i < s.pc.n; ++i)
      for (int k = 0; k < 3; ++k) compare(float(a[i][k]), ref[3 * i + k], row.scalar);
  }
  gpu.run(1);
  kernel.iterate(s);
  const float wmax = s.pc.max_step / s.pc.dt;
  for (uint32_t i = 0; i < s.pc.n; ++i)
    if (glm::length(glm::dvec3(s.vx[i], s.vy[i], s.vz[i])) >= double(wmax) * (1.0 - 1e-5))
      ++row.census.velocities_clamped;
  gpu.run(kIterations - 1);
  for (uint32_t k = 1; k < kIterations; ++k) kernel.iterate(s);
  compare_state(gpu, s, true, row.native);
  return row;
}

}  // namespace

std::vector<ScalarRow> check_raw_starts(const NativeKernel& kernel) {
  // 40 random points, 4 exact duplicates (|c|^2 = 0), pairs 1e-7..5e-7 rad apart (theta below
  // the old 1e-6 floor), 1e-13 apart near (0, 0, 1) (0 < |c|^2 <= MIN_S2) and the edge pairs.
  Points x = edge_points();
  Points extra = random_points(12, 13);
  for (int k = 0; k < 4; ++k) {
    x.push_back(as_float(extra[k]));
    x.push_back(as_float(extra[k]));
  }
  const double gaps[4] = {1e-7, 2e-7, 3e-7, 5e-7};
  for (int k = 0; k < 4; ++k) {
    glm::dvec3 p = as_float(extra[4 + k]);
    glm::dvec3 t = glm::normalize(glm::cross(p, glm::dvec3(0.36, 0.48, 0.8)));
    x.push_back(p);
    x.push_back(as_float(std::cos(gaps[k]) * p + std::sin(gaps[k]) * t));
  }
  x.push_back({double(1e-13f), 0, 1});
  std::vector<ScalarRow> rows;
  for (const LawInfo& info : kLaws)
    for (double antipode : {0.0, 1e-2}) {
      const Law law = info.law;
      if (antipode > 0 && law != Law::InverseSquare) continue;
      SimParams p;
      p.law = law;
      ScalarRow row;
      row.name = antipode > 0 ? "raw close pairs, antipode rounding 1e-2" : "raw close pairs";
      row.n = uint32_t(x.size());
      row.law = uint32_t(law);
      NativeState s;
      native_init(s, kernel, to_float_xyz(x), p, default_qs(row.n, law), antipode);
      std::vector<float> ref = scalar_accelerations(s);
      for (uint32_t i = 0; i < s.pc.n; ++i) {
        compare(s.ax[i], ref[3 * i], row.scalar);
        compare(s.ay[i], ref[3 * i + 1], row.scalar);
        compare(s.az[i], ref[3 * i + 2], row.scalar);
      }
      rows.push_back(row);
    }
  return rows;
}

std::vector<AgreementRow> check_agreement(const Device& device, const NativeKernel& kernel) {
  std::vector<AgreementRow> rows;
  const Points random = random_points(1024, 1), edge = edge_points();
  SimParams defaults;
  for (const LawInfo& l : kLaws) rows.push_back(run_case(device, kernel, "random", l.law, random, defaults));
  SimParams round_on = defaults, round_off = defaults;
  round_on.antipode_radius = 1e-2;
  round_off.antipode_radius = 0.0;
  rows.push_back(run_case(device, kernel, "edge pairs, antipode rounding 1e-2", Law::InverseSquare, edge, round_on));
  rows.push_back(run_case(device, kernel, "edge pairs, no rounding", Law::InverseSquare, edge, round_off));
  for (const LawInfo& l : kLaws)
    if (l.law != Law::InverseSquare) rows.push_back(run_case(device, kernel, "edge pairs", l.law, edge, defaults));
  // N = 2, exactly antipodal: both sums are 0 (the safe length's m == 0), nothing moves;
  // N < 16 turns the rounding on (radius (qs dt)^2).
  const Points pair = {as_float(random[0]), -as_float(random[0])};
  rows.push_back(run_case(device, kernel, "one antipodal pair", Law::InverseSquare, pair, defaults));
  // qs = 1e6: |total| qs^2 is above the cap for every target, so the move and the velocity
  // are clamped too.
  SimParams strong = defaults;
  strong.qs = 1e6;
  for (const LawInfo& l : kLaws) rows.push_back(run_case(device, kernel, "qs = 1e6 (capped)", l.law, edge, strong));
  return rows;
}

}  // namespace sbn::bench
