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
# The kernel picks its law by a fold over kLaws (src/simulation/laws.h), so a new law needs
# no line here; a switch over an enum would have to name every value (-Werror=switch, the
# top-level CMakeLists.txt).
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

add_executable(sbn-speed sbn_speed.cpp native_agreement.cpp)
target_compile_options(sbn-speed PRIVATE ${SBN_NATIVE_FLAGS})
target_link_libraries(sbn-speed PRIVATE sbn_bench_native sbn_cli sbn_simulation sbn_sets sbn_util OpenMP::OpenMP_CXX)

# Smoke test (lavapipe, validation on): the tool runs end to end at a tiny N, and each native
# variant agrees with the device to the bit and with the twin (exit code 1 otherwise).
# The shader prototypes that sbn-speed-proto ran live in git only (commit 359ac55, bench/proto/).
add_test(NAME sbn_speed_smoke COMMAND sbn-speed --sizes 64,128 --curve 64,128 --reps 1 --target-ms 1 --retries 0
         --native-variants)
set_tests_properties(sbn_speed_smoke PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

# sbn-accuracy-cost: energy against iterations and seconds, device float32 vs CPU double
# (docs/accuracy-cost.md, made by bench/accuracy_cost_report.sh).
add_executable(sbn-accuracy-cost accuracy_cost.cpp)
target_link_libraries(sbn-accuracy-cost PRIVATE sbn_cli sbn_simulation sbn_metrics sbn_util)
add_test(NAME sbn_accuracy_cost_smoke COMMAND sbn-accuracy-cost --sizes 48 --max-iterations 50)
set_tests_properties(sbn_accuracy_cost_smoke PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

# The rendering statistics (bench/render_study.sh, docs/rendering-study.md); needs the renderer.
if(SBN_BUILD_RENDER)
  add_executable(sbn-render-study render_study.cpp)
  target_link_libraries(sbn-render-study PRIVATE sbn_render sbn_cli sbn_peers)
  # Temporal accumulation over frames of K directions (bench/temporal_study.sh).
  add_executable(sbn-temporal-study temporal_study.cpp)
  target_link_libraries(sbn-temporal-study PRIVATE sbn_render sbn_cli sbn_sets)
endif()

# The progressive-table experiments (docs/progressive.md).
add_executable(sbn-progressive-methods progressive_methods.cpp)
target_link_libraries(sbn-progressive-methods PRIVATE sbn_args sbn_descent sbn_metrics sbn_sets sbn_util)

# sbn-pipeline-cost: the driver's vkCreateComputePipelines time of the GLSL const-array
# path against the storage-buffer path, per N (docs/library.md; not a test: ~1 min).
add_executable(sbn-pipeline-cost pipeline_cost.cpp)
target_link_libraries(sbn-pipeline-cost PRIVATE sbn_device sbn_table_writer sbn_args)
target_compile_definitions(sbn-pipeline-cost PRIVATE SBN_GLSLANG="$<TARGET_FILE:Vulkan::glslangValidator>")
# The near-linear pair sum of eq. 4 against the exact one: error and time per evaluation
# (docs/scaling.md, made by bench/scaling.sh).
add_executable(sbn-fast-chord fast_chord.cpp)
target_link_libraries(sbn-fast-chord PRIVATE sbn_args sbn_descent sbn_sets sbn_util)
# Crystal figures and the stored-order test of point files (docs/scaling.md).
add_executable(sbn-crystal crystal_figures.cpp)
target_link_libraries(sbn-crystal PRIVATE sbn_args sbn_baker sbn_sets sbn_util)
