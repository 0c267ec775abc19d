# sbn as an outside project sees it (docs/library.md): installed + find_package from a moved
# prefix, as a subdirectory, through FetchContent (tarball and git repository) and through
# pkg-config. Each builds a C89 program, a C++ program and a GLSL compute shader against the
# tables with -Wall -Wextra -Wconversion -Werror and runs them (the shader on lavapipe,
# validation on), checking points, checksums and the progressive table against the .bin
# files. c_only: a LANGUAGES C project links sbn::table_loader; shared: the shared library's
# versioned SONAME, linked from C.
find_program(SBN_PKG_CONFIG pkg-config REQUIRED)
foreach(mode find_package add_subdirectory fetchcontent fetchcontent_git pkg-config c_only shared)
  add_test(NAME consumer.${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${mode} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${mode})
  set_tests_properties(consumer.${mode} PROPERTIES TIMEOUT 300 ENVIRONMENT
    "${SBN_TEST_ENV};CC=${CMAKE_C_COMPILER};CXX=${CMAKE_CXX_COMPILER};GLSLANG=$<TARGET_FILE:Vulkan::glslangValidator>")
endforeach()
