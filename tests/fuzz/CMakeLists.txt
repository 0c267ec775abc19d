# Fuzz targets (libFuzzer needs clang; the project itself builds with the default compiler).
find_program(SBN_CLANGXX clang++)
if(SBN_CLANGXX)
  # Five targets, 10 s each; the first run also compiles them (tinygltf: ~30 s of CPU).
  add_test(NAME fuzz.targets
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/work 10)
  set_tests_properties(fuzz.targets PROPERTIES TIMEOUT 600)
else()
  message(WARNING "clang++ not found: fuzz targets not built (install clang libclang-rt-dev)")
endif()
