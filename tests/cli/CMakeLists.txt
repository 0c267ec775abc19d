# The shared command-line parser (no Vulkan).
add_executable(cli_tests args_test.cpp)
target_link_libraries(cli_tests PRIVATE sbn_args GTest::gtest_main)
gtest_discover_tests(cli_tests TEST_PREFIX "cli." PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")
