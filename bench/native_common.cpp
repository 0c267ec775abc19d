#include "native_kernel.h"

#include "simulation/gpu_simulation.h"

namespace sbn::bench {

std::vector<float> to_float_xyz(const Points& p) {
  std::vector<float> v(3 * p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    v[3 * i] = float(p[i].x);
    v[3 * i + 1] = float(p[i].y);
    v[3 * i + 2] = float(p[i].z);
  }
  return v;
}

void native_init(NativeState& s, const NativeKernel& k, const std::vector<float>& xyz, const SimParams& p, double qs,
                 double antipode) {
  const uint32_t n = uint32_t(xyz.size() / 3);
  s.law = p.law;
  s.round_antipode = rounds_antipode(p, antipode);
  s.pc = sim_push(p, n, qs, antipode, 1, sim_interface::MODE_INITIAL);
  for (auto* v : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.ax, &s.ay, &s.az, &s.nx, &s.ny, &s.nz}) v->assign(n, 0.0f);
  for (uint32_t i = 0; i < n; ++i) {
    s.x[i] = xyz[3 * i];
    s.y[i] = xyz[3 * i + 1];
    s.z[i] = xyz[3 * i + 2];
  }
  k.accelerate(s, s.ax.data(), s.ay.data(), s.az.data());
}

}  // namespace sbn::bench
