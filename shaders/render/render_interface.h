// The contract between render.comp and src/render/renderer.cpp: the push block, the
// specialization-constant ids, the buffer bindings, the tile size and the flag bits. Valid
// C++ and GLSL (GLSL: #extension GL_GOOGLE_include_directive : require), so both read the
// same lines; renderer.cpp static_asserts the push block's size and offsets.
#ifndef SBN_RENDER_INTERFACE_H
#define SBN_RENDER_INTERFACE_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
namespace sbn::render_interface {
using uint = uint32_t;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
#define SBN_SHADER_CONST inline constexpr
#define SBN_PUSH_BLOCK(Type) struct Type
#define SBN_PUSH_INSTANCE(name)
#else
#define SBN_SHADER_CONST const
#define SBN_PUSH_BLOCK(Type) layout(push_constant) uniform Type
#define SBN_PUSH_INSTANCE(name) name
#endif

// Storage buffers of set 0 (what each holds: render.comp).
SBN_SHADER_CONST uint BINDING_PIXELS = 0u;
SBN_SHADER_CONST uint BINDING_NODES = 1u;
SBN_SHADER_CONST uint BINDING_TRIS = 2u;
SBN_SHADER_CONST uint BINDING_ATTRS = 3u;
SBN_SHADER_CONST uint BINDING_MATERIALS = 4u;
SBN_SHADER_CONST uint BINDING_TEXELS = 5u;
SBN_SHADER_CONST uint BINDING_ENV = 6u;
SBN_SHADER_CONST uint BINDING_TABLE = 7u;  // the .bin payload, read when the table is in a buffer
SBN_SHADER_CONST uint BINDING_COUNTS = 8u;
SBN_SHADER_CONST uint BINDING_QUADRATURE = 9u;
SBN_SHADER_CONST uint BINDING_COUNT = 10u;

// Specialization-constant ids (the features chosen from the scene, src/render/features.h).
SBN_SHADER_CONST uint SPEC_FRONT_OCCLUSION = 0u;  // bool: trace visibility rays from front faces
SBN_SHADER_CONST uint SPEC_TEXTURES = 1u;         // bool: fetch base colour textures
SBN_SHADER_CONST uint SPEC_ROTATE = 2u;           // bool: seeded random rotation of the set
SBN_SHADER_CONST uint SPEC_STACK_SIZE = 3u;       // uint: BVH traversal stack (BVH depth + 1)
SBN_SHADER_CONST uint SPEC_WEIGHTED = 4u;         // bool: directions and weights from the quadrature
SBN_SHADER_CONST uint SPEC_SAMPLE_COUNT = 5u;     // uint: the table's first K points (progressive tables); 0: all

// One workgroup renders a TILE x TILE pixel tile, one invocation per pixel.
SBN_SHADER_CONST uint TILE = 8u;

// RenderPush.flags
SBN_SHADER_CONST uint FLAG_FIRST_DISPATCH = 1u;   // the pixels start from 0 (and get the background)
SBN_SHADER_CONST uint FLAG_GLOBAL_ROTATION = 2u;  // with ROTATE: one rotation for the whole image

// The texture word of a material: (texel offset, width, height, TEXTURE_*).
SBN_SHADER_CONST uint TEXTURE_PRESENT = 1u;
SBN_SHADER_CONST uint TEXTURE_CLAMP_S = 2u;  // clamp in u (else repeat)
SBN_SHADER_CONST uint TEXTURE_CLAMP_T = 4u;  // clamp in v (else repeat)

// The records of the scene's storage buffers, std430 (a vec3 and a scalar share 16 bytes;
// renderer.cpp static_asserts the same sizes and offsets). Triangles and their attributes
// are in BVH leaf order.
// BINDING_NODES: one BVH node (render/bvh.h's BvhNode): the box; an interior node's right
// child (its left child follows it) or a leaf's first triangle; a leaf's triangle count
// (0: interior).
struct BvhNodeRecord {
  vec3 lo;
  uint index;
  vec3 hi;
  uint count;
};
// BINDING_TRIS: corner 0 and the material; the edges from corner 0 to corners 1 and 2.
struct TriangleRecord {
  vec3 v0;
  uint material;
  vec3 e1;
  float pad1;
  vec3 e2;
  float pad2;
};
// BINDING_ATTRS: the corners' normals and texture coordinates (u, v).
struct TriangleAttributes {
  vec3 n0;
  float u0;
  vec3 n1;
  float v0;
  vec3 n2;
  float u1;
  float v1;
  float u2;
  float v2;
  float pad;
};
// BINDING_MATERIALS: the base colour (rgba) and the texture word (texel offset into
// BINDING_TEXELS, width, height, TEXTURE_* bits; all 0 without a texture).
struct MaterialRecord {
  vec4 base_color;
  uvec4 tex;
};

SBN_PUSH_BLOCK(RenderPush) {
  vec3 eye;             // camera position
  float ray_offset;     // visibility rays start this far along the geometric normal
  vec3 forward;         // unit view direction
  float env_intensity;  // scales the environment
  vec4 right;           // camera right * tan(fov / 2) * aspect; w unused
  vec4 up;              // camera up * tan(fov / 2); w unused
  uint width;           // the image, in pixels
  uint height;
  uint env_width;       // the environment map, in texels
  uint env_height;
  uint sample_begin;    // this dispatch sums samples [sample_begin, sample_end) of the
  uint sample_end;      // table or of the quadrature
  uint seed;            // rotation seed
  uint flags;           // FLAG_*
} SBN_PUSH_INSTANCE(pc);

#undef SBN_SHADER_CONST
#undef SBN_PUSH_BLOCK
#undef SBN_PUSH_INSTANCE
#ifdef __cplusplus
}  // namespace sbn::render_interface
#endif

#endif
