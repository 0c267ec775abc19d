#version 450
// QMC environment lighting, one invocation per pixel (docs/rendering.md):
//   L = albedo / pi * (4 pi / N) * sum_k Lenv(w_k) V(p, w_k) max(0, n . w_k)
// over the N directions of one baked table, or (WEIGHTED, the reference) the weighted sum
//   L = albedo / pi * sum_k W_k V(p, w_k) max(0, n . w_k),  W_k = radiance x solid angle
// of a quadrature of the environment map (src/render/reference.h). "render_table.h" is a small per-variant
// wrapper that #includes the generated table header (sbn_0064.h, fibonacci_0032.h, ...)
// and names its macros RT_N, RT_POINT(i), RT_IN_BUFFER, RT_BUFFER_DECL.
#extension GL_GOOGLE_include_directive : require

#include "render_table.h"
// The push block (pc), the ids, bindings and flag bits; renderer.cpp includes it too.
#include "render_interface.h"

layout(local_size_x = TILE * TILE) in;  // a TILE x TILE pixel tile per workgroup

// Specialization constants, chosen from the scene (src/render/features.h).
// Visibility rays from a surface seen from its back are always traced; from the front they
// can be left out only when the scene is convex (nothing lies in front of any triangle).
layout(constant_id = SPEC_FRONT_OCCLUSION) const bool FRONT_OCCLUSION = true;  // trace visibility rays from front faces
layout(constant_id = SPEC_TEXTURES) const bool TEXTURES = true;   // fetch base colour textures
layout(constant_id = SPEC_ROTATE) const bool ROTATE = false;    // seeded random rotation of the set (per pixel or global)
layout(constant_id = SPEC_STACK_SIZE) const uint STACK_SIZE = 64;   // BVH traversal stack (BVH depth + 1)
layout(constant_id = SPEC_WEIGHTED) const bool WEIGHTED = false;  // directions and weights from the quadrature, not the table
// The first SAMPLE_COUNT points of the table, 0: all RT_N (a progressive table's prefixes).
layout(constant_id = SPEC_SAMPLE_COUNT) const uint SAMPLE_COUNT = 0u;

layout(std430, binding = BINDING_PIXELS) buffer Pixels { vec4 pixels[]; };        // rgb accumulates; a = 1 on a hit
// The scene's records: render_interface.h.
layout(std430, binding = BINDING_NODES) readonly buffer Nodes { BvhNodeRecord nodes[]; };
layout(std430, binding = BINDING_TRIS) readonly buffer Tris { TriangleRecord tris[]; };
layout(std430, binding = BINDING_ATTRS) readonly buffer Attrs { TriangleAttributes attrs[]; };
layout(std430, binding = BINDING_MATERIALS) readonly buffer Materials { MaterialRecord materials[]; };
layout(std430, binding = BINDING_TEXELS) readonly buffer Texels { uint texels[]; };        // RGBA8, sRGB
layout(std430, binding = BINDING_ENV) readonly buffer Env { vec4 env_texels[]; };       // linear RGB, top row first
#if RT_IN_BUFFER
layout(std430, binding = BINDING_TABLE) RT_BUFFER_DECL;  // the .bin payload of the table
#endif
// Per pixel, accumulated over the dispatches like the pixels: (visibility rays, texture
// fetches, the most loop iterations one dispatch ran, 0). The host sums the first two in 64
// bits (one pixel's count is at most N) and checks the third: lavapipe ends every loop of an
// invocation once all its loops together have run 65535 iterations, silently.
layout(std430, binding = BINDING_COUNTS) buffer Counts { uvec4 counts[]; };
layout(std430, binding = BINDING_QUADRATURE) readonly buffer Quadrature { vec4 quad[]; };  // WEIGHTED: (w_k, 0), (W_k rgb, 0)

#include "render_common.glsl"

const uint kNone = 0xffffffffu;

vec3 env(vec3 d) { return env_lookup(d, pc.env_width, pc.env_height) * pc.env_intensity; }

// Slab test; returns the entry distance or -1 when the box is missed within [0, t_max].
float box_entry(uint node, vec3 o, vec3 inv, float t_max) {
  vec3 a = (nodes[node].lo - o) * inv, b = (nodes[node].hi - o) * inv;
  vec3 lo = min(a, b), hi = max(a, b);
  float enter = max(max(lo.x, lo.y), max(lo.z, 0.0));
  float leave = min(min(hi.x, hi.y), min(hi.z, t_max));
  return enter <= leave ? enter : -1.0;
}

