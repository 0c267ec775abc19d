# Writing and checking baked tables (no Vulkan): the table model, the per-table file forms
# (table_files.cpp: .bin, C/C++/GLSL header, HLSL, WGSL) and the csv/json/npy export (sbn_table_writer), the manifest with its SHA-256 hashes (sbn_table_manifest),
# and the sbn-table tool. The loader and the tables themselves are in tables/CMakeLists.txt.
find_package(OpenSSL REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(sbn_table_writer STATIC tables/oct32.cpp tables/table.cpp tables/table_bin.cpp tables/table_header.cpp
            tables/table_files.cpp tables/table_hlsl.cpp tables/table_wgsl.cpp tables/table_export.cpp)
add_library(sbn::table_writer ALIAS sbn_table_writer)
target_include_directories(sbn_table_writer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sbn_table_writer PUBLIC sbn_table_loader PRIVATE sbn_util)

# nlohmann-json is PUBLIC here only because manifest.h carries the free-form tuning
# record as nlohmann::json; OpenSSL (SHA-256) stays private.
add_library(sbn_table_manifest STATIC tables/sha256.cpp tables/manifest.cpp tables/table_merge.cpp)
target_link_libraries(sbn_table_manifest PUBLIC sbn_table_writer nlohmann_json::nlohmann_json
                      PRIVATE sbn_util OpenSSL::Crypto)

add_executable(sbn-table cli/sbn_table.cpp)
target_link_libraries(sbn-table PRIVATE sbn_table_manifest sbn_args sbn_util)
