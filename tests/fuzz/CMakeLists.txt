# Fuzz targets (libFuzzer needs clang; the project itself builds with the default compiler).
find_program(SBN_CLANGXX clang++)
if(SBN_CLANGXX)
  add_test(NAME fuzz.table_loader_and_size_spec
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/work 10)
  set_tests_properties(fuzz.table_loader_and_size_spec PROPERTIES TIMEOUT 300)
else()
  message(WARNING "clang++ not found: fuzz targets not built (install clang libclang-rt-dev)")
endif()
