# Point-set quality metrics beyond the energy (separation, covering, discrepancy, spectrum,
# pair correlation, integration errors) and the sbn-eval tool. Plain C++, no Vulkan.
add_library(sbn_quality STATIC
            ${CMAKE_CURRENT_LIST_DIR}/point_grid.cpp
            ${CMAKE_CURRENT_LIST_DIR}/separation.cpp
            ${CMAKE_CURRENT_LIST_DIR}/covering.cpp
            ${CMAKE_CURRENT_LIST_DIR}/rotation.cpp
            ${CMAKE_CURRENT_LIST_DIR}/cap_discrepancy.cpp
            ${CMAKE_CURRENT_LIST_DIR}/spectrum.cpp
            ${CMAKE_CURRENT_LIST_DIR}/structure.cpp
            ${CMAKE_CURRENT_LIST_DIR}/pair_correlation.cpp
            ${CMAKE_CURRENT_LIST_DIR}/integration.cpp
            ${CMAKE_CURRENT_LIST_DIR}/quality.cpp)
target_link_libraries(sbn_quality PUBLIC sbn_metrics PRIVATE OpenMP::OpenMP_CXX)

find_package(nlohmann_json REQUIRED)
add_executable(sbn-eval ${CMAKE_CURRENT_LIST_DIR}/../cli/sbn_eval.cpp)
target_link_libraries(sbn-eval PRIVATE sbn_quality sbn_args nlohmann_json::nlohmann_json)
