add_executable(simulation_tests twin_agreement_test.cpp simulation_behaviour_test.cpp laws_test.cpp)
target_compile_definitions(simulation_tests PRIVATE SBN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(simulation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(simulation_tests PRIVATE sbn_simulation sbn_metrics GTest::gtest_main)
gtest_discover_tests(simulation_tests TEST_PREFIX simulation. PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

add_test(NAME simulation.sbn_gen_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sbn_gen_cli_test.sh $<TARGET_FILE:sbn-gen>)
set_tests_properties(simulation.sbn_gen_cli PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")
