add_executable(metrics_tests peer_sets_test.cpp geometry_metrics_test.cpp spectrum_test.cpp integration_test.cpp
               structure_test.cpp energy_descent_test.cpp progressive_test.cpp
               progressive_blocks_test.cpp fast_chord_sum_test.cpp order_swaps_test.cpp)
target_link_libraries(metrics_tests PRIVATE sbn_quality sbn_peers sbn_descent GTest::gtest_main OpenMP::OpenMP_CXX)
target_compile_definitions(metrics_tests PRIVATE SBN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(metrics_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(metrics_tests TEST_PREFIX metrics. PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

add_test(NAME metrics.sbn_eval_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sbn_eval_cli_test.sh $<TARGET_FILE:sbn-eval>)
set_tests_properties(metrics.sbn_eval_cli PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")
