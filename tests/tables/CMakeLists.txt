# Table tests: fast, gtest. The Vulkan test runs on lavapipe with validation (SBN_TEST_ENV).
set(SBN_TABLES_TEST_DEFS
  SBN_GLSLANG="$<TARGET_FILE:Vulkan::glslangValidator>"
  SBN_CC="${CMAKE_C_COMPILER}"
  SBN_CXX="${CMAKE_CXX_COMPILER}"
  SBN_TABLE_EXE="$<TARGET_FILE:sbn-table>"
  SBN_TABLES_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../src/tables")

add_executable(sbn_tables_tests test_bin.cpp test_header.cpp test_manifest.cpp test_oct32.cpp test_cli.cpp
               test_transaction.cpp test_export.cpp test_loader_c.cpp progressive_table_test.cpp)
target_link_libraries(sbn_tables_tests PRIVATE sbn_table_manifest GTest::gtest_main)
target_compile_definitions(sbn_tables_tests PRIVATE ${SBN_TABLES_TEST_DEFS})
add_dependencies(sbn_tables_tests sbn-table)
gtest_discover_tests(sbn_tables_tests TEST_PREFIX "tables." PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

add_executable(sbn_tables_vulkan_tests test_vulkan.cpp)
target_include_directories(sbn_tables_vulkan_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sbn_tables_vulkan_tests PRIVATE sbn_table_manifest sbn_device GTest::gtest_main)
target_compile_definitions(sbn_tables_vulkan_tests PRIVATE ${SBN_TABLES_TEST_DEFS})
gtest_discover_tests(sbn_tables_vulkan_tests TEST_PREFIX "tables." PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")
