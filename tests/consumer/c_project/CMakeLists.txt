# A renderer written in C only: project(LANGUAGES C), so CMake links with the C driver and
# the C++ runtime the loader needs must come with sbn::table_loader itself.
# find_package from an install prefix (CMAKE_PREFIX_PATH). (As a subdirectory sbn needs
# CXX enabled in the parent too: CMake enables languages per directory.)
cmake_minimum_required(VERSION 3.25)
project(sbn_c_consumer LANGUAGES C)

find_package(sbn 0.1 REQUIRED CONFIG)

# Strict C89 with every conversion warning; the table headers are compiled as the
# consumer's own code (not -isystem), so a warning in them fails the build.
add_compile_options(-Wall -Wextra -Wpedantic -Wconversion -Werror)
add_executable(check_c ${CMAKE_CURRENT_SOURCE_DIR}/../project/check_c.c)
target_link_libraries(check_c PRIVATE sbn::tables sbn::table_loader)
set_target_properties(check_c PROPERTIES C_STANDARD 90 C_EXTENSIONS OFF NO_SYSTEM_FROM_IMPORTED ON)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/data_dir.txt CONTENT "${SBN_TABLES_DATA_DIR}\n")
