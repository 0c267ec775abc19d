# What a renderer consumes (docs/library.md). Only a C++17 compiler is needed here.
#
# sbn::tables         INTERFACE: the baked headers of tables/ (C, C++ and GLSL).
# sbn::table_loader   the .bin reader (table_loader.h, C++) and its C API (table_loader_c.h).
#
# Public headers are included as <sbn/table_loader.h> and <sbn/table_loader_c.h>; in the
# build tree they are copied to build/include/sbn/ so the same spelling works with
# add_subdirectory and FetchContent (configure_file re-copies them when they change).
set(SBN_PUBLIC_INCLUDE ${PROJECT_BINARY_DIR}/include)
foreach(h table_loader.h table_loader_c.h)
  configure_file(${h} ${SBN_PUBLIC_INCLUDE}/sbn/${h} COPYONLY)
endforeach()

add_library(sbn_table_loader table_loader.cpp table_loader_c.cpp)
add_library(sbn::table_loader ALIAS sbn_table_loader)
set_target_properties(sbn_table_loader PROPERTIES EXPORT_NAME table_loader POSITION_INDEPENDENT_CODE ON)
target_compile_features(sbn_table_loader PUBLIC cxx_std_17)
# Shared: the SONAME carries major.minor (0.x: a new minor may change the ABI), matching the
# package's SameMinorVersion rule: libsbn_table_loader.so.0.1.
set_target_properties(sbn_table_loader PROPERTIES VERSION ${PROJECT_VERSION}
                                                  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# The loader is C++ inside. A program that links it with the C linker (a project with
# LANGUAGES C only, where CMake cannot use the C++ one) gets the C++ runtime this library was
# built against; the static library does not carry it, the shared one does.
if(NOT BUILD_SHARED_LIBS)
  set(SBN_CXX_RUNTIME ${CMAKE_CXX_IMPLICIT_LINK_LIBRARIES})
  list(FILTER SBN_CXX_RUNTIME INCLUDE REGEX "^(stdc\\+\\+|c\\+\\+|c\\+\\+abi|m)$")
  target_link_libraries(sbn_table_loader INTERFACE "$<$<LINK_LANGUAGE:C>:${SBN_CXX_RUNTIME}>")
endif()
target_include_directories(sbn_table_loader PUBLIC $<BUILD_INTERFACE:${SBN_PUBLIC_INCLUDE}>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The tables: #include "sbn_0256.h" or "sbn_tables.h"; GLSL uses the same directory (-I).
set(SBN_TABLES_DIR ${PROJECT_SOURCE_DIR}/tables)
add_library(sbn_tables_data INTERFACE)
add_library(sbn::tables ALIAS sbn_tables_data)
set_target_properties(sbn_tables_data PROPERTIES EXPORT_NAME tables)
target_include_directories(sbn_tables_data INTERFACE $<BUILD_INTERFACE:${SBN_TABLES_DIR}>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sbn/tables>)

# Paths for shader builds and run-time loading, the same names sbnConfig.cmake sets:
# SBN_TABLES_INCLUDE_DIR holds the headers, SBN_TABLES_DATA_DIR the .bin files and manifest.
set(SBN_TABLES_INCLUDE_DIR ${SBN_TABLES_DIR} CACHE INTERNAL "sbn table headers (C, C++, GLSL)")
set(SBN_TABLES_DATA_DIR ${SBN_TABLES_DIR} CACHE INTERNAL "sbn .bin tables and manifest.json")
