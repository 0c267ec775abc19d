# Renderer tests: fast; the Vulkan ones on lavapipe with validation (SBN_TEST_ENV).
find_package(nlohmann_json REQUIRED)
add_executable(render_core_tests image_test.cpp scene_test.cpp gltf_hostile_test.cpp reference_test.cpp output_pair_test.cpp)
target_include_directories(render_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(render_core_tests PRIVATE sbn_render_core nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(render_core_tests PRIVATE SBN_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(render_core_tests TEST_PREFIX render. PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

add_executable(render_vulkan_tests render_test.cpp)
target_include_directories(render_vulkan_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(render_vulkan_tests PRIVATE sbn_render sbn_shader_interface sbn_table_manifest sbn_peers GTest::gtest_main)
gtest_discover_tests(render_vulkan_tests TEST_PREFIX render. PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")

add_test(NAME render.cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.sh $<TARGET_FILE:sbn-render> $<TARGET_FILE:sbn-compare>
                 $<TARGET_FILE:sbn-sky> ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(render.cli PROPERTIES ENVIRONMENT "${SBN_TEST_ENV}")
