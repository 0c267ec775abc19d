#pragma once
// Equirectangular environment maps: the direction convention (shared with the shader)
// and the procedural sky with a sun that sbn-sky writes.
#include <glm/vec3.hpp>

#include "render/image.h"

namespace sbn::render {

// Convention (y up, as in glTF): u in [0, 1) across, v in [0, 1] down from the zenith;
// theta = pi v, phi = 2 pi u, direction = (sin theta sin phi, cos theta, -sin theta cos phi).
// So u = 0 looks along -z, u = 0.25 along +x; the top row is the zenith.
glm::dvec3 equirect_direction(double u, double v);
void equirect_uv(const glm::dvec3& direction, double* u, double* v);

struct SkyParams {
  unsigned width = 256, height = 128;
  double sun_elevation_deg = 30.0;  // above the horizon
  double sun_azimuth_deg = 70.0;    // phi of the convention above, in degrees
  double sun_radius_deg = 12.0;     // angular radius of the disc (the real sun: 0.27)
  double sun_irradiance = 6.0;      // of the disc, on a surface facing it (as the map's texels sum it)
  double sky_brightness = 1.0;      // scales the blue gradient and the aureole
  double ground_brightness = 0.35;  // radiance of the lower hemisphere (brown-grey)
};

// Sky gradient (horizon white-blue to zenith blue), a soft aureole around the sun, a
// uniform ground below the horizon, and the sun disc: flat radiance with a soft limb,
// scaled so that the disc texels deliver exactly sun_irradiance. Deterministic.
Image procedural_sky(const SkyParams& params);
glm::dvec3 sun_direction(const SkyParams& params);

}  // namespace sbn::render
