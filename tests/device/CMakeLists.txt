# The Vulkan wrappers (lavapipe, validation on): nothing outlives a constructor that fails
# part-way, and specialization constants reach the ids they name.
add_executable(device_tests exception_safety_test.cpp shader_interface_test.cpp)
target_include_directories(device_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(device_tests PRIVATE sbn_simulation sbn_shaders GTest::gtest_main)
target_compile_definitions(device_tests PRIVATE SBN_GLSLANG="$<TARGET_FILE:Vulkan::glslangValidator>")
gtest_discover_tests(device_tests TEST_PREFIX device. PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")
