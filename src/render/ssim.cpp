#include "render/ssim.h"

#include <cmath>
#include <stdexcept>

namespace sbn::render {

namespace {

constexpr int kWindow = 11;
constexpr double kSigma = 1.5;

// 'valid' separable filtering with the normalised Gaussian: out is (w-10) x (h-10).
std::vector<double> filter_valid(const std::vector<double>& in, uint32_t w, uint32_t h) {
  double g[kWindow], sum = 0.0;
  for (int i = 0; i < kWindow; ++i) {
    double x = i - kWindow / 2;
    g[i] = std::exp(-x * x / (2.0 * kSigma * kSigma));
    sum += g[i];
  }
  for (double& v : g) v /= sum;
  const uint32_t ow = w - kWindow + 1, oh = h - kWindow + 1;
  std::vector<double> rows(size_t(ow) * h), out(size_t(ow) * oh);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < ow; ++x) {
      double s = 0.0;
      for (int k = 0; k < kWindow; ++k) s += g[k] * in[size_t(y) * w + x + uint32_t(k)];
      rows[size_t(y) * ow + x] = s;
    }
  for (uint32_t y = 0; y < oh; ++y)
    for (uint32_t x = 0; x < ow; ++x) {
      double s = 0.0;
      for (int k = 0; k < kWindow; ++k) s += g[k] * rows[size_t(y + uint32_t(k)) * ow + x];
      out[size_t(y) * ow + x] = s;
    }
  return out;
}

}  // namespace

double ssim(const std::vector<float>& a, const std::vector<float>& b, uint32_t width, uint32_t height,
            double dynamic_range) {
  const size_t n = size_t(width) * height;
  if (a.size() != n || b.size() != n) throw std::invalid_argument("ssim: images differ in size");
  if (width < uint32_t(kWindow) || height < uint32_t(kWindow))
    throw std::invalid_argument("ssim: images must be at least 11 x 11 pixels");
  std::vector<double> x(n), y(n), xx(n), yy(n), xy(n);
  for (size_t i = 0; i < n; ++i) {
    x[i] = a[i];
    y[i] = b[i];
    xx[i] = x[i] * x[i];
    yy[i] = y[i] * y[i];
    xy[i] = x[i] * y[i];
  }
  auto mx = filter_valid(x, width, height), my = filter_valid(y, width, height);
  auto sxx = filter_valid(xx, width, height), syy = filter_valid(yy, width, height),
       sxy = filter_valid(xy, width, height);
  const double c1 = (0.01 * dynamic_range) * (0.01 * dynamic_range),
               c2 = (0.03 * dynamic_range) * (0.03 * dynamic_range);
  double total = 0.0;
  for (size_t i = 0; i < mx.size(); ++i) {
    double vx = sxx[i] - mx[i] * mx[i], vy = syy[i] - my[i] * my[i], cxy = sxy[i] - mx[i] * my[i];
    total += ((2.0 * mx[i] * my[i] + c1) * (2.0 * cxy + c2)) / ((mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2));
  }
  return total / double(mx.size());
}

double rmse(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels)
    throw std::invalid_argument("rmse: images differ in size");
  double s = 0.0;
  for (size_t i = 0; i < a.data.size(); ++i) {
    double d = double(a.data[i]) - double(b.data[i]);
    s += d * d;
  }
  return a.data.empty() ? 0.0 : std::sqrt(s / double(a.data.size()));
}

Comparison compare(const Image& a, const Image& b, float exposure) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                                " and " + std::to_string(b.width) + "x" + std::to_string(b.height));
  Comparison c;
  c.ssim = ssim(tone_mapped_luma(a, exposure), tone_mapped_luma(b, exposure), a.width, a.height);
  c.rmse = rmse(a, b);
  return c;
}

}  // namespace sbn::render
