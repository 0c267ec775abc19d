# Baked tables: model, .bin writer and loader, C/C++/GLSL header generator, manifest.
# No Vulkan here: renderers and the baker use this without a device.
find_package(OpenSSL REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(sbn_tables STATIC
  tables/table_loader.cpp tables/oct32.cpp tables/table.cpp tables/table_bin.cpp
  tables/table_header.cpp tables/sha256.cpp tables/manifest.cpp)
target_include_directories(sbn_tables PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sbn_tables PUBLIC sbn_util nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto)

add_executable(sbn-table cli/sbn_table.cpp)
target_link_libraries(sbn-table PRIVATE sbn_tables sbn_args)
