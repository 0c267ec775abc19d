# Hard cases: known optima, degenerate starts, extreme parameters, float32 precision.
# hard_cases_tests runs in ctest (about a minute on 2 cores, lavapipe); hard_cases_probe is
# the heavy measurement program behind docs/numerics.md, built but not run by ctest.
add_executable(hard_cases_tests known_optima_test.cpp degenerate_start_test.cpp extremes_test.cpp
               precision_test.cpp default_run_test.cpp)
target_include_directories(hard_cases_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hard_cases_tests PRIVATE sbn_simulation sbn_descent sbn_metrics GTest::gtest_main)
gtest_discover_tests(hard_cases_tests TEST_PREFIX hard_cases. PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

add_executable(hard_cases_probe probe.cpp)
target_include_directories(hard_cases_probe PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hard_cases_probe PRIVATE sbn_simulation sbn_metrics)
