#include "native_kernel.h"

#include <algorithm>

namespace sbn::bench {

void native_init(NativeState& s, const NativeKernel& k, const std::vector<float>& xyz, uint32_t law, float dt,
                 float max_step, float damping, float qs2, float cap, float antipode) {
  const uint32_t n = uint32_t(xyz.size() / 3);
  s.n = n;
  s.law = law;
  s.dt = dt;
  s.max_step = max_step;
  s.damping = damping;
  s.qs2 = qs2;
  s.cap = cap;
  s.antipode = law == uint32_t(Law::InverseSquare) ? antipode : 0.0f;  // ROUND_ANTIPODE
  for (auto* v : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.ax, &s.ay, &s.az, &s.nx, &s.ny, &s.nz}) v->assign(n, 0.0f);
  for (uint32_t i = 0; i < n; ++i) {
    s.x[i] = xyz[3 * i];
    s.y[i] = xyz[3 * i + 1];
    s.z[i] = xyz[3 * i + 2];
  }
  k.accelerate(s, s.ax.data(), s.ay.data(), s.az.data());
}

void native_init(NativeState& s, const NativeKernel& k, const std::vector<float>& xyz, const SimParams& p, double qs,
                 double antipode) {
  native_init(s, k, xyz, uint32_t(p.law), float(p.dt), float(p.max_step), float(p.damping), float(qs * qs),
              float(std::min(acceleration_cap(p), 1e30)), float(antipode));
}

}  // namespace sbn::bench
