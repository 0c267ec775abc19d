include(GoogleTest)
# Every test runs on lavapipe with validation on; a validation error fails the test.
set(SBN_TEST_ENV "SBN_VALIDATION=1;VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;XDG_RUNTIME_DIR=/tmp")

add_subdirectory(simulation)
foreach(part tables metrics baker hard_cases render fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
