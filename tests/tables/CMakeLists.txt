# Table tests: fast, gtest. The Vulkan test runs on lavapipe with validation (SBN_TEST_ENV).
# naga (crates.io naga-cli, installed by .ci/setup.sh) compiles the WGSL forms.
find_program(SBN_NAGA naga HINTS $ENV{HOME}/.cargo/bin REQUIRED)
set(SBN_TABLES_TEST_DEFS
  SBN_GLSLANG="$<TARGET_FILE:Vulkan::glslangValidator>"
  SBN_CC="${CMAKE_C_COMPILER}"
  SBN_CXX="${CMAKE_CXX_COMPILER}"
  SBN_TABLE_EXE="$<TARGET_FILE:sbn-table>"
  SBN_NAGA="${SBN_NAGA}"
  SBN_TABLES_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../src/tables")

add_executable(tables_tests bin_test.cpp header_test.cpp manifest_test.cpp oct32_test.cpp cli_test.cpp
               transaction_test.cpp export_test.cpp loader_c_test.cpp
               progressive_table_test.cpp merge_test.cpp)
target_include_directories(tables_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tables_tests PRIVATE sbn_table_manifest sbn_util GTest::gtest_main)
target_compile_definitions(tables_tests PRIVATE ${SBN_TABLES_TEST_DEFS})
add_dependencies(tables_tests sbn-table)
gtest_discover_tests(tables_tests TEST_PREFIX "tables." PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

add_executable(tables_vulkan_tests vulkan_test.cpp)
target_include_directories(tables_vulkan_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tables_vulkan_tests PRIVATE sbn_table_manifest sbn_device GTest::gtest_main)
target_compile_definitions(tables_vulkan_tests PRIVATE ${SBN_TABLES_TEST_DEFS})
gtest_discover_tests(tables_vulkan_tests TEST_PREFIX "tables." PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

# Shards baked by sbn-bake in separate processes, merged (lavapipe, a few seconds).
add_test(NAME tables.merge_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/merge_cli_test.sh $<TARGET_FILE:sbn-bake>
                                       $<TARGET_FILE:sbn-table>)
set_tests_properties(tables.merge_cli PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}" TIMEOUT 300)
