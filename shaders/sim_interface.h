// The contract between the simulation shaders (move.comp, accel.comp, through
// sim_common.glsl) and src/simulation/gpu_simulation.cpp: the push block, the modes, the
// specialization-constant ids, the buffer bindings and the limits. Valid C++ and GLSL
// (GLSL: #extension GL_GOOGLE_include_directive : require), so both read the same lines;
// gpu_simulation.cpp static_asserts the push block's size and offsets.
#ifndef SBN_SIM_INTERFACE_H
#define SBN_SIM_INTERFACE_H

#ifdef __cplusplus
#include <cstdint>
namespace sbn::sim_interface {
using uint = uint32_t;
// This language switch is repeated in render_interface.h, deliberately: each interface
// header stands alone, so a consumer copies one file.
#define SBN_SHADER_CONST inline constexpr
#define SBN_PUSH_BLOCK(Type) struct Type
#define SBN_PUSH_INSTANCE(name)
#else
#define SBN_SHADER_CONST const
#define SBN_PUSH_BLOCK(Type) layout(push_constant) uniform Type
#define SBN_PUSH_INSTANCE(name) name
#endif

// Storage buffers of set 0 (vec4 per particle: xyz used, w padding for 16-byte loads).
SBN_SHADER_CONST uint BINDING_POSITIONS = 0u;
SBN_SHADER_CONST uint BINDING_VELOCITIES = 1u;
SBN_SHADER_CONST uint BINDING_ACCELERATIONS = 2u;
// steps[k]: float bits of the largest displacement of iteration k-1 of a batch.
SBN_SHADER_CONST uint BINDING_STEPS = 3u;
// partial[2 i], partial[2 i + 1]: particle i's running sum and its Kahan compensation (xyz),
// carried from one dispatch of accel.comp to the next within one all-pairs pass.
SBN_SHADER_CONST uint BINDING_PARTIALS = 4u;
SBN_SHADER_CONST uint BINDING_COUNT = 5u;

// Specialization-constant ids. SPEC_LOCAL_SIZE is both shaders' local_size_x; the others
// are accel.comp's.
SBN_SHADER_CONST uint SPEC_LOCAL_SIZE = 0u;
SBN_SHADER_CONST uint SPEC_LAW = 1u;             // LAW_* (the values of sbn::Law)
SBN_SHADER_CONST uint SPEC_TARGETS = 2u;         // particles per invocation, 1..MAX_TARGETS
SBN_SHADER_CONST uint SPEC_SUMMATION = 3u;       // SUMMATION_* (the values of sbn::Summation)
SBN_SHADER_CONST uint SPEC_ROUND_ANTIPODE = 4u;  // 1: round off the inverse-square antipodal kink

SBN_SHADER_CONST uint LAW_INVERSE_SQUARE = 0u;
SBN_SHADER_CONST uint LAW_COSINE = 1u;      // near hemisphere only
SBN_SHADER_CONST uint LAW_COSINE_ALL = 2u;
SBN_SHADER_CONST uint LAW_CHORD = 3u;       // the gradient of eq. 4
// Ids 0..LAW_COUNT-1 are laws; sbn::kLaws (src/simulation/laws.h) has one row per id.
SBN_SHADER_CONST uint LAW_COUNT = 4u;

SBN_SHADER_CONST uint SUMMATION_BLOCKED_KAHAN = 0u;  // BLOCK-term partial sums, Kahan outer sum
SBN_SHADER_CONST uint SUMMATION_PLAIN = 1u;          // one running sum over j
SBN_SHADER_CONST uint SUMMATION_BLOCKED = 2u;        // BLOCK-term partial sums, plain outer sum

// Push-constant mode.
SBN_SHADER_CONST uint MODE_ITERATE = 0u;  // one iteration of Algorithm 1
SBN_SHADER_CONST uint MODE_INITIAL = 1u;  // initial accelerations only (velocities set to 0)

// accel.comp's per-invocation arrays hold MAX_TARGETS particles: SPEC_TARGETS above it
// would overrun them (gpu_simulation.cpp refuses it).
SBN_SHADER_CONST uint MAX_TARGETS = 16u;
SBN_SHADER_CONST uint BLOCK = 32u;  // j terms summed per partial sum, before the compensated outer sum
// j terms one dispatch of accel.comp sums at most (a multiple of BLOCK, so splitting a pass
// changes no bit): lavapipe silently ends an invocation's loops after 65535 iterations, and
// one j term plus 1/BLOCK of a block each cost one.
SBN_SHADER_CONST uint MAX_J_PER_DISPATCH = 32768u;
// Pairs with |c|^2 <= this (closer than 1e-12 rad to each other or to the antipode) have no
// usable axis and contribute nothing, like c = 0 (kMinSin2 in params.h, the twin's). Above it
// every weight stays finite: 1/(theta^2 s) <= 1e36, and a term is at most 1e24.
SBN_SHADER_CONST float MIN_S2 = 1e-24;

SBN_PUSH_BLOCK(SimPush) {
  uint n;
  uint slot;        // this iteration writes steps[slot] and reads steps[slot - 1]
  uint mode;        // MODE_*
  float dt;
  float max_step;   // D
  float damping;    // S
  float qs2;        // qs^2
  float tolerance;  // stop when the previous iteration moved nothing more than this
  float accel_cap;  // |a| <= this (1e7 D / dt^2, see acceleration_cap in params.h)
  float antipode;   // inverse square: far-side weight scaled by min(1, sin / this); 0 = off
  uint j_begin;     // accel.comp sums the pair terms j in [j_begin, j_end) in this dispatch;
  uint j_end;       // it updates velocities only in the dispatch that ends at n
} SBN_PUSH_INSTANCE(pc);

#undef SBN_SHADER_CONST
#undef SBN_PUSH_BLOCK
#undef SBN_PUSH_INSTANCE
#ifdef __cplusplus
}  // namespace sbn::sim_interface
#endif

#endif
