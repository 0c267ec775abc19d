# Peer point sets the paper compares against (Hammersley, Sobol, LP, HEALPix) and the
# by-name dispatcher. Plain C++, no Vulkan.
add_library(sbn_peers STATIC
            ${CMAKE_CURRENT_LIST_DIR}/low_discrepancy.cpp
            ${CMAKE_CURRENT_LIST_DIR}/healpix.cpp
            ${CMAKE_CURRENT_LIST_DIR}/named_sets.cpp)
target_link_libraries(sbn_peers PUBLIC sbn_sets)