// Moller-Trumbore, both faces. Returns t in (t_min, t_max) or -1; barycentrics in bc.
float triangle_hit(uint tri, vec3 o, vec3 d, float t_min, float t_max, out vec2 bc) {
  vec3 p0 = tris[tri].v0, e1 = tris[tri].e1, e2 = tris[tri].e2;
  vec3 pv = cross(d, e2);
  float det = dot(e1, pv);
  bc = vec2(0.0);
  if (det == 0.0) return -1.0;
  float inv = 1.0 / det;
  vec3 tv = o - p0;
  float b1 = dot(tv, pv) * inv;
  if (b1 < 0.0 || b1 > 1.0) return -1.0;
  vec3 qv = cross(tv, e1);
  float b2 = dot(d, qv) * inv;
  if (b2 < 0.0 || b1 + b2 > 1.0) return -1.0;
  float t = dot(e2, qv) * inv;
  bc = vec2(b1, b2);
  return (t > t_min && t < t_max) ? t : -1.0;
}

vec3 safe_inverse(vec3 d) {
  return 1.0 / mix(d, vec3(1e-30), equal(d, vec3(0.0)));
}

// Closest hit along o + t d, t in (0, t_max): returns the triangle or kNone.
uint closest_hit(vec3 o, vec3 d, float t_max, out float t_hit, out vec2 bc_hit, inout uint iterations) {
  vec3 inv = safe_inverse(d);
  uint stack[STACK_SIZE];
  uint sp = 0u;
  uint found = kNone;
  t_hit = t_max;
  bc_hit = vec2(0.0);
  uint node = 0u;
  if (box_entry(0u, o, inv, t_hit) < 0.0) return kNone;
  while (true) {
    ++iterations;
    uint index = nodes[node].index, count = nodes[node].count;
    bool descend = false;
    if (count > 0u) {
      for (uint k = 0u; k < count; ++k) {
        ++iterations;
        vec2 bc;
        float t = triangle_hit(index + k, o, d, 0.0, t_hit, bc);
        if (t > 0.0) {
          t_hit = t;
          bc_hit = bc;
          found = index + k;
        }
      }
    } else {
      float tl = box_entry(node + 1u, o, inv, t_hit), tr = box_entry(index, o, inv, t_hit);
      if (tl >= 0.0 && tr >= 0.0) {
        bool left_first = tl <= tr;
        if (sp < STACK_SIZE) stack[sp++] = left_first ? index : node + 1u;
        node = left_first ? node + 1u : index;
        descend = true;
      } else if (tl >= 0.0 || tr >= 0.0) {
        node = tl >= 0.0 ? node + 1u : index;
        descend = true;
      }
    }
    if (descend) continue;
    // Pop the next subtree that can still hold a closer hit.
    bool next = false;
    while (sp > 0u && !next) {
      ++iterations;
      node = stack[--sp];
      next = box_entry(node, o, inv, t_hit) >= 0.0;
    }
    if (!next) break;
  }
  return found;
}

// Any hit along o + t d, t > 0: the visibility test.
bool occluded(vec3 o, vec3 d, inout uint iterations) {
  vec3 inv = safe_inverse(d);
  const float far = 3.0e38;
  uint stack[STACK_SIZE];
  uint sp = 0u;
  uint node = 0u;
  if (box_entry(0u, o, inv, far) < 0.0) return false;
  while (true) {
    ++iterations;
    uint index = nodes[node].index, count = nodes[node].count;
    if (count > 0u) {
      for (uint k = 0u; k < count; ++k) {
        ++iterations;
        vec2 bc;
        if (triangle_hit(index + k, o, d, 0.0, far, bc) > 0.0) return true;
      }
    } else {
      bool l = box_entry(node + 1u, o, inv, far) >= 0.0, r = box_entry(index, o, inv, far) >= 0.0;
      if (l && r) {
        if (sp < STACK_SIZE) stack[sp++] = index;
        node = node + 1u;
        continue;
      }
      if (l || r) {
        node = l ? node + 1u : index;
        continue;
      }
    }
    if (sp == 0u) break;
    node = stack[--sp];
  }
  return false;
}

// Bilinear base colour texel (linear RGB), sRGB decoded before filtering.
vec3 texture_colour(uvec4 tex, vec2 uv) {
  uint w = tex.y, h = tex.z;
  vec2 p = uv * vec2(w, h) - 0.5;
  vec2 f = p - floor(p);
  ivec2 i0 = ivec2(floor(p));
  vec3 c = vec3(0.0);
  for (int k = 0; k < 4; ++k) {
    ivec2 q = i0 + ivec2(k & 1, k >> 1);
    int x = (tex.w & TEXTURE_CLAMP_S) != 0u ? clamp(q.x, 0, int(w) - 1) : q.x - int(w) * int(floor(float(q.x) / float(w)));
    int y = (tex.w & TEXTURE_CLAMP_T) != 0u ? clamp(q.y, 0, int(h) - 1) : q.y - int(h) * int(floor(float(q.y) / float(h)));
    x = clamp(x, 0, int(w) - 1);
    y = clamp(y, 0, int(h) - 1);
    vec3 t = srgb_to_linear(unpackUnorm4x8(texels[tex.x + uint(y) * w + uint(x)]).rgb);
    float wx = (k & 1) != 0 ? f.x : 1.0 - f.x, wy = (k >> 1) != 0 ? f.y : 1.0 - f.y;
    c += wx * wy * t;
  }
  return c;
}

