# The shared command-line parser (no Vulkan).
add_executable(cli_tests args_test.cpp)
target_link_libraries(cli_tests PRIVATE sbn_args GTest::gtest_main)
gtest_discover_tests(cli_tests TEST_PREFIX "cli." PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

# The tools' help texts against the law and set registries (runs each tool's --help only).
add_executable(cli_help_tests help_lists_test.cpp)
target_link_libraries(cli_help_tests PRIVATE sbn_simulation sbn_peers GTest::gtest_main)
target_compile_definitions(cli_help_tests PRIVATE SBN_GEN_EXE="$<TARGET_FILE:sbn-gen>"
                                                  SBN_BAKE_EXE="$<TARGET_FILE:sbn-bake>")
if(TARGET sbn-render)
  target_compile_definitions(cli_help_tests PRIVATE SBN_RENDER_EXE="$<TARGET_FILE:sbn-render>")
endif()
add_dependencies(cli_help_tests sbn-gen sbn-bake)
gtest_discover_tests(cli_help_tests TEST_PREFIX "cli." PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")
