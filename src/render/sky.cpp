#include "render/sky.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <stdexcept>

namespace sbn::render {

namespace {

double smoothstep(double e0, double e1, double x) {
  double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}
}  // namespace

glm::dvec3 equirect_direction(double u, double v) {
  double theta = std::numbers::pi * v, phi = 2.0 * std::numbers::pi * u;
  return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

void equirect_uv(const glm::dvec3& d, double* u, double* v) {
  double phi = std::atan2(d.x, -d.z);
  if (phi < 0.0) phi += 2.0 * std::numbers::pi;
  *u = phi / (2.0 * std::numbers::pi);
  *v = std::acos(std::clamp(d.y, -1.0, 1.0)) / std::numbers::pi;
}

glm::dvec3 sun_direction(const SkyParams& p) {
  double e = p.sun_elevation_deg * std::numbers::pi / 180.0, a = p.sun_azimuth_deg * std::numbers::pi / 180.0;
  return {std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a)};
}

Image procedural_sky(const SkyParams& p) {
  if (p.width < 4 || p.height < 2 || p.width > 16384 || p.height > 8192)
    throw std::invalid_argument("sky size must be 4x2 .. 16384x8192");
  if (!(p.sun_radius_deg > 0.0 && p.sun_radius_deg < 45.0))
    throw std::invalid_argument("sun radius must be in (0, 45) degrees");
  if (!(p.sun_elevation_deg >= -90.0 && p.sun_elevation_deg <= 90.0))
    throw std::invalid_argument("sun elevation must be in [-90, 90] degrees");
  if (p.sun_irradiance < 0.0 || p.sky_brightness < 0.0 || p.ground_brightness < 0.0)
    throw std::invalid_argument("brightness values must be >= 0");
  const glm::dvec3 sun = sun_direction(p), sun_colour(1.0, 0.93, 0.82);
  const glm::dvec3 zenith(0.20, 0.40, 0.85), horizon(0.85, 0.90, 1.0), ground(0.36, 0.32, 0.28);
  const double radius = p.sun_radius_deg * std::numbers::pi / 180.0;
  Image sky(p.width, p.height, 3);
  Image disc(p.width, p.height, 3);
  double disc_irradiance = 0.0;
  for (unsigned y = 0; y < p.height; ++y)
    for (unsigned x = 0; x < p.width; ++x) {
      double u = (x + 0.5) / p.width, v = (y + 0.5) / p.height;
      glm::dvec3 d = equirect_direction(u, v);
      double gamma = std::acos(std::clamp(glm::dot(d, sun), -1.0, 1.0));
      double t = std::sqrt(std::max(d.y, 0.0));
      glm::dvec3 up = p.sky_brightness * (horizon * (1.0 - t) + zenith * t + 2.5 * std::exp(-gamma / 0.2) * sun_colour);
      glm::dvec3 down = p.ground_brightness * ground;
      glm::dvec3 c = glm::mix(down, up, smoothstep(-0.03, 0.0, d.y));
      double limb = 1.0 - smoothstep(0.75 * radius, radius, gamma);
      double solid_angle =
          (2.0 * std::numbers::pi / p.width) * (std::numbers::pi / p.height) * std::sin(std::numbers::pi * v);
      disc_irradiance += limb * std::max(0.0, glm::dot(d, sun)) * solid_angle;
      for (int k = 0; k < 3; ++k) {
        sky.at(x, y, unsigned(k)) = float(c[k]);
        disc.at(x, y, unsigned(k)) = float(limb * sun_colour[k]);
      }
    }
  // Scale the disc so its texels deliver sun_irradiance (luminance-weighted colour ~ 0.94).
  if (p.sun_irradiance > 0.0 && !(disc_irradiance > 0.0))
    throw std::invalid_argument("the sun disc covers no texel centre at this size; make the map larger");
  double scale = disc_irradiance > 0.0 ? p.sun_irradiance / disc_irradiance : 0.0;
  for (size_t i = 0; i < sky.data.size(); ++i) sky.data[i] += float(scale * disc.data[i]);
  return sky;
}

}  // namespace sbn::render