void main() {
  const uint W = pc.width, H = pc.height;
  const uint tiles_x = (W + (TILE - 1u)) / TILE;
  const uint l = gl_LocalInvocationID.x;
  const uvec2 pix = uvec2(gl_WorkGroupID.x % tiles_x, gl_WorkGroupID.x / tiles_x) * TILE + uvec2(l % TILE, l / TILE);
  if (pix.x >= W || pix.y >= H) return;
  const uint pixel = pix.y * W + pix.x;
  const bool first = (pc.flags & FLAG_FIRST_DISPATCH) != 0u;

  vec2 ndc = (vec2(pix) + 0.5) / vec2(W, H) * 2.0 - 1.0;
  vec3 dir = normalize(pc.forward + ndc.x * pc.right.xyz - ndc.y * pc.up.xyz);
  vec3 eye = pc.eye;
  float t;
  vec2 bc;
  uint iterations = 0u;
  uint tri = closest_hit(eye, dir, 3.0e38, t, bc, iterations);

  vec3 L = vec3(0.0);
  float alpha = 0.0;
  uint visibility_rays = 0u, fetches = 0u;
  if (tri == kNone) {
    if (first) L = env(dir);  // the background, added once
  } else {
    alpha = 1.0;
    vec3 v0 = tris[tri].v0, e1 = tris[tri].e1, e2 = tris[tri].e2;
    vec3 p = v0 + bc.x * e1 + bc.y * e2;
    vec3 ng = normalize(cross(e1, e2));
    TriangleAttributes a = attrs[tri];
    float b0 = 1.0 - bc.x - bc.y;
    vec3 n = normalize(b0 * a.n0 + bc.x * a.n1 + bc.y * a.n2);
    const bool back = dot(ng, dir) > 0.0;
    if (back) {  // the back side: both normals face the viewer
      ng = -ng;
      n = -n;
    }
    const bool trace = FRONT_OCCLUSION || back;
    uint material = tris[tri].material;
    vec3 albedo = materials[material].base_color.rgb;
    if (TEXTURES) {
      uvec4 tex = materials[material].tex;
      if ((tex.w & TEXTURE_PRESENT) != 0u) {
        vec2 uv = b0 * vec2(a.u0, a.v0) + bc.x * vec2(a.u1, a.v1) + bc.y * vec2(a.u2, a.v2);
        albedo *= texture_colour(tex, uv);
        fetches = 1u;
      }
    }
    vec3 origin = p + ng * pc.ray_offset;
    mat3 R = mat3(1.0);
    if (ROTATE) R = random_rotation((pc.flags & FLAG_GLOBAL_ROTATION) != 0u ? 0xffffffffu : pixel, pc.seed);
    vec3 sum = vec3(0.0);
    for (uint k = pc.sample_begin; k < pc.sample_end; ++k) {
      ++iterations;
      vec3 w = WEIGHTED ? quad[2u * k].xyz : RT_POINT(k);
      if (ROTATE) w = R * w;
      float c = dot(n, w);
      // Directions below the geometric surface are blocked by the surface itself.
      if (c <= 0.0 || dot(ng, w) <= 0.0) continue;
      if (trace) {
        ++visibility_rays;
        if (occluded(origin, w, iterations)) continue;
      }
      sum += (WEIGHTED ? quad[2u * k + 1u].rgb * pc.env_intensity : env(w)) * c;
    }
    // albedo / pi * (4 pi / N) = albedo * 4 / N; the quadrature's weights hold the solid angle.
    L = WEIGHTED ? albedo * (1.0 / kPi) * sum : albedo * (4.0 / float(SAMPLE_COUNT > 0u ? SAMPLE_COUNT : uint(RT_N))) * sum;
  }
  vec4 previous = first ? vec4(0.0) : pixels[pixel];
  pixels[pixel] = vec4(previous.rgb + L, alpha);
  uvec4 c = first ? uvec4(0u) : counts[pixel];
  counts[pixel] = uvec4(c.xy + uvec2(visibility_rays, fetches), max(c.z, iterations), 0u);
}
