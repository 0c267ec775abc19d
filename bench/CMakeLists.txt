# sbn-speed: the Vulkan path against a native C++ loop of the same float32 arithmetic
# (docs/speed.md). Only this target gets the native optimisation flags; the project-wide
# -ffp-contract=off stays, so neither side fuses multiply-adds (lavapipe does not either).
# -fno-trapping-math changes no result (default FP environment); without it GCC does not
# if-convert the AVX2 variant's loop (no mask registers) and leaves it scalar.
# SBN_BENCH_MARCH_NATIVE=OFF drops -march=native (portable binaries; other numbers).
if(SBN_BENCH_MARCH_NATIVE)
  set(SBN_NATIVE_FLAGS -O3 -march=native -fno-math-errno -fno-trapping-math)
else()
  set(SBN_NATIVE_FLAGS -O3 -fno-math-errno -fno-trapping-math)
endif()
list(JOIN SBN_NATIVE_FLAGS " " _flags)

# The native kernel, compiled once per instruction-set variant (each its own symbol).
add_library(sbn_bench_native OBJECT native_kernel.cpp native_kernel_512.cpp native_kernel_avx2.cpp
            native_common.cpp)
target_compile_options(sbn_bench_native PRIVATE ${SBN_NATIVE_FLAGS} ${OpenMP_CXX_FLAGS})
target_link_libraries(sbn_bench_native PRIVATE sbn_simulation OpenMP::OpenMP_CXX)
set_source_files_properties(native_kernel.cpp PROPERTIES COMPILE_DEFINITIONS
  "SBN_VARIANT=kNativeMarchNative;SBN_VARIANT_NAME=\"native\";SBN_VARIANT_FLAGS=\"${_flags}\"")
set_source_files_properties(native_kernel_512.cpp PROPERTIES
  COMPILE_OPTIONS "-mprefer-vector-width=512"
  COMPILE_DEFINITIONS "SBN_VARIANT=kNativeWidth512;SBN_VARIANT_NAME=\"native 512-bit\";SBN_VARIANT_FLAGS=\"${_flags} -mprefer-vector-width=512\"")
# GCC 14 with -march=native on a CPU with AVX10.1 keeps AVX10 (EVEX, masks, 32 registers)
# despite -mno-avx512f; -mno-avx10.1-256 (which GCC 12 does not know) takes it out too.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mno-avx10.1-256 SBN_HAS_MNO_AVX10)
set(_avx2_opts -mno-avx512f)
if(SBN_HAS_MNO_AVX10)
  list(APPEND _avx2_opts -mno-avx10.1-256)
endif()
list(JOIN _avx2_opts " " _avx2_flags)
set_source_files_properties(native_kernel_avx2.cpp PROPERTIES
  COMPILE_OPTIONS "${_avx2_opts}"
  COMPILE_DEFINITIONS "SBN_VARIANT=kNativeAvx2;SBN_VARIANT_NAME=\"native AVX2\";SBN_VARIANT_FLAGS=\"${_flags} ${_avx2_flags}\"")

add_executable(sbn-speed sbn_speed.cpp)
target_compile_options(sbn-speed PRIVATE ${SBN_NATIVE_FLAGS})
target_link_libraries(sbn-speed PRIVATE sbn_bench_native sbn_cli sbn_simulation sbn_sets sbn_util OpenMP::OpenMP_CXX)

# sbn-speed-proto: prototype variants of the all-pairs shader (bench/proto/), compiled here
# only, to measure shader ideas without touching shaders/ (docs/speed.md).
set(SBN_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${SBN_PROTO_OUT})
set(SBN_PROTO_HEADERS)
function(sbn_bench_shader source var)
  set(out ${SBN_PROTO_OUT}/${var}.h)
  sbn_add_shader(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/proto/${source} OUTPUT ${out} VAR ${var}
                 INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/proto DEFINES ${ARGN}
                 COMMENT "glslang bench/proto/${source} ${ARGN}")
  set(SBN_PROTO_HEADERS ${SBN_PROTO_HEADERS} ${out} PARENT_SCOPE)
