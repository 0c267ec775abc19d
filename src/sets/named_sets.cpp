#include "sets/named_sets.h"

#include <stdexcept>

#include "sets/basic_sets.h"
#include "sets/healpix.h"
#include "sets/low_discrepancy.h"

namespace sbn {

std::vector<std::string> named_set_methods() { return {"fibonacci", "random", "hammersley", "sobol", "lp", "healpix"}; }

Points generate_named_set(const std::string& method, uint32_t n, uint64_t seed) {
  if (n == 0) throw std::invalid_argument("point set '" + method + "' needs N >= 1");
  if (method == "fibonacci") return fibonacci_points(n);
  if (method == "random") return random_points(n, seed);
  if (method == "hammersley") return hammersley_points(n);
  if (method == "sobol") return sobol_points(n);
  if (method == "lp") return lp_points(n);
  if (method == "healpix") return healpix_points(n);
  std::string known;
  for (const auto& m : named_set_methods()) known += (known.empty() ? "" : ", ") + m;
  throw std::invalid_argument("unknown point set '" + method + "' (known: " + known + ")");
}

}  // namespace sbn
