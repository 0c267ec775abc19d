find_package(nlohmann_json REQUIRED)
# qhull: the Delaunay triangulation of the refined starts above 4096 (baker only; the
# library package does not need it).
find_package(Qhull REQUIRED)
add_library(sbn_baker STATIC size_spec.cpp tuner.cpp progressive_bake.cpp large_structure.cpp sphere_delaunay.cpp
                             refined_start.cpp large_figures.cpp basin_hops.cpp public_starts.cpp set_command.cpp)
# The published starting sets (starts/, with their licence) are read from the source tree.
set_source_files_properties(public_starts.cpp PROPERTIES COMPILE_DEFINITIONS
                            SBN_PUBLIC_STARTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/starts")
target_include_directories(sbn_baker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sbn_baker PUBLIC sbn_simulation sbn_descent sbn_metrics sbn_quality sbn_sets sbn_table_manifest
                                        nlohmann_json::nlohmann_json Qhull::qhull_r)

add_executable(sbn-bake sbn_bake.cpp bake_options.cpp bake_settings_json.cpp bake_log.cpp plain_entry.cpp
                        progressive_entry.cpp)
target_link_libraries(sbn-bake PRIVATE sbn_baker sbn_table_manifest sbn_cli)
