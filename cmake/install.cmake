# Installation and the package files (docs/library.md):
#   include/sbn/table_loader.h, table_loader_c.h   the loader (C++ and C)
#   include/sbn/tables/*.h                        the table headers (C, C++, GLSL)
#   share/sbn/tables/*.bin, manifest.json         the binary tables (loaded at run time)
#   lib/libsbn_table_loader.a
#   lib/cmake/sbn/sbnConfig.cmake, sbnConfigVersion.cmake, sbnTargets.cmake
#   lib/pkgconfig/sbn.pc
# Tools (sbn-table, sbn-bake, sbn-gen, sbn-eval, sbn-descend) go to bin/ when they are built; they are
# not part of the exported package.
include(CMakePackageConfigHelpers)
set(SBN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sbn)
set(SBN_TABLES_INSTALL_INCLUDE ${CMAKE_INSTALL_INCLUDEDIR}/sbn/tables)
set(SBN_TABLES_INSTALL_DATA ${CMAKE_INSTALL_DATADIR}/sbn/tables)

install(TARGETS sbn_table_loader sbn_tables_data EXPORT sbnTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/src/tables/table_loader.h ${PROJECT_SOURCE_DIR}/src/tables/table_loader_c.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sbn)
# Whatever tables/ holds at install time (the committed bake, or the user's own).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tables/ DESTINATION ${SBN_TABLES_INSTALL_INCLUDE} FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tables/ DESTINATION ${SBN_TABLES_INSTALL_DATA}
        FILES_MATCHING PATTERN "*.bin" PATTERN "manifest.json")
install(EXPORT sbnTargets NAMESPACE sbn:: DESTINATION ${SBN_CMAKE_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/sbnConfig.cmake.in ${PROJECT_BINARY_DIR}/sbnConfig.cmake
                              INSTALL_DESTINATION ${SBN_CMAKE_DIR}
                              PATH_VARS SBN_TABLES_INSTALL_INCLUDE SBN_TABLES_INSTALL_DATA)
# 0.x: a new minor version may change the tables' API, so only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sbnConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sbnConfig.cmake ${PROJECT_BINARY_DIR}/sbnConfigVersion.cmake
        DESTINATION ${SBN_CMAKE_DIR})

# pkg-config. The loader is C++ inside: a C program linking the static library also needs
# the C++ runtime, which `pkg-config --libs --static sbn` adds.
if(BUILD_SHARED_LIBS)
  set(SBN_PC_LIBS_PRIVATE "")
else()
  set(SBN_PC_LIBS_PRIVATE "-lstdc++ -lm")
endif()
# Relocatable: the prefix is found from where sbn.pc lies (cmake --install --prefix works).
file(RELATIVE_PATH SBN_PC_PREFIX /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
string(REGEX REPLACE "/$" "" SBN_PC_PREFIX "${SBN_PC_PREFIX}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/sbn.pc.in ${PROJECT_BINARY_DIR}/sbn.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/sbn.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(SBN_BUILD_TOOLS)
  install(TARGETS sbn-table sbn-bake sbn-gen sbn-eval sbn-descend RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
