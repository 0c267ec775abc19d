#include "simulation/params.h"

#include <cmath>
#include <stdexcept>

namespace sbn {

std::string_view law_name(Law law) {
  switch (law) {
    case Law::InverseSquare: return "inverse-square";
    case Law::Cosine: return "cosine";
    case Law::CosineAll: return "cosine-all";
  }
  return "?";
}

Law parse_law(std::string_view text) {
  for (Law l : {Law::InverseSquare, Law::Cosine, Law::CosineAll})
    if (text == law_name(l)) return l;
  throw std::invalid_argument("unknown law '" + std::string(text) +
                              "' (expected inverse-square, cosine or cosine-all)");
}

double default_qs(uint32_t n, Law law) {
  // Empirical (docs/simulation.md): the stiffness of the inverse-square law grows like
  // qs^2 N^(3/2), so a fixed dt needs qs to fall with N; 10 at N = 1024 converges, 20
  // oscillates at the clamp D. The cosine laws are far softer and take the same value.
  (void)law;
  return 10.0 * std::pow(1024.0 / double(n), 0.625);
}

void validate(const SimParams& p, uint32_t n) {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  if (n < 2) bad("N must be at least 2");
  if (!(p.qs >= 0.0) || !std::isfinite(p.qs)) bad("qs must be a finite number >= 0");
  if (!(p.dt > 0.0) || !std::isfinite(p.dt)) bad("dt must be a finite number > 0");
  if (!(p.max_step > 0.0) || p.max_step > 0.25) bad("D (max step) must be in (0, 0.25] rad");
  if (!(p.damping >= 0.0) || p.damping > 1.0) bad("S (damping) must be in [0, 1]");
  if (!(p.tolerance >= 0.0) || !std::isfinite(p.tolerance)) bad("tolerance must be >= 0");
}

std::string_view stop_reason_name(StopReason r) {
  return r == StopReason::Converged ? "converged" : "iteration-limit";
}

}  // namespace sbn
