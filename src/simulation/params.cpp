#include "simulation/params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sbn {

std::string_view law_name(Law law) { return kLaws.at(uint32_t(law)).name; }

Law parse_law(std::string_view text) {
  for (const LawInfo& l : kLaws)
    if (text == l.name) return l.law;
  throw std::invalid_argument("unknown law '" + std::string(text) + "' (expected " + law_help() + ")");
}

std::string law_help() {
  std::string out;
  for (const LawInfo& l : kLaws) {
    out += (out.empty() ? "" : ", ") + std::string(l.name);
    if (!l.note.empty()) out += " (" + std::string(l.note) + ")";
  }
  return out;
}

std::string law_choices() {
  std::string out;
  for (const LawInfo& l : kLaws) out += (out.empty() ? "" : "|") + std::string(l.name);
  return out;
}

double default_qs(uint32_t n, Law law) {
  // Empirical (docs/simulation.md): the stiffness of the inverse-square law grows like
  // qs^2 N^(3/2), so a fixed dt needs qs to fall with N; 10 at N = 1024 converges, 20
  // oscillates at the clamp D. The cosine laws are far softer and take the same value.
  // Below kTinyN the formula gives 140..490, which drives the antipodal pairs of the tiny
  // optima into a limit cycle at the step clamp D (docs/numerics.md); a fixed charge of
  // kTinyQs converges there. N >= kTinyN is unchanged (the baked tables depend on it).
  (void)law;
  if (n < kTinyN) return kTinyQs;
  return large_n_qs(n);
}

double large_n_qs(uint32_t n) { return 10.0 * std::pow(1024.0 / double(n), 0.625); }

double run_qs(const SimParams& p, uint32_t n) { return p.qs > 0 ? p.qs : default_qs(n, p.law); }

double rounded_antipode_radius(double qs, double dt) {
  return std::clamp((qs * dt) * (qs * dt), kMinAntipodeRadius, kMaxAntipodeRadius);
}

double antipode_radius(const SimParams& p, uint32_t n, double qs) {
  if (p.antipode_radius >= 0.0) return p.antipode_radius;
  if (n >= kTinyN || p.law != Law::InverseSquare) return 0.0;
  return rounded_antipode_radius(qs, p.dt);
}

void validate(const SimParams& p, uint32_t n) {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  auto g = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  if (n < 2) bad("N must be at least 2");
  if (!(p.qs >= 0.0) || !(p.qs <= kMaxQs)) bad("qs must be a number in [0, " + g(kMaxQs) + "]");
  if (!(p.dt >= kMinDt) || !(p.dt <= kMaxDt)) bad("dt must be a number in [" + g(kMinDt) + ", " + g(kMaxDt) + "]");
  if (!(p.max_step > 0.0) || p.max_step > kMaxStep) bad("D (max step) must be in (0, " + g(kMaxStep) + "] rad");
  if (!(p.damping >= 0.0) || p.damping > 1.0) bad("S (damping) must be in [0, 1]");
  if (!(p.tolerance >= 0.0) || !std::isfinite(p.tolerance)) bad("tolerance must be >= 0");
  if (std::isnan(p.antipode_radius) || p.antipode_radius > 1.0) bad("antipode radius must be <= 1");
}

double acceleration_cap(const SimParams& p) { return kAccelCapSteps * p.max_step / (p.dt * p.dt); }

std::string_view stop_reason_name(StopReason r) { return r == StopReason::Converged ? "converged" : "iteration-limit"; }

}  // namespace sbn
