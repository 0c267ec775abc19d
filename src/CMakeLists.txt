# Libraries, one per part of the architecture. Only device/ and simulation/ know Vulkan.
add_library(sbn_util STATIC util/atomic_file.cpp util/directory_lock.cpp util/file_set_commit.cpp util/fault_point.cpp
            util/hex.cpp util/json_guard.cpp util/read_file.cpp)
target_include_directories(sbn_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_library(sbn_sets STATIC sets/basic_sets.cpp sets/point_file.cpp)
target_link_libraries(sbn_sets PUBLIC sbn_util glm::glm)

add_library(sbn_metrics STATIC metrics/energy.cpp metrics/prefix_energy.cpp)
target_link_libraries(sbn_metrics PUBLIC sbn_sets PRIVATE OpenMP::OpenMP_CXX)

add_library(sbn_device STATIC device/vk_check.cpp device/instance.cpp device/device.cpp
            device/buffer.cpp device/compute_pipeline.cpp device/commands.cpp device/timestamps.cpp)
target_include_directories(sbn_device PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sbn_device PUBLIC Vulkan::Vulkan)

add_library(sbn_simulation STATIC simulation/params.cpp simulation/start.cpp simulation/simulation.cpp
            simulation/cpu_twin.cpp simulation/gpu_simulation.cpp)
target_link_libraries(sbn_simulation PUBLIC sbn_device sbn_sets sbn_shader_interface PRIVATE sbn_shaders OpenMP::OpenMP_CXX)
# The switches over sbn::Law name every law and have no default: with -Werror=switch (the
# top-level CMakeLists.txt) a law added to src/simulation/laws.h that a switch lacks is a
# compile error.

# The double-precision descent of eq. 4 (the bake's last stage): CPU only, no Vulkan.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LBFGS REQUIRED IMPORTED_TARGET liblbfgs)
add_library(sbn_descent STATIC simulation/chord_sum.cpp simulation/block_chord_sum.cpp simulation/fast_chord_sum.cpp simulation/fast_energy_descent.cpp simulation/sphere_lbfgs.cpp simulation/energy_descent.cpp simulation/progressive_descent.cpp simulation/progressive_build.cpp simulation/subset_emphasis.cpp simulation/order_swaps.cpp)
target_link_libraries(sbn_descent PUBLIC sbn_sets PRIVATE sbn_metrics PkgConfig::LBFGS OpenMP::OpenMP_CXX)

# Argument parsing alone (no Vulkan), and the device options on top of it.
add_library(sbn_args STATIC cli/args.cpp)
target_include_directories(sbn_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_library(sbn_cli STATIC cli/device_options.cpp)
target_link_libraries(sbn_cli PUBLIC sbn_args sbn_device)

# Parts with their own build files (each a library, its tools, nothing Vulkan unless stated);
# render/ only with SBN_BUILD_RENDER.
include(${CMAKE_CURRENT_SOURCE_DIR}/sets/peers.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/metrics/quality.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/tables/tables.cmake)

add_executable(sbn-gen cli/sbn_gen.cpp)
target_link_libraries(sbn-gen PRIVATE sbn_cli sbn_simulation sbn_descent sbn_metrics sbn_peers)

add_executable(sbn-descend cli/sbn_descend.cpp)
target_link_libraries(sbn-descend PRIVATE sbn_args sbn_descent sbn_sets sbn_util)

if(SBN_BUILD_RENDER)
  include(${CMAKE_CURRENT_SOURCE_DIR}/render/render.cmake)
endif()

