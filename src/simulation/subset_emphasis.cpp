#include "simulation/subset_emphasis.h"

#include <algorithm>
#include <cmath>

#include "metrics/prefix_energy.h"
#include "util/conjectured_optimum.h"

namespace sbn {

double EmphasisTargets::standalone_ratio(uint32_t k) const {
  auto it = standalone.find(k);
  return it == standalone.end() ? kStandaloneRatio : it->second;
}

SubsetEmphasis::SubsetEmphasis(uint32_t n, const PrefixWeights& base, const EmphasisTargets& targets, double power)
    : n_(n), base_(base), targets_(targets), power_(power), prefix_factor_(n, 1.0), power_factor_(n, 1.0) {
  for (const auto& level : subset_weights(n, base).block) block_factor_.emplace_back(level.size(), 1.0);
}

namespace {

double scaled(double factor, double ratio, double target, double power) {
  return std::clamp(factor * std::pow(ratio / target, power), SubsetEmphasis::kMinFactor, SubsetEmphasis::kMaxFactor);
}

}  // namespace

void SubsetEmphasis::update(const Points& points) {
  std::vector<double> e = prefix_energies(points);
  for (uint32_t k = 1; k <= n_; ++k) {
    const double r = e[k - 1] / conjectured_optimum(k);
    prefix_factor_[k - 1] = scaled(prefix_factor_[k - 1], r, targets_.prefix, power_);
    if ((k & (k - 1)) == 0 && k < n_)
      power_factor_[k - 1] = scaled(power_factor_[k - 1], r, targets_.power * targets_.standalone_ratio(k),
                                    power_ * targets_.limit_power_scale);
  }
  full_factor_ = scaled(full_factor_, e[n_ - 1] / conjectured_optimum(n_),
                        targets_.full * targets_.standalone_ratio(n_), power_ * targets_.limit_power_scale);
  for (size_t m = 0; m < block_factor_.size(); ++m) {
    if (block_factor_[m].empty()) continue;
    std::vector<double> b = block_energies(points, uint32_t(1) << m);
    for (size_t t = 0; t < block_factor_[m].size() && t < b.size(); ++t)
      block_factor_[m][t] =
          scaled(block_factor_[m][t], b[t] / conjectured_optimum(size_t(1) << m), targets_.block, power_);
  }
}

double SubsetEmphasis::full_to_standalone(const Points& points) const {
  return prefix_energies(points).back() / conjectured_optimum(n_) / targets_.standalone_ratio(n_);
}

SubsetWeights SubsetEmphasis::weights() const {
  // prefix_weights' parts, apart: every prefix, the powers' extra, the full set's extra.
  PrefixWeights every = base_;
  every.power_of_two = 0, every.full_set = 0;
  const std::vector<double> plain = prefix_weights(n_, every);
  const std::vector<double> all = prefix_weights(n_, base_);
  PrefixWeights no_full = base_;
  no_full.full_set = 0;
  const std::vector<double> with_powers = prefix_weights(n_, no_full);
  SubsetWeights w = subset_weights(n_, base_);
  for (uint32_t k = 1; k <= n_; ++k) {
    const double power_extra = with_powers[k - 1] - plain[k - 1];
    const double full_extra = all[k - 1] - with_powers[k - 1];
    w.prefix[k - 1] =
        plain[k - 1] * prefix_factor_[k - 1] + power_extra * power_factor_[k - 1] + full_extra * full_factor_;
  }
  for (size_t m = 0; m < w.block.size() && m < block_factor_.size(); ++m)
    for (size_t t = 0; t < w.block[m].size(); ++t) w.block[m][t] *= block_factor_[m][t];
  return w;
}

}  // namespace sbn