endfunction()
sbn_bench_shader(move.comp proto_move_spv)
sbn_bench_shader(accel_base.comp proto_base_spv)
sbn_bench_shader(accel_proto.comp proto_v0_spv -DVARIANT=0 -DMAX_TARGETS_VALUE=16)
sbn_bench_shader(accel_proto.comp proto_v1_spv -DVARIANT=1 -DMAX_TARGETS_VALUE=16)
sbn_bench_shader(accel_proto.comp proto_v2_spv -DVARIANT=2 -DMAX_TARGETS_VALUE=16)
sbn_bench_shader(accel_proto.comp proto_v3_spv -DVARIANT=3 -DMAX_TARGETS_VALUE=16)
sbn_bench_shader(accel_proto.comp proto_v0f_spv -DVARIANT=0 -DMAX_TARGETS_VALUE=16 -DFAST_MINMAX=1)
sbn_bench_shader(accel_proto.comp proto_v3f_spv -DVARIANT=3 -DMAX_TARGETS_VALUE=16 -DFAST_MINMAX=1)
sbn_bench_shader(accel_proto.comp proto_v4_spv -DVARIANT=4 -DMAX_TARGETS_VALUE=16)
sbn_bench_shader(accel_proto.comp proto_v5_spv -DVARIANT=5 -DMAX_TARGETS_VALUE=16)
sbn_bench_shader(accel_proto.comp proto_v5f_spv -DVARIANT=5 -DMAX_TARGETS_VALUE=16 -DFAST_MINMAX=1)
set(SBN_PROTO_ALL ${SBN_PROTO_OUT}/bench_proto_spv.h)
set(SBN_PROTO_INCLUDES "#pragma once\n#include <cstdint>\n")
foreach(h ${SBN_PROTO_HEADERS})
  get_filename_component(name ${h} NAME)
  string(APPEND SBN_PROTO_INCLUDES "#include \"${name}\"\n")
endforeach()
file(CONFIGURE OUTPUT ${SBN_PROTO_ALL} CONTENT "${SBN_PROTO_INCLUDES}")
add_custom_target(sbn_bench_proto_shaders DEPENDS ${SBN_PROTO_HEADERS})

add_executable(sbn-speed-proto sbn_speed_proto.cpp)
add_dependencies(sbn-speed-proto sbn_bench_proto_shaders)
target_include_directories(sbn-speed-proto PRIVATE ${SBN_PROTO_OUT})
target_compile_options(sbn-speed-proto PRIVATE ${SBN_NATIVE_FLAGS})
target_link_libraries(sbn-speed-proto PRIVATE sbn_bench_native sbn_cli sbn_simulation sbn_sets OpenMP::OpenMP_CXX)

# Smoke tests (lavapipe, validation on): both tools run end to end at a tiny N, the native
# loop agrees with the twin (exit code 1 otherwise) and every shader variant validates.
add_test(NAME sbn_speed_smoke COMMAND sbn-speed --sizes 64,128 --curve 64,128 --reps 1 --target-ms 1 --retries 0
         --native-variants)
add_test(NAME sbn_speed_proto_smoke COMMAND sbn-speed-proto --sizes 96 --reps 1 --target-ms 1 --retries 0)
set_tests_properties(sbn_speed_smoke sbn_speed_proto_smoke PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

# sbn-accuracy-cost: energy against iterations and seconds, device float32 vs CPU double
# (docs/accuracy-cost.md, made by bench/accuracy_cost_report.sh).
add_executable(sbn-accuracy-cost accuracy_cost.cpp)
target_link_libraries(sbn-accuracy-cost PRIVATE sbn_cli sbn_simulation sbn_metrics sbn_util)
add_test(NAME sbn_accuracy_cost_smoke COMMAND sbn-accuracy-cost --sizes 48 --max-iterations 50)
set_tests_properties(sbn_accuracy_cost_smoke PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

# The rendering statistics (bench/render_study.sh, docs/rendering-study.md).
add_executable(sbn-render-study render_study.cpp)
target_link_libraries(sbn-render-study PRIVATE sbn_render sbn_cli)

# The progressive-table experiments (docs/progressive.md).
add_executable(sbn-progressive-methods progressive_methods.cpp)
target_link_libraries(sbn-progressive-methods PRIVATE sbn_args sbn_descent sbn_metrics sbn_sets sbn_util)
