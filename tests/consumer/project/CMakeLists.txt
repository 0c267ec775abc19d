# An outside project that uses sbn the way a renderer would (tests/consumer/run.sh drives it).
#   -DSBN_CONSUMER_MODE=find_package      find_package(sbn) from an install prefix (CMAKE_PREFIX_PATH)
#   -DSBN_CONSUMER_MODE=add_subdirectory  add_subdirectory(SBN_SOURCE_DIR)
#   -DSBN_CONSUMER_MODE=fetchcontent      FetchContent from SBN_FETCH_URL (a source tarball)
#   -DSBN_CONSUMER_MODE=fetchcontent_git  FetchContent from SBN_GIT_URL at SBN_GIT_TAG (a git repository)
cmake_minimum_required(VERSION 3.25)
project(sbn_consumer LANGUAGES C CXX)

set(SBN_CONSUMER_MODE find_package CACHE STRING "find_package, add_subdirectory or fetchcontent")
if(SBN_CONSUMER_MODE STREQUAL "find_package")
  find_package(sbn 0.1 REQUIRED CONFIG)
elseif(SBN_CONSUMER_MODE STREQUAL "add_subdirectory")
  add_subdirectory(${SBN_SOURCE_DIR} sbn)
elseif(SBN_CONSUMER_MODE STREQUAL "fetchcontent")
  include(FetchContent)
  FetchContent_Declare(sbn URL ${SBN_FETCH_URL})
  FetchContent_MakeAvailable(sbn)
elseif(SBN_CONSUMER_MODE STREQUAL "fetchcontent_git")
  include(FetchContent)
  FetchContent_Declare(sbn GIT_REPOSITORY ${SBN_GIT_URL} GIT_TAG ${SBN_GIT_TAG})
  FetchContent_MakeAvailable(sbn)
else()
  message(FATAL_ERROR "unknown SBN_CONSUMER_MODE '${SBN_CONSUMER_MODE}'")
endif()
# A subproject must not have built anything beyond the tables and the loader.
foreach(t sbn-gen sbn-bake sbn-speed sbn_simulation sbn_table_writer)
  if(TARGET ${t})
    message(FATAL_ERROR "sbn configured ${t} for a consumer; only sbn::tables and sbn::table_loader expected")
  endif()
endforeach()

# The headers must be warning-free in a strict consumer build, conversions included. The
# checks see the sbn headers as their own code (NO_SYSTEM_FROM_IMPORTED: find_package's
# -isystem would hide warnings), so every route compiles them under the same flags.
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wpedantic -Wconversion -Werror)
endif()

add_executable(check_c check_c.c)
target_link_libraries(check_c PRIVATE sbn::tables sbn::table_loader)
set_target_properties(check_c PROPERTIES C_STANDARD 90 C_EXTENSIONS OFF NO_SYSTEM_FROM_IMPORTED ON)

add_executable(check_cpp check_cpp.cpp check_cpp_list.cpp)
target_link_libraries(check_cpp PRIVATE sbn::tables sbn::table_loader)
set_target_properties(check_cpp PROPERTIES NO_SYSTEM_FROM_IMPORTED ON)

# The shader #includes the table headers from SBN_TABLES_INCLUDE_DIR (set by sbnConfig.cmake,
# or by sbn itself when added as a subdirectory).
find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
set(spv ${CMAKE_CURRENT_BINARY_DIR}/points_spv.h)
add_custom_command(OUTPUT ${spv}
                   COMMAND Vulkan::glslangValidator -V --target-env vulkan1.1 --quiet -I${SBN_TABLES_INCLUDE_DIR}
                           --vn points_spv -o ${spv} ${CMAKE_CURRENT_SOURCE_DIR}/points.comp
                   DEPENDS points.comp VERBATIM)
add_executable(run_shader run_shader.cpp ${spv})
target_include_directories(run_shader PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(run_shader PRIVATE sbn::table_loader Vulkan::Vulkan)
target_compile_options(run_shader PRIVATE -Wno-missing-field-initializers)  # {sType} initialisers

# Where the .bin files are, for the checks to load.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/data_dir.txt CONTENT "${SBN_TABLES_DATA_DIR}\n")
