// Helpers of render.comp: the environment lookup (the equirectangular convention of
// src/render/sky.h), sRGB decoding, and the seeded per-pixel random rotation.
#ifndef SBN_RENDER_COMMON_GLSL
#define SBN_RENDER_COMMON_GLSL

const float kPi = 3.14159265358979;

// Bilinear lookup in the equirectangular map env_texels (declared by the including shader):
// u = atan2(x, -z) / 2 pi in [0, 1), v = acos(y) / pi; wraps in u, clamps in v.
vec3 env_lookup(vec3 d, uint w, uint h) {
  float u = atan(d.x, -d.z) * (0.5 / kPi);
  u = u < 0.0 ? u + 1.0 : u;
  float v = acos(clamp(d.y, -1.0, 1.0)) * (1.0 / kPi);
  vec2 p = vec2(u * float(w), v * float(h)) - 0.5;
  vec2 f = p - floor(p);
  int x0 = int(floor(p.x)), y0 = int(floor(p.y));
  int iw = int(w), ih = int(h);
  int xa = x0 < 0 ? x0 + iw : (x0 >= iw ? x0 - iw : x0);
  int xb = xa + 1 >= iw ? 0 : xa + 1;
  int ya = clamp(y0, 0, ih - 1), yb = clamp(y0 + 1, 0, ih - 1);
  vec3 c00 = env_texels[uint(ya * iw + xa)].rgb, c10 = env_texels[uint(ya * iw + xb)].rgb;
  vec3 c01 = env_texels[uint(yb * iw + xa)].rgb, c11 = env_texels[uint(yb * iw + xb)].rgb;
  return mix(mix(c00, c10, f.x), mix(c01, c11, f.x), f.y);
}

vec3 srgb_to_linear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

// PCG hash (Jarzynski & Olano 2020).
uint pcg_hash(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

// A uniformly random rotation (Shoemake's quaternion from three uniforms), the same for
// the same (pixel, seed) on every run.
mat3 random_rotation(uint pixel, uint seed) {
  uint h1 = pcg_hash(pixel ^ pcg_hash(seed + 0x9e3779b9u));
  uint h2 = pcg_hash(h1), h3 = pcg_hash(h2);
  float u1 = float(h1 >> 8) * (1.0 / 16777216.0);
  float u2 = float(h2 >> 8) * (1.0 / 16777216.0);
  float u3 = float(h3 >> 8) * (1.0 / 16777216.0);
  float a = sqrt(1.0 - u1), b = sqrt(u1);
  vec4 q = vec4(a * sin(2.0 * kPi * u2), a * cos(2.0 * kPi * u2), b * sin(2.0 * kPi * u3), b * cos(2.0 * kPi * u3));
  float x = q.x, y = q.y, z = q.z, s = q.w;
  return mat3(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + s * z), 2.0 * (x * z - s * y),
              2.0 * (x * y - s * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + s * x),
              2.0 * (x * z + s * y), 2.0 * (y * z - s * x), 1.0 - 2.0 * (x * x + y * y));
}

#endif
