cmake_minimum_required(VERSION 3.25)
project(sbn VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# -ffp-contract=off: the CPU twin and the table code must not fuse a*b+c, so their
# arithmetic is the same on every compiler (lavapipe does not fuse either).
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -ffp-contract=off -fno-math-errno)

find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(glm REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(GTest REQUIRED)

enable_testing()

add_subdirectory(shaders)
add_subdirectory(src)
add_subdirectory(baker)
add_subdirectory(bench)
add_subdirectory(tests)
