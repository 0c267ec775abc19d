# sbn as an outside project sees it (docs/library.md): installed + find_package, as a
# subdirectory, through FetchContent and through pkg-config. Each builds a C program, a
# C++ program and a GLSL compute shader against the tables and runs them (the shader on
# lavapipe, validation on), checking points and checksums against the .bin files.
find_program(SBN_PKG_CONFIG pkg-config REQUIRED)
foreach(mode find_package add_subdirectory fetchcontent pkg-config)
  add_test(NAME consumer.${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${mode} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${mode})
  set_tests_properties(consumer.${mode} PROPERTIES TIMEOUT 300 ENVIRONMENT
    "${SBN_TEST_ENV};CC=${CMAKE_C_COMPILER};CXX=${CMAKE_CXX_COMPILER};GLSLANG=$<TARGET_FILE:Vulkan::glslangValidator>")
endforeach()
