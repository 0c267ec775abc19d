cmake_minimum_required(VERSION 3.25)
project(sbn VERSION 0.1.0 LANGUAGES CXX)

# What to build. A project that pulls sbn in (add_subdirectory, FetchContent) gets only
# the tables (sbn::tables) and the loader (sbn::table_loader), which need nothing beyond
# a C++17 compiler. Everything else is on when sbn is the top-level project.
include(CMakeDependentOption)
option(SBN_BUILD_TOOLS "sbn-gen, sbn-bake, sbn-table, sbn-eval, sbn-descend (Vulkan, glslang, glm, OpenMP, OpenSSL, nlohmann-json, liblbfgs)"
       ${PROJECT_IS_TOP_LEVEL})
# These build on the tools; with SBN_BUILD_TOOLS=OFF they are off too.
cmake_dependent_option(SBN_BUILD_RENDER "sbn-render and its tools (also tinygltf, OpenEXR, stb)"
                       ${PROJECT_IS_TOP_LEVEL} SBN_BUILD_TOOLS OFF)
cmake_dependent_option(SBN_BUILD_BENCH "sbn-speed, sbn-accuracy-cost and their smoke tests"
                       ${PROJECT_IS_TOP_LEVEL} SBN_BUILD_TOOLS OFF)
cmake_dependent_option(SBN_BUILD_TESTS "the ctest suites (GTest)" ${PROJECT_IS_TOP_LEVEL} SBN_BUILD_TOOLS OFF)
# The benchmarks compare lavapipe with the fastest native code this CPU runs, so their
# native kernels use -march=native. Nothing else ever does; OFF builds them for the
# compiler's default target (portable binaries, other numbers).
option(SBN_BENCH_MARCH_NATIVE "compile the bench native kernels with -march=native" ON)
option(SBN_INSTALL "install rules and the sbnConfig.cmake / sbn.pc package files" ON)

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# These apply to sbn's own directories only, never to a project that includes sbn.
# -ffp-contract=off: the CPU twin and the table code must not fuse a*b+c, so their
# arithmetic is the same on every compiler (lavapipe does not fuse either).
# -Werror=switch -Werror=switch-enum: a switch over one of sbn's enums names every value
# (even with a default), so a value added to an enum (a law of src/simulation/laws.h, a
# TableError, an export format) that a switch lacks is a compile error. Vulkan's open enums
# are mapped by tables, not switches (src/device/).
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -ffp-contract=off -fno-math-errno -Werror=switch
                    -Werror=switch-enum)

include(GNUInstallDirs)

# The consumable part: tables/ headers and the std-only loader (with its C API).
add_subdirectory(src/tables)

if(SBN_BUILD_TOOLS)
  find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
  find_package(glm REQUIRED)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  include(${PROJECT_SOURCE_DIR}/cmake/sbn_shaders.cmake)
  if(SBN_BUILD_TESTS)
    enable_language(C)  # the header tests compile C programs
    find_package(GTest REQUIRED)
    enable_testing()
    # Every test runs on lavapipe with validation on; a validation error fails the test.
    # The driver is picked by name: its manifest is lvp_icd.x86_64.json on Debian 12 and
    # lvp_icd.json on Debian 13.
    set(SBN_TEST_ENV "SBN_VALIDATION=1;VK_LOADER_DRIVERS_SELECT=*lvp*;XDG_RUNTIME_DIR=/tmp")
  endif()
  add_subdirectory(shaders)
  add_subdirectory(src)
  add_subdirectory(baker)
  if(SBN_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
  if(SBN_BUILD_TESTS)
    add_subdirectory(tests)
  endif()
endif()

if(SBN_INSTALL)
  include(cmake/install.cmake)
endif()
