include(GoogleTest)
# SBN_TEST_ENV (top-level CMakeLists.txt): lavapipe, validation on.

add_subdirectory(simulation)
add_subdirectory(device)
foreach(part tables metrics baker hard_cases render fuzz consumer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
