include(GoogleTest)
# SBN_TEST_ENV (top-level CMakeLists.txt): lavapipe, validation on.

foreach(part cli simulation device tables metrics baker hard_cases fuzz consumer)
  add_subdirectory(${part})
endforeach()
if(SBN_BUILD_RENDER)
  add_subdirectory(render)
endif()
