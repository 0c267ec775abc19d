#include "plain_entry.h"

#include <chrono>
#include <cmath>

#include "large_figures.h"
#include "large_structure.h"
#include "metrics/energy.h"
#include "metrics/structure.h"

namespace sbn {

StoredTable plain_table(const TuneResult& r, uint32_t n, Law law) {
  StoredTable s;
  Table& t = s.table;
  t.n = n;
  t.qs = r.best.qs;
  t.law = std::string(law_name(law));
  t.xyz.reserve(3 * n);
  for (const auto& p : r.points) {
    glm::vec3 f(p);
    t.xyz.insert(t.xyz.end(), {f.x, f.y, f.z});
    s.unit.push_back(glm::dvec3(f));
  }
  auto tc = std::chrono::steady_clock::now();
  t.energy = energy(s.unit);  // exact, on the stored floats: the one O(N^2) sum at the fast sizes
  s.exact_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - tc).count();
  return s;
}

namespace {

double ms(double sec) { return std::round(sec * 1000) / 1000; }

nlohmann::json descent_json(const DescentResult& d) {
  return nlohmann::json{{"iterations", d.iterations}, {"evaluations", d.evaluations},   {"stop", d.stop},
                        {"energy", d.energy_after},   {"gradient_rms", d.gradient_rms}, {"seconds", ms(d.seconds)}};
}

nlohmann::json candidates_json(const TuneResult& r) {
  nlohmann::json tried = nlohmann::json::array();
  for (const auto& c : r.tried) {
    nlohmann::json t = {{"start", c.start},
                        {"qs", c.qs},
                        {"iterations", c.iterations},
                        {"stop", c.stop},
                        {"dynamics_energy", c.dynamics_energy},
                        {"seconds", ms(c.seconds)}};
    if (c.descended) t["descent"] = descent_json(c.descent);
    if (c.fast) t["descent"]["builds"] = c.builds;
    if (c.globally_ordered) t["refused"] = "globally ordered (spectral roughness)";
    tried.push_back(t);
  }
  return tried;
}

nlohmann::json fast_stages_json(const Candidate& best, const PlainTuning& t) {
  nlohmann::json descent_stage = {{"stage", "eq4-descent"}, {"method", "lbfgs-double-fast-sum"}};
  descent_stage.update(descent_json(best.descent));
  descent_stage["builds"] = best.builds;
  descent_stage["energy_approximate"] = best.energy;
  descent_stage["energy"] = t.exact_energy;
  descent_stage["exact_check_seconds"] = ms(t.exact_seconds);
  return nlohmann::json::array({descent_stage});
}

// The stages of the set the hops began at (the paper's dynamics unless it started from a
// published set), its descent, then the hops.
nlohmann::json stages_json(const TuneResult& r, Law law) {
  const Candidate& origin = r.origin;
  nlohmann::json stages = nlohmann::json::array();
  if (origin.stop != "skipped")
    stages.push_back({{"stage", "paper-dynamics"},
                      {"law", law_name(law)},
                      {"qs", origin.qs},
                      {"iterations", origin.iterations},
                      {"stop", origin.stop},
                      {"energy", origin.dynamics_energy},
                      {"seconds", ms(origin.seconds)}});
  nlohmann::json descent_stage = {{"stage", "eq4-descent"}, {"method", "lbfgs-double"}};
  descent_stage.update(descent_json(origin.descent));
  stages.push_back(descent_stage);
  if (r.hops.steps > 0) {
    nlohmann::json hops = {{"stage", "basin-hopping"},    {"steps", r.hops.steps},
                           {"accepted", r.hops.accepted}, {"energy_before", r.hops.energy_before},
                           {"energy", r.best.energy},     {"seconds", ms(r.hops.seconds)}};
    if (r.hops.accepted > 0)
      hops["last_accepted"] = {{"start", r.best.start}, {"descent", descent_json(r.best.descent)}};
    stages.push_back(hops);
  }
  return stages;
}

}  // namespace

nlohmann::json plain_tuning_json(const TuneResult& r, const Points& unit, Law law, const PlainTuning& t) {
  // The candidates' JSON before the structure measure, and `unit` the buffer the energy read:
  // the measure's last bits follow the heap layout (from the same points, N = 32's roughness
  // was 26.507 or 26.126 with other allocations before it), so the order is the bake's as it was.
  nlohmann::json tried = candidates_json(r);
  OrderMixing order = t.fast ? order_mixing(unit) : OrderMixing{};
  const bool published = r.origin.published;
  StructureReport st = t.fast      ? measure_structure_large(unit, r.start, order)
                       : published ? measure_structure(unit)
                                   : measure_structure(unit, r.start);
  if (!t.fast) order = order_mixing(unit);
  // A published start is a spread set already: the descent keeps its neighbours, so the
  // memory is reported, not judged, and the stored order is judged instead (as above 4096).
  if (published && !t.fast) {
    st.memory = neighbour_memory(unit, r.start);
    if (order.z > kMaxOrderZ) {
      st.structured = true;
      st.verdict = "structured: the stored order follows position";
    } else if (!st.structured) {
      st.verdict = st.roughness_judged ? "structure-free (roughness and stored order judged)"
                                       : "structure-free (stored order judged; roughness not judged below 512)";
    }
  }
  const Candidate& best = r.best;
  nlohmann::json tuning = {{"settings", t.settings},
                           {"start", t.fast ? best.start : r.origin.start},
                           {"stages", t.fast ? fast_stages_json(best, t) : stages_json(r, law)},
                           {"iterations", t.fast ? best.iterations : r.origin.iterations},
                           {"structure",
                            {{"spectral_roughness", st.roughness},
                             {"roughness_judged", st.roughness_judged},
                             {"neighbour_memory", st.memory},
                             {"memory_judged", !t.fast && !published},
                             {"antipodal_fraction", st.antipodal},
                             {"structured", st.structured},
                             {"verdict", st.verdict}}},
                           {"seconds", ms(r.seconds)},
                           {"fibonacci_energy", t.fibonacci_energy},
                           {"candidates", tried}};
  if (t.fast) {
    tuning["fibonacci_energy_sum"] = "approximate";
    tuning["parent"] = {{"n", t.parent_n}, {"energy", t.parent_energy}};
  }
  tuning.update(large_set_figures(unit, order));
  return tuning;
}

}  // namespace sbn
