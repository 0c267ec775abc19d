add_executable(baker_tests size_spec_test.cpp set_command_test.cpp large_structure_test.cpp refined_start_test.cpp basin_hops_test.cpp
                           progressive_bake_test.cpp)
target_link_libraries(baker_tests PRIVATE sbn_baker GTest::gtest_main)
gtest_discover_tests(baker_tests TEST_PREFIX baker. PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

add_test(NAME baker.sbn_bake_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sbn_bake_cli_test.sh $<TARGET_FILE:sbn-bake> $<TARGET_FILE:sbn-table>)
set_tests_properties(baker.sbn_bake_cli PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

# The committed tables: every one verifies against its manifest (SHA-256, loader, header
# floats equal to the .bin's bit for bit).
add_test(NAME baker.committed_set_verifies
         COMMAND $<TARGET_FILE:sbn-table> verify ${PROJECT_SOURCE_DIR}/tables/manifest.json)

add_test(NAME baker.sbn_bake_interrupt
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sbn_bake_interrupt_test.sh $<TARGET_FILE:sbn-bake> $<TARGET_FILE:sbn-table>)
set_tests_properties(baker.sbn_bake_interrupt PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

add_executable(committed_tables_tests committed_tables_test.cpp)
target_link_libraries(committed_tables_tests PRIVATE sbn_baker sbn_table_manifest sbn_quality sbn_descent GTest::gtest_main)
target_compile_definitions(committed_tables_tests PRIVATE SBN_COMMITTED_TABLES="${PROJECT_SOURCE_DIR}/tables")
gtest_discover_tests(committed_tables_tests TEST_PREFIX baker. PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

# Nothing lost: lock, failed writes, damage reports, bad --out, non-regular targets, full stdout.
add_test(NAME baker.sbn_bake_robustness
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sbn_bake_robustness_test.sh $<TARGET_FILE:sbn-bake>
                 $<TARGET_FILE:sbn-table> $<TARGET_FILE:sbn-gen> $<TARGET_FILE:sbn-eval>)
set_tests_properties(baker.sbn_bake_robustness PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")
