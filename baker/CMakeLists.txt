find_package(nlohmann_json REQUIRED)
add_library(sbn_baker STATIC size_spec.cpp tuner.cpp progressive_bake.cpp large_structure.cpp)
target_include_directories(sbn_baker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sbn_baker PUBLIC sbn_simulation sbn_descent sbn_metrics sbn_quality nlohmann_json::nlohmann_json)

add_executable(sbn-bake sbn_bake.cpp bake_options.cpp bake_settings_json.cpp bake_log.cpp plain_entry.cpp
                        progressive_entry.cpp)
target_link_libraries(sbn-bake PRIVATE sbn_baker sbn_table_manifest sbn_cli)
